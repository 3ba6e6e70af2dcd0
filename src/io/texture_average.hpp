// The average colour of a texture image. shade has no texturing; a material's diffuse texture
// is approximated by its average colour times the diffuse colour, so that a textured model
// shows its overall colour instead of the (often white) factor alone.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

struct aiScene;

namespace shade::io {

// RGBA in [0,1] (the 8-bit values as stored, not linearized). Nothing when the image cannot be
// decoded (stb_image: PNG, JPEG, TGA, BMP, PSD, GIF, HDR, PIC, PNM).
std::optional<glm::vec4> average_color_of_image(const std::uint8_t* bytes, std::size_t size);
std::optional<glm::vec4> average_color_of_image_file(const std::string& path);

// The texture a material names, embedded in `scene` ("*0", or a file name the scene embeds) or
// a file found next to the model (`model_directory`), tried as given, with '\' as '/', and by
// its bare file name. `where` receives the file or "embedded".
std::optional<glm::vec4> average_color_of_texture(const aiScene& scene, const std::string& model_directory,
                                                  const std::string& reference, std::string& where);

}  // namespace shade::io
