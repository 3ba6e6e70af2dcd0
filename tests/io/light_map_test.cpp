// Tests of io/light_map: spot cones per format (half and full angles, Collada's exponent),
// the attenuation guards, and the mapping of positions, directions and colours to GL lights.
#include "io/light_map.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace shade::io {
namespace {

constexpr float kPi = glm::pi<float>();
float radians(float degrees) { return degrees * kPi / 180.0f; }

TEST(SpotCone, GltfHalfAngles) {
  // glTF: inner 0.3, outer 0.5 rad are already half angles. cutoff = 0.5 rad = 28.6479 deg;
  // exponent = ln 0.5 / ln cos(0.4) = -0.693147 / -0.0822293 = 8.42947.
  const SpotCone c = spot_cone(SourceFormat::Gltf, 0.3f, 0.5f);
  EXPECT_NEAR(c.cutoff_degrees, 28.6479f, 1e-3f);
  EXPECT_NEAR(c.exponent, 8.42947f, 1e-3f);
}

TEST(SpotCone, GltfDefaultCone) {
  // KHR_lights_punctual's defaults: inner 0, outer pi/4. cutoff 45; exponent at the middle of
  // the penumbra (22.5 deg): ln 0.5 / ln cos(22.5 deg) = -0.693147 / -0.0791732 = 8.75476.
  const SpotCone c = spot_cone(SourceFormat::Gltf, 0.0f, kPi / 4.0f);
  EXPECT_NEAR(c.cutoff_degrees, 45.0f, 1e-4f);
  EXPECT_NEAR(c.exponent, 8.75476f, 1e-3f);
}

TEST(SpotCone, HardEdgedConeHasNoExponent) {
  // A penumbra under one degree: a sharp cone, exponent 0.
  const SpotCone c = spot_cone(SourceFormat::Gltf, 0.5f, 0.5f);
  EXPECT_NEAR(c.cutoff_degrees, 28.6479f, 1e-3f);
  EXPECT_EQ(c.exponent, 0.0f);
}

TEST(SpotCone, FbxFullAngles) {
  // FBX stores full angles: inner 40, outer 60 degrees are half angles 20 and 30: cutoff 30;
  // exponent ln 0.5 / ln cos(25 deg) = -0.693147 / -0.0983735 = 7.04587.
  const SpotCone c = spot_cone(SourceFormat::Fbx, radians(40.0f), radians(60.0f));
  EXPECT_NEAR(c.cutoff_degrees, 30.0f, 1e-4f);
  EXPECT_NEAR(c.exponent, 7.04587f, 1e-3f);
  // Blender, 3ds Max (3DS, ASE) alike.
  EXPECT_NEAR(spot_cone(SourceFormat::Blend, radians(40.0f), radians(60.0f)).cutoff_degrees, 30.0f, 1e-4f);
  EXPECT_NEAR(spot_cone(SourceFormat::ThreeDs, radians(40.0f), radians(60.0f)).cutoff_degrees, 30.0f, 1e-4f);
}

TEST(SpotCone, ColladaRecoversTheFalloffExponent) {
  // Collada falloff_angle 30 (the full cone), falloff_exponent 2. Assimp reports inner = 30 deg
  // and outer = inner + acos(0.1^(1/2)) = 30 + 71.5651 deg. GL: cutoff 15, exponent
  // ln 0.1 / ln cos(71.5651 deg) = ln 0.1 / ln 0.316228 = 2.
  const float inner = radians(30.0f);
  const float outer = inner + std::acos(std::pow(0.1f, 0.5f));
  const SpotCone c = spot_cone(SourceFormat::Collada, inner, outer);
  EXPECT_NEAR(c.cutoff_degrees, 15.0f, 1e-4f);
  EXPECT_NEAR(c.exponent, 2.0f, 1e-3f);
}

TEST(SpotCone, ColladaWithoutCone) {
  // falloff_angle 180 (Collada's default): no cone.
  const SpotCone c = spot_cone(SourceFormat::Collada, kPi, kPi + 0.5f);
  EXPECT_EQ(c.cutoff_degrees, 180.0f);
}

TEST(SpotCone, WideAnglesOfUnknownFormatsAreFullAngles) {
  // An outer angle of 120 degrees cannot be a half angle GL can draw: read as full, cutoff 60.
  EXPECT_NEAR(spot_cone(SourceFormat::Other, radians(100.0f), radians(120.0f)).cutoff_degrees, 60.0f, 1e-4f);
  // And 60 degrees from a half-angle format stays 60.
  EXPECT_NEAR(spot_cone(SourceFormat::Other, radians(50.0f), radians(60.0f)).cutoff_degrees, 60.0f, 1e-4f);
}

TEST(SpotCone, NoConeIsAPointLight) {
  // Assimp gives 2 pi to lights without a cone.
  EXPECT_EQ(spot_cone(SourceFormat::Gltf, 2.0f * kPi, 2.0f * kPi).cutoff_degrees, 180.0f);
  EXPECT_EQ(spot_cone(SourceFormat::Fbx, 0.0f, std::numeric_limits<float>::quiet_NaN()).cutoff_degrees, 180.0f);
}

TEST(Attenuation, AllZeroBecomesNone) {
  std::vector<std::string> notes;
  const Attenuation a = guard_attenuation(SourceFormat::Collada, {0, 0, 0}, "light 'x'", notes);
  EXPECT_EQ(a.constant, 1.0f);
  EXPECT_EQ(a.linear, 0.0f);
  EXPECT_EQ(a.quadratic, 0.0f);
  EXPECT_EQ(notes.size(), 1u);
}

TEST(Attenuation, ZeroConstantIsKeptAwayFromZero) {
  // glTF's inverse square law (0, 0, 1): the factor stays finite at the light.
  std::vector<std::string> notes;
  const Attenuation a = guard_attenuation(SourceFormat::Gltf, {0, 0, 1}, "light 'x'", notes);
  EXPECT_EQ(a.constant, kMinConstantAttenuation);
  EXPECT_EQ(a.quadratic, 1.0f);
}

TEST(Attenuation, BadTermsAreReplaced) {
  std::vector<std::string> notes;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Attenuation a = guard_attenuation(SourceFormat::Other, {-1.0f, nan, 0.5f}, "light 'x'", notes);
  EXPECT_EQ(a.constant, kMinConstantAttenuation);  // -1 -> 0 -> the minimum
  EXPECT_EQ(a.linear, 0.0f);
  EXPECT_EQ(a.quadratic, 0.5f);
  EXPECT_EQ(notes.size(), 2u);
}

TEST(Attenuation, AssimpsDefaultMeansNone) {
  // (0, 1, 0) is aiLight's default, left by readers of formats without attenuation (NFF's
  // lights arrive so): no attenuation. Collada and glTF state theirs: kept (constant raised to
  // the minimum).
  std::vector<std::string> notes;
  const Attenuation nff = guard_attenuation(SourceFormat::Other, {0, 1, 0}, "light 'x'", notes);
  EXPECT_EQ(nff.constant, 1.0f);
  EXPECT_EQ(nff.linear, 0.0f);
  EXPECT_EQ(nff.quadratic, 0.0f);
  EXPECT_EQ(notes.size(), 1u);
  const Attenuation collada = guard_attenuation(SourceFormat::Collada, {0, 1, 0}, "light 'x'", notes);
  EXPECT_EQ(collada.constant, kMinConstantAttenuation);
  EXPECT_EQ(collada.linear, 1.0f);
}

TEST(Attenuation, FbxConstantIsRaisedToOne) {
  // Blender's FBX export as Assimp reads it, (0, 0, 1e-7): would saturate the scene.
  std::vector<std::string> notes;
  const Attenuation a = guard_attenuation(SourceFormat::Fbx, {0.0f, 0.0f, 1e-7f}, "light 'x'", notes);
  EXPECT_EQ(a.constant, 1.0f);
  EXPECT_EQ(a.quadratic, 1e-7f);
}

TEST(MapLight, DirectionalPointsTowardsTheLight) {
  // A light shining along its node's -Z, the node turned -90 degrees about X: it shines down
  // (0,-1,0); GL's position points to the light: (0, 1, 0, 0).
  LightFacts f;
  f.kind = LightKind::Directional;
  f.name = "sun";
  f.direction = {0, 0, -1};
  f.diffuse = f.specular = {1.0f, 0.5f, 0.25f};
  const glm::mat4 node = glm::rotate(glm::mat4(1.0f), -kPi / 2.0f, glm::vec3(1, 0, 0));
  const MappedLight m = map_light(f, node, SourceFormat::Collada);
  ASSERT_TRUE(m.light);
  EXPECT_NEAR(m.light->position.x, 0.0f, 1e-6f);
  EXPECT_NEAR(m.light->position.y, 1.0f, 1e-6f);
  EXPECT_NEAR(m.light->position.z, 0.0f, 1e-6f);
  EXPECT_EQ(m.light->position.w, 0.0f);
  EXPECT_EQ(m.light->diffuse, glm::vec4(1.0f, 0.5f, 0.25f, 1.0f));
  EXPECT_FALSE(m.light->eye_space);
  EXPECT_TRUE(validate(*m.light).ok());
}

TEST(MapLight, SpotInAScaledNode) {
  // Collada's unit scaling (0.01) and a translation: the position is moved, the direction stays
  // a unit vector.
  LightFacts f;
  f.kind = LightKind::Spot;
  f.name = "spot";
  f.position = {0, 0, 0};
  f.direction = {0, -1, 0};
  f.diffuse = f.specular = glm::vec3(1.0f);
  f.constant = 1.0f;
  f.quadratic = 0.01f;
  f.inner_cone = radians(40.0f);
  f.outer_cone = radians(40.0f);
  const glm::mat4 node = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)), glm::vec3(0.01f));
  const MappedLight m = map_light(f, node, SourceFormat::Gltf, 2.0f);
  ASSERT_TRUE(m.light);
  EXPECT_EQ(m.light->position, glm::vec4(1, 2, 3, 1));
  EXPECT_NEAR(glm::length(m.light->spot_direction), 1.0f, 1e-6f);
  EXPECT_NEAR(m.light->spot_direction.y, -1.0f, 1e-6f);
  EXPECT_NEAR(m.light->spot_cutoff, 40.0f, 1e-4f);
  EXPECT_EQ(m.light->diffuse, glm::vec4(2, 2, 2, 1));  // intensity 2
  EXPECT_EQ(m.light->quadratic_attenuation, 0.01f);
}

