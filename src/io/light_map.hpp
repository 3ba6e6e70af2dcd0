// Lights of model files mapped to the fixed-function lights of spec/lighting.md section 2, in
// world coordinates: directional, point and spot lights with their colours and attenuation,
// ambient lights folded into the light model's ambient. Importers disagree on spot cones (glTF
// and X3D store half angles, Collada, FBX, Blender and 3ds Max full angles); spot_cone() undoes
// that per format. docs/scene.md, "Lights from model files", states the mapping.
#pragma once

#include "io/source_format.hpp"

#include <shade/shade.hpp>

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

struct aiLight;

namespace shade::io {

enum class LightKind { Directional, Point, Spot, Ambient, Area, Undefined };

// An aiLight as Assimp gives it: position and direction in the coordinates of its node, cone
// angles in radians (2 pi for lights without a cone).
struct LightFacts {
  LightKind kind = LightKind::Undefined;
  std::string name;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
  float constant = 1.0f, linear = 0.0f, quadratic = 0.0f;
  float inner_cone = 6.2831853f, outer_cone = 6.2831853f;
};

LightFacts read_light_facts(const aiLight& light);

struct SpotCone {
  float cutoff_degrees = 180.0f;  // [0,90], or 180: no cone (a point light)
  float exponent = 0.0f;          // [0,128]
};

// The GL cone for a spot whose inner and outer angles (radians) came from `format`:
// 1. Half angles: halved for the full-angle formats; for the others an outer angle beyond 90
//    degrees can only be a full angle and is halved too. An outer angle of 2 pi (Assimp's value
//    for lights without a cone) gives no cone.
// 2. cutoff = the half outer angle in degrees, at most 90 (GL's limit).
// 3. exponent: 0 when the penumbra (outer - inner) is under 1 degree, else the exponent that
//    halves the intensity in the middle of the penumbra, ln 0.5 / ln cos((inner + outer) / 2),
//    clamped to [0,128]. Collada states an exponent (falloff_exponent) that Assimp turned into
//    outer = inner + acos(0.1^(1/exponent)); it is recovered from that instead, and the cone is
//    the falloff angle (inner) halved.
SpotCone spot_cone(SourceFormat format, float inner_radians, float outer_radians);

struct Attenuation {
  float constant = 1.0f, linear = 0.0f, quadratic = 0.0f;
};

// Smallest constant attenuation kept: 1/(k0 + k1 d + k2 d^2) is infinite at the light when
// k0 = 0, and infinity times a zero term is NaN.
inline constexpr float kMinConstantAttenuation = 1e-3f;

// (0,1,0), aiLight's default, which readers of formats without attenuation leave in place,
// becomes (1,0,0) except from Collada and glTF (which state theirs); NaN, infinite or negative
// terms become 0; all zero becomes (1,0,0) (no attenuation); FBX's constant term is raised to 1
// (Assimp's FBX attenuation is unreliable, assimp#4948); a zero constant with other terms set
// becomes kMinConstantAttenuation. `notes` gets a line per change.
Attenuation guard_attenuation(SourceFormat format, Attenuation in, const std::string& who,
                              std::vector<std::string>& notes);

struct MappedLight {
  std::optional<Light> light;  // world coordinates; absent for ambient and unusable lights
  glm::vec3 ambient{0.0f};     // an ambient light's addition to the light model's ambient
  std::vector<std::string> notes;
};

// `world_from_light`: the global transform of the light's node. `intensity` scales the colours.
// A light whose colours are all black after that is ignored (with a note).
// glTF lights lose their ambient colour: Assimp copies colour x intensity into it, but
// KHR_lights_punctual lights have no ambient term; so do lights of other formats whose ambient
// equals their diffuse colour (Assimp's Blender reader makes the same copy).
MappedLight map_light(const LightFacts& facts, const glm::mat4& world_from_light, SourceFormat format,
                      float intensity = 1.0f);

}  // namespace shade::io
