// The JSON scene file (docs/scene.md has the schema): models (files or built-in shapes) with
// transforms and material overrides, lights with every parameter of spec/lighting.md section 2,
// camera, light model, shading, background and size. Also the --light option's two spellings,
// the short "point:0,5,5:color=1,0.9,0.8" and a JSON light object, which share the scene file's
// rules. Every error names the offending value by its JSON pointer ("/lights/0/spot_cutoff").
#pragma once

#include "io/scene_build.hpp"

#include <shade/shade.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shade::io {

// Reads and parses `path`; model files are found relative to the scene file's directory.
Expected<SceneDescription> read_scene_file(const std::string& path);

// Parses the text of a scene file. `directory` resolves relative model paths.
Expected<SceneDescription> parse_scene_text(const std::string& text, const std::string& directory);

// One --light value: a JSON light object ("{...}") or the short form
//   KIND[:X,Y,Z][:key=value]...
// KIND is directional (or dir), point, spot or headlight; X,Y,Z is a directional light's
// direction (where its light goes) or a point or spot light's position; keys: position, direction,
// target (spot: aim at a point), color (diffuse and specular), ambient, diffuse, specular,
// cutoff, exponent, attenuation=K0,K1,K2, space=world|eye.
Expected<Light> parse_light_spec(std::string_view spec);

// "R,G,B" or "R,G,B,A" (finite numbers; colours are not clamped, spec section 1).
std::optional<std::vector<float>> parse_number_list(std::string_view text, std::size_t min_count,
                                                    std::size_t max_count, std::string& why);

}  // namespace shade::io