TEST(MapLight, CopiedAmbientColoursAreDropped) {
  // glTF lights have no ambient term; Assimp copies colour x intensity into it. Its Blender
  // reader does the same: an ambient equal to the diffuse colour is dropped for every format;
  // a distinct one is the file's and kept.
  LightFacts f;
  f.kind = LightKind::Point;
  f.name = "bulb";
  f.ambient = f.diffuse = f.specular = glm::vec3(3.0f);
  EXPECT_EQ(map_light(f, glm::mat4(1.0f), SourceFormat::Gltf).light->ambient, glm::vec4(0, 0, 0, 1));
  const MappedLight blend = map_light(f, glm::mat4(1.0f), SourceFormat::Blend);
  EXPECT_EQ(blend.light->ambient, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(blend.notes.size(), 1u);
  f.ambient = glm::vec3(0.5f);
  EXPECT_EQ(map_light(f, glm::mat4(1.0f), SourceFormat::Collada).light->ambient, glm::vec4(0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(map_light(f, glm::mat4(1.0f), SourceFormat::Gltf).light->ambient, glm::vec4(0, 0, 0, 1));
}

TEST(MapLight, AmbientLightsFeedTheLightModel) {
  LightFacts f;
  f.kind = LightKind::Ambient;
  f.ambient = {0.1f, 0.2f, 0.3f};
  const MappedLight m = map_light(f, glm::mat4(1.0f), SourceFormat::Collada);
  EXPECT_FALSE(m.light);
  EXPECT_EQ(m.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST(MapLight, UnusableLightsAreDroppedWithANote) {
  LightFacts f;
  f.kind = LightKind::Point;
  f.name = "broken";
  f.diffuse = glm::vec3(1.0f);
  f.position = {std::numeric_limits<float>::infinity(), 0, 0};
  const MappedLight m = map_light(f, glm::mat4(1.0f), SourceFormat::Other);
  EXPECT_FALSE(m.light);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_EQ(m.notes[0], "light 'broken': position or direction is NaN or infinite; light ignored");
  LightFacts u;
  u.kind = LightKind::Undefined;
  u.diffuse = glm::vec3(1.0f);
  EXPECT_FALSE(map_light(u, glm::mat4(1.0f), SourceFormat::Other).light);
}

TEST(MapLight, BlackLightsAreIgnored) {
  // No ambient, diffuse or specular colour: the light adds nothing, and must not count as a
  // light (the default rig lights a model whose file has only such lights).
  LightFacts f;
  f.kind = LightKind::Point;
  f.name = "dark";
  const MappedLight m = map_light(f, glm::mat4(1.0f), SourceFormat::Other);
  EXPECT_FALSE(m.light);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_EQ(m.notes[0], "light 'dark': no colour (black); ignored");
  // Intensity 0 makes any light black.
  f.diffuse = f.specular = glm::vec3(1.0f);
  EXPECT_TRUE(map_light(f, glm::mat4(1.0f), SourceFormat::Other).light);
  EXPECT_FALSE(map_light(f, glm::mat4(1.0f), SourceFormat::Other, 0.0f).light);
}

}  // namespace
}  // namespace shade::io
