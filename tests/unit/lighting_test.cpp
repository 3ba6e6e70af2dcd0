// Unit tests of src/lighting (spec/lighting.md section 5, defaults of sections 2-4, ranges of 8):
// each term of the equation alone and together, in eye coordinates, against values worked out
// by hand in the comments. Colours are floats; tolerance 1e-5 (float rounding of a few ops).
#include "lighting/lighting.hpp"

#include <gtest/gtest.h>
#include <shade/shade.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using shade::ColorMaterialMode;
using shade::Light;
using shade::detail::EyeLight;
using shade::detail::LightingSetup;
using shade::detail::LightTerms;
using shade::detail::SurfaceMaterial;
using shade::detail::apply_color_material;
using shade::detail::light_surface;
using shade::detail::light_terms;
using shade::detail::prepare_light;

constexpr float kTol = 1e-5f;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

template <int N> std::string str(const glm::vec<N, float>& v) {
  std::ostringstream s;
  s << "(";
  for (int i = 0; i < N; ++i) s << (i ? ", " : "") << v[i];
  s << ")";
  return s.str();
}

// Every component within `tol` (a NaN never is).
template <int N>
testing::AssertionResult Near(const glm::vec<N, float>& actual, const glm::vec<N, float>& expected,
                              float tol = kTol) {
  for (int i = 0; i < N; ++i)
    if (!(std::fabs(actual[i] - expected[i]) <= tol))
      return testing::AssertionFailure() << "actual " << str(actual) << " expected " << str(expected);
  return testing::AssertionSuccess();
}

template <int N> testing::AssertionResult Same(const glm::vec<N, float>& actual, const glm::vec<N, float>& expected) {
  return Near(actual, expected, 0.0f);
}

// A material that contributes nothing, so each test switches on only the term it checks.
SurfaceMaterial black_material() {
  SurfaceMaterial m;
  m.ambient = m.diffuse = m.specular = m.emission = glm::vec3(0.0f);
  m.alpha = 1.0f;
  m.shininess = 0.0f;
  return m;
}

// A light whose colours are all zero.
Light dark_light(glm::vec4 position) {
  Light l;
  l.position = position;
  l.ambient = l.diffuse = l.specular = {0.0f, 0.0f, 0.0f, 1.0f};
  return l;
}

// A lighting setup over `lights` (which must outlive it), global ambient 0 unless given.
LightingSetup setup_of(const std::vector<EyeLight>& lights, glm::vec3 global_ambient = glm::vec3(0.0f),
                       bool local_viewer = false, bool separate_specular = false) {
  LightingSetup s;
  s.lights = lights;
  s.global_ambient = global_ambient;
  s.local_viewer = local_viewer;
  s.separate_specular = separate_specular;
  return s;
}

const glm::vec3 kUp{0.0f, 0.0f, 1.0f};        // a normal facing the eye (+z)
const glm::vec3 kOrigin{0.0f, 0.0f, 0.0f};
const glm::vec4 kLight34{0.0f, 3.0f, 4.0f, 0.0f};  // directional, l = (0, 0.6, 0.8)

// ---------------------------------------------------------------------------------------------
// Defaults of spec sections 2-4.

TEST(LightingDefaults, Material) {
  const shade::Material m{};
  EXPECT_TRUE(Same(m.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f)));
  EXPECT_TRUE(Same(m.diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f)));
  EXPECT_TRUE(Same(m.specular, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_TRUE(Same(m.emission, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_EQ(m.shininess, 0.0f);
}

// The spec's defaults common to every light (section 2); colours are checked per light below.
void expect_light_geometry_defaults(const Light& l) {
  EXPECT_TRUE(Same(l.position, glm::vec4(0.0f, 0.0f, 1.0f, 0.0f)));
  EXPECT_TRUE(Same(l.ambient, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  EXPECT_TRUE(Same(l.spot_direction, glm::vec3(0.0f, 0.0f, -1.0f)));
  EXPECT_EQ(l.spot_exponent, 0.0f);
  EXPECT_EQ(l.spot_cutoff, 180.0f);
  EXPECT_EQ(l.constant_attenuation, 1.0f);
  EXPECT_EQ(l.linear_attenuation, 0.0f);
  EXPECT_EQ(l.quadratic_attenuation, 0.0f);
}

TEST(LightingDefaults, LightIsLightZero) {
  const Light l{};
  expect_light_geometry_defaults(l);
  EXPECT_TRUE(Same(l.diffuse, glm::vec4(1.0f)));
  EXPECT_TRUE(Same(l.specular, glm::vec4(1.0f)));
  EXPECT_FALSE(l.eye_space);
}

TEST(LightingDefaults, GlDefaultLightZeroIsWhite) {
  const Light l = Light::gl_default(0);
  expect_light_geometry_defaults(l);
  EXPECT_TRUE(Same(l.diffuse, glm::vec4(1.0f, 1.0f, 1.0f, 1.0f)));
  EXPECT_TRUE(Same(l.specular, glm::vec4(1.0f, 1.0f, 1.0f, 1.0f)));
}

TEST(LightingDefaults, GlDefaultOtherLightsAreBlack) {
  for (int i = 1; i < 8; ++i) {
    SCOPED_TRACE("GL_LIGHT" + std::to_string(i));
    const Light l = Light::gl_default(i);
    expect_light_geometry_defaults(l);
    EXPECT_TRUE(Same(l.diffuse, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
    EXPECT_TRUE(Same(l.specular, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  }
}

TEST(LightingDefaults, LightModel) {
  const shade::LightModel lm{};
  EXPECT_TRUE(Same(lm.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f)));
  EXPECT_FALSE(lm.local_viewer);
  EXPECT_FALSE(lm.two_sided);
  EXPECT_FALSE(lm.separate_specular);
}

TEST(LightingDefaults, ColorMaterial) {
  const shade::ColorMaterial cm{};
  EXPECT_FALSE(cm.enabled);
  EXPECT_EQ(cm.face, shade::Face::FrontAndBack);
  EXPECT_EQ(cm.mode, ColorMaterialMode::AmbientAndDiffuse);
}

// ---------------------------------------------------------------------------------------------
// validate(): the ranges of spec section 8; the message names the field.

void expect_invalid(const shade::Status& s, const std::string& field) {
  EXPECT_FALSE(s.ok()) << "expected an error naming " << field;
  EXPECT_NE(s.message().find(field), std::string::npos) << "message: " << s.message();
}

TEST(LightingValidate, MaterialShininessRange) {
  for (float f : {0.0f, 1.0f, 128.0f}) {
    shade::Material m;
    m.shininess = f;
    EXPECT_TRUE(shade::validate(m).ok()) << f;
  }
  for (float f : {-0.001f, -1.0f, 128.001f, 1000.0f, kNaN}) {
    shade::Material m;
    m.shininess = f;
    SCOPED_TRACE(f);
    expect_invalid(shade::validate(m), "shininess");
  }
}

TEST(LightingValidate, DefaultsAreValid) {
  EXPECT_TRUE(shade::validate(shade::Material{}).ok());
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(shade::validate(Light::gl_default(i)).ok()) << i;
}

TEST(LightingValidate, SpotExponentRange) {
  for (float h : {0.0f, 64.0f, 128.0f}) {
    Light l;
    l.spot_exponent = h;
    EXPECT_TRUE(shade::validate(l).ok()) << h;
  }
  for (float h : {-0.5f, 128.5f, kNaN}) {
    Light l;
    l.spot_exponent = h;
    SCOPED_TRACE(h);
    expect_invalid(shade::validate(l), "exponent");
  }
}

TEST(LightingValidate, SpotCutoffRange) {
  for (float c : {0.0f, 45.0f, 90.0f, 180.0f}) {
    Light l;
    l.spot_cutoff = c;
    EXPECT_TRUE(shade::validate(l).ok()) << c;
  }
  for (float c : {-1.0f, 90.5f, 135.0f, 179.9f, 180.1f, 360.0f, kNaN}) {
    Light l;
    l.spot_cutoff = c;
    SCOPED_TRACE(c);
    expect_invalid(shade::validate(l), "cutoff");
  }
}

TEST(LightingValidate, AttenuationMustBeNonNegative) {
  for (float k : {-1.0f, -0.001f, kNaN}) {
    SCOPED_TRACE(k);
    Light l0, l1, l2;
    l0.constant_attenuation = k;
    l1.linear_attenuation = k;
    l2.quadratic_attenuation = k;
    expect_invalid(shade::validate(l0), "attenuation");
    expect_invalid(shade::validate(l1), "attenuation");
    expect_invalid(shade::validate(l2), "attenuation");
  }
  Light ok;
  ok.constant_attenuation = 0.0f;
  ok.linear_attenuation = 2.0f;
  ok.quadratic_attenuation = 0.5f;
  EXPECT_TRUE(shade::validate(ok).ok());
}

// The message must say WHICH of the three constants is wrong (shade.hpp: "the message names
// the offending field").
TEST(LightingValidate, AttenuationMessageNamesWhichConstant) {
  Light l0, l1, l2;
  l0.constant_attenuation = -1.0f;
  l1.linear_attenuation = -1.0f;
  l2.quadratic_attenuation = -1.0f;
  expect_invalid(shade::validate(l0), "constant attenuation");
  expect_invalid(shade::validate(l1), "linear attenuation");
  expect_invalid(shade::validate(l2), "quadratic attenuation");
}

// ---------------------------------------------------------------------------------------------
// surface_of and colour material.

TEST(LightingMaterial, SurfaceOfTakesAlphaFromDiffuse) {
  shade::Material m;
  m.ambient = {0.1f, 0.2f, 0.3f, 0.7f};
  m.diffuse = {0.4f, 0.5f, 0.6f, 0.3f};
  m.specular = {0.7f, 0.8f, 0.9f, 0.6f};
  m.emission = {0.15f, 0.25f, 0.35f, 0.5f};
  m.shininess = 12.0f;
  const SurfaceMaterial s = shade::detail::surface_of(m);
  EXPECT_TRUE(Same(s.ambient, glm::vec3(0.1f, 0.2f, 0.3f)));
  EXPECT_TRUE(Same(s.diffuse, glm::vec3(0.4f, 0.5f, 0.6f)));
  EXPECT_TRUE(Same(s.specular, glm::vec3(0.7f, 0.8f, 0.9f)));
  EXPECT_TRUE(Same(s.emission, glm::vec3(0.15f, 0.25f, 0.35f)));
  EXPECT_EQ(s.alpha, 0.3f);
  EXPECT_EQ(s.shininess, 12.0f);
}

SurfaceMaterial distinct_material() {
  SurfaceMaterial m;
  m.ambient = glm::vec3(0.1f);
  m.diffuse = glm::vec3(0.2f);
  m.specular = glm::vec3(0.3f);
  m.emission = glm::vec3(0.4f);
  m.alpha = 0.9f;
  m.shininess = 5.0f;
  return m;
}

struct ColorMaterialCase {
  ColorMaterialMode mode;
  glm::vec3 ambient, diffuse, specular, emission;
  float alpha;
};

TEST(LightingMaterial, ColorMaterialReplacesOnlyItsComponent) {
  const glm::vec4 c{0.5f, 0.6f, 0.7f, 0.25f};
  const glm::vec3 rgb(c);
  const glm::vec3 a(0.1f), d(0.2f), s(0.3f), e(0.4f);
  const ColorMaterialCase cases[] = {
      {ColorMaterialMode::Emission, a, d, s, rgb, 0.9f},
      {ColorMaterialMode::Ambient, rgb, d, s, e, 0.9f},
      {ColorMaterialMode::Diffuse, a, rgb, s, e, 0.25f},  // diffuse takes the alpha too
      {ColorMaterialMode::Specular, a, d, rgb, e, 0.9f},
      {ColorMaterialMode::AmbientAndDiffuse, rgb, rgb, s, e, 0.25f},
  };
  for (const ColorMaterialCase& k : cases) {
    SCOPED_TRACE(static_cast<int>(k.mode));
    SurfaceMaterial m = distinct_material();
    apply_color_material(m, k.mode, c);
    EXPECT_TRUE(Same(m.ambient, k.ambient));
    EXPECT_TRUE(Same(m.diffuse, k.diffuse));
    EXPECT_TRUE(Same(m.specular, k.specular));
    EXPECT_TRUE(Same(m.emission, k.emission));
    EXPECT_EQ(m.alpha, k.alpha);
    EXPECT_EQ(m.shininess, 5.0f);
  }
}

// The colour-material colour enters the equation: each mode seen through light_surface.
TEST(LightingMaterial, ColorMaterialColourIsLit) {
  // Directional light l = (0, 0.6, 0.8), n = (0,0,1): n.l = 0.8. Light ambient 0.5, diffuse 1,
  // specular 1; infinite viewer: n.h^2 = 0.9 (see SpecularInfiniteViewer), shininess 2.
  Light light = dark_light(kLight34);
  light.ambient = {0.5f, 0.5f, 0.5f, 1.0f};
  light.diffuse = light.specular = glm::vec4(1.0f);
  const std::vector<EyeLight> lights{prepare_light(light, false)};
  const LightingSetup setup = setup_of(lights);
  const glm::vec4 c{0.5f, 0.25f, 0.125f, 0.5f};
  struct Case {
    ColorMaterialMode mode;
    glm::vec4 expected;
  } cases[] = {
      // emission = c: c.rgb, alpha 1 (the black material's)
      {ColorMaterialMode::Emission, {0.5f, 0.25f, 0.125f, 1.0f}},
      // a_m = c: 0.5 * c.rgb = (0.25, 0.125, 0.0625)
      {ColorMaterialMode::Ambient, {0.25f, 0.125f, 0.0625f, 1.0f}},
      // d_m = c: 0.8 * c.rgb = (0.4, 0.2, 0.1), alpha 0.5
      {ColorMaterialMode::Diffuse, {0.4f, 0.2f, 0.1f, 0.5f}},
      // s_m = c: 0.9 * c.rgb = (0.45, 0.225, 0.1125)
      {ColorMaterialMode::Specular, {0.45f, 0.225f, 0.1125f, 1.0f}},
      // a_m = d_m = c: (0.5 + 0.8) * c.rgb = (0.65, 0.325, 0.1625), alpha 0.5
      {ColorMaterialMode::AmbientAndDiffuse, {0.65f, 0.325f, 0.1625f, 0.5f}},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(static_cast<int>(k.mode));
    SurfaceMaterial m = black_material();
    m.shininess = 2.0f;
    apply_color_material(m, k.mode, c);
    EXPECT_TRUE(Near(light_surface(setup, m, glm::vec3(0.0f, 0.0f, -5.0f), kUp), k.expected));
  }
}

// ---------------------------------------------------------------------------------------------
// prepare_light.

TEST(LightingPrepare, DirectionalIsNormalizedWithInfiniteHalfway) {
  // (3,0,4,0): l = (0.6, 0, 0.8); halfway = normalize(0.6, 0, 1.8) = (0.6, 0, 1.8) / sqrt(3.6)
  // = (0.316228, 0, 0.948683).
  const EyeLight e = prepare_light(dark_light({3.0f, 0.0f, 4.0f, 0.0f}), false);
  EXPECT_FALSE(e.positional);
  EXPECT_TRUE(Near(e.position, glm::vec3(0.6f, 0.0f, 0.8f)));
  EXPECT_TRUE(Near(e.infinite_halfway, glm::vec3(0.316228f, 0.0f, 0.948683f)));
  EXPECT_FALSE(e.spot);
  EXPECT_FALSE(e.attenuated);
}

TEST(LightingPrepare, PositionalDividesByW) {
  // (2,4,6,2): P.xyz / P.w = (1,2,3); (-2,-4,-6,-2) is the same point.
  const EyeLight a = prepare_light(dark_light({2.0f, 4.0f, 6.0f, 2.0f}), false);
  EXPECT_TRUE(a.positional);
  EXPECT_TRUE(Near(a.position, glm::vec3(1.0f, 2.0f, 3.0f)));
  const EyeLight b = prepare_light(dark_light({-2.0f, -4.0f, -6.0f, -2.0f}), false);
  EXPECT_TRUE(Near(b.position, glm::vec3(1.0f, 2.0f, 3.0f)));
}

TEST(LightingPrepare, SpotCosineAndDirection) {
  Light l = dark_light({0.0f, 0.0f, 0.0f, 1.0f});
  l.spot_direction = {0.0f, 0.0f, -5.0f};  // normalized to (0,0,-1)
  l.spot_cutoff = 90.0f;  // cos 90 = 0 exactly: a point on the cone's edge is inside
  EyeLight e = prepare_light(l, false);
  EXPECT_TRUE(e.spot);
  EXPECT_EQ(e.spot_cos_cutoff, 0.0f);
  EXPECT_TRUE(Near(e.spot_direction, glm::vec3(0.0f, 0.0f, -1.0f)));
  l.spot_cutoff = 60.0f;  // cos 60 = 0.5
  EXPECT_NEAR(prepare_light(l, false).spot_cos_cutoff, 0.5f, 1e-7f);
  l.spot_cutoff = 0.0f;  // cos 0 = 1
  EXPECT_EQ(prepare_light(l, false).spot_cos_cutoff, 1.0f);
  l.spot_cutoff = 180.0f;  // no cone
  EXPECT_FALSE(prepare_light(l, false).spot);
}

TEST(LightingPrepare, AttenuatedOnlyForPositionalWithNonDefaultConstants) {
  Light l = dark_light({0.0f, 0.0f, 1.0f, 1.0f});
  EXPECT_FALSE(prepare_light(l, false).attenuated);  // k = (1,0,0): factor 1
  l.quadratic_attenuation = 1.0f;
  EXPECT_TRUE(prepare_light(l, false).attenuated);
  l.position.w = 0.0f;  // directional: never attenuated
  EXPECT_FALSE(prepare_light(l, false).attenuated);
}

TEST(LightingPrepare, DirectionalSpotFactor) {
  // l = (0,0,1); spot direction (0,-3,-4) -> s = (0,-0.6,-0.8); t = dot(-l, s) = 0.8.
  // Cutoff 45 (cos 0.7071 <= 0.8): inside, factor 0.8^2 = 0.64. Cutoff 30 (cos 0.866 > 0.8): 0.
  Light l = dark_light({0.0f, 0.0f, 1.0f, 0.0f});
  l.spot_direction = {0.0f, -3.0f, -4.0f};
  l.spot_exponent = 2.0f;
  l.spot_cutoff = 45.0f;
  EXPECT_NEAR(prepare_light(l, false).directional_spot, 0.64f, kTol);
  l.spot_cutoff = 30.0f;
  EXPECT_EQ(prepare_light(l, false).directional_spot, 0.0f);
}

// ---------------------------------------------------------------------------------------------
// The terms of section 5, one at a time.

TEST(LightingTerms, EmissionAlone) {
  SurfaceMaterial m = black_material();
  m.emission = {0.1f, 0.2f, 0.3f};
  const std::vector<EyeLight> none;
  const LightTerms t = light_terms(setup_of(none), m, glm::vec3(0.0f, 0.0f, -3.0f), kUp);
  EXPECT_TRUE(Near(t.primary, glm::vec3(0.1f, 0.2f, 0.3f)));
  EXPECT_TRUE(Same(t.specular, glm::vec3(0.0f)));
}

TEST(LightingTerms, MaterialAmbientTimesGlobalAmbient) {
  // a_m * a_g = (0.5, 0.25, 1) * (0.2, 0.4, 0.8) = (0.1, 0.1, 0.8), whatever the normal.
  SurfaceMaterial m = black_material();
  m.ambient = {0.5f, 0.25f, 1.0f};
  const std::vector<EyeLight> none;
  const LightingSetup s = setup_of(none, {0.2f, 0.4f, 0.8f});
  EXPECT_TRUE(Near(light_terms(s, m, kOrigin, kUp).primary, glm::vec3(0.1f, 0.1f, 0.8f)));
  EXPECT_TRUE(Near(light_terms(s, m, kOrigin, -kUp).primary, glm::vec3(0.1f, 0.1f, 0.8f)));
}

TEST(LightingTerms, PerLightAmbientIgnoresFacing) {
  // a_m * a_l = (0.4, 0.2, 1) * (0.5, 0.5, 0.5) = (0.2, 0.1, 0.5), also when n.l < 0.
  Light l = dark_light(kLight34);
  l.ambient = {0.5f, 0.5f, 0.5f, 1.0f};
  const std::vector<EyeLight> lights{prepare_light(l, false)};
  SurfaceMaterial m = black_material();
  m.ambient = {0.4f, 0.2f, 1.0f};
  EXPECT_TRUE(Near(light_terms(setup_of(lights), m, kOrigin, kUp).primary, glm::vec3(0.2f, 0.1f, 0.5f)));
  EXPECT_TRUE(Near(light_terms(setup_of(lights), m, kOrigin, -kUp).primary, glm::vec3(0.2f, 0.1f, 0.5f)));
}

TEST(LightingTerms, LambertDiffuse) {
  // l = (0, 0.6, 0.8), n = (0,0,1): n.l = 0.8; d_m * d_l = (0.5,1,0.25) * (1,0.5,1)
  // = (0.5, 0.5, 0.25); times 0.8 = (0.4, 0.4, 0.2). Facing away (n = -z): n.l = -0.8 -> 0.
  Light l = dark_light(kLight34);
  l.diffuse = {1.0f, 0.5f, 1.0f, 1.0f};
  const std::vector<EyeLight> lights{prepare_light(l, false)};
  SurfaceMaterial m = black_material();
  m.diffuse = {0.5f, 1.0f, 0.25f};
  const LightingSetup s = setup_of(lights);
  EXPECT_TRUE(Near(light_terms(s, m, kOrigin, kUp).primary, glm::vec3(0.4f, 0.4f, 0.2f)));
  EXPECT_TRUE(Same(light_terms(s, m, kOrigin, -kUp).primary, glm::vec3(0.0f)));
  // n = (0,1,0): n.l = 0.6 -> (0.3, 0.3, 0.15).
  EXPECT_TRUE(Near(light_terms(s, m, kOrigin, {0.0f, 1.0f, 0.0f}).primary, glm::vec3(0.3f, 0.3f, 0.15f)));
}

TEST(LightingTerms, UnnormalizedNormalUsedAsGiven) {
  // n = (0,0,2), l = (0,0,1): n.l = 2 -> diffuse 2 * 0.25 = 0.5 (OpenGL does not renormalize).
  const std::vector<EyeLight> lights{prepare_light(Light::directional({0.0f, 0.0f, 1.0f}), false)};
  SurfaceMaterial m = black_material();
  m.diffuse = glm::vec3(0.25f);
  EXPECT_TRUE(Near(light_terms(setup_of(lights), m, kOrigin, {0.0f, 0.0f, 2.0f}).primary, glm::vec3(0.5f)));
}

// Specular light (0, 0.6, 0.8) directional with s_l = 1, s_m = (1, 0.5, 0.25), shininess 2.
struct SpecularRig {
  std::vector<EyeLight> lights;
  SurfaceMaterial m = black_material();
  explicit SpecularRig(const Light& l, bool local_viewer) : lights{prepare_light(l, local_viewer)} {
    m.specular = {1.0f, 0.5f, 0.25f};
    m.shininess = 2.0f;
  }
};

Light white_specular(glm::vec4 position) {
  Light l = dark_light(position);
  l.specular = glm::vec4(1.0f);
  return l;
}

TEST(LightingTerms, SpecularInfiniteViewer) {
  // h = normalize(l + (0,0,1)) = normalize(0, 0.6, 1.8) = (0, 0.6, 1.8) / sqrt(3.6);
  // n.h = 1.8 / sqrt(3.6), (n.h)^2 = 3.24 / 3.6 = 0.9 -> s = 0.9 * (1, 0.5, 0.25).
  // The eye position does not matter without local viewer.
  SpecularRig r(white_specular(kLight34), false);
  for (glm::vec3 v : {kOrigin, glm::vec3(0.0f, 3.0f, -4.0f), glm::vec3(7.0f, -2.0f, -1.0f)}) {
    const LightTerms t = light_terms(setup_of(r.lights), r.m, v, kUp);
    EXPECT_TRUE(Near(t.specular, glm::vec3(0.9f, 0.45f, 0.225f)));
    EXPECT_TRUE(Same(t.primary, glm::vec3(0.0f)));
  }
}

TEST(LightingTerms, SpecularLocalViewerDirectionalLight) {
  // V = (0,3,-4): e = normalize(-V) = (0,-0.6,0.8); l + e = (0,0,1.6) -> h = (0,0,1), n.h = 1:
  // s = s_m = (1, 0.5, 0.25). Infinite viewer at the same V: 0.9 * s_m.
  SpecularRig r(white_specular(kLight34), true);
  const glm::vec3 v{0.0f, 3.0f, -4.0f};
  EXPECT_TRUE(Near(light_terms(setup_of(r.lights, glm::vec3(0.0f), true), r.m, v, kUp).specular,
                   glm::vec3(1.0f, 0.5f, 0.25f)));
  EXPECT_TRUE(Near(light_terms(setup_of(r.lights, glm::vec3(0.0f), false), r.m, v, kUp).specular,
                   glm::vec3(0.9f, 0.45f, 0.225f)));
}

TEST(LightingTerms, SpecularLocalViewerPositionalLight) {
  // P = (3,3,0), V = (3,0,-4): P - V = (0,3,4), d = 5, l = (0,0.6,0.8), n.l = 0.8 > 0.
  // Local: e = normalize(-V) = normalize(-3,0,4) = (-0.6,0,0.8); l + e = (-0.6,0.6,1.6),
  //   |l+e|^2 = 0.36 + 0.36 + 2.56 = 3.28; (n.h)^2 = 2.56 / 3.28 = 0.7804878.
  // Infinite: (n.h)^2 = 0.9 as for the directional light.
  SpecularRig r(white_specular({3.0f, 3.0f, 0.0f, 1.0f}), true);
  const glm::vec3 v{3.0f, 0.0f, -4.0f};
  const float local = 2.56f / 3.28f;
  EXPECT_TRUE(Near(light_terms(setup_of(r.lights, glm::vec3(0.0f), true), r.m, v, kUp).specular,
                   local * glm::vec3(1.0f, 0.5f, 0.25f)));
  EXPECT_TRUE(Near(light_terms(setup_of(r.lights, glm::vec3(0.0f), false), r.m, v, kUp).specular,
                   glm::vec3(0.9f, 0.45f, 0.225f)));
}

TEST(LightingTerms, NoSpecularWhenLightIsBehindEvenIfHalfwayFacesNormal) {
  // f_i gate. n = (0,0,1).
  //  l = (0,1,0): n.l = 0 (not > 0); h = normalize(0,1,1), n.h = 0.7071 > 0 -> still 0.
  //  l = (0,0.8,-0.6): n.l = -0.6; h = normalize(0,0.8,0.4), n.h = 0.447 > 0 -> still 0.
  for (glm::vec4 p : {glm::vec4(0.0f, 1.0f, 0.0f, 0.0f), glm::vec4(0.0f, 0.8f, -0.6f, 0.0f)}) {
    for (float shininess : {0.0f, 1.0f}) {
      SpecularRig r(white_specular(p), false);
      r.m.shininess = shininess;
      SCOPED_TRACE(str(p));
      EXPECT_TRUE(Same(light_terms(setup_of(r.lights), r.m, kOrigin, kUp).specular, glm::vec3(0.0f)));
    }
  }
}

TEST(LightingTerms, ShininessZeroGivesFullSpecularEvenWhereHalfwayIsPerpendicular) {
  // Local viewer, V = (-3,0,4): e = normalize(-V) = (0.6,0,-0.8); l = (0,0.6,0.8), n.l = 0.8 > 0;
  // l + e = (0.6,0.6,0) -> h = (0.7071,0.7071,0), n.h = 0 exactly. With shininess 0:
  // (n.h)^0 = 1 -> s = s_m * s_l = (1, 0.5, 0.25). With shininess 1 the same point gives 0.
  SpecularRig r(white_specular(kLight34), true);
  const LightingSetup s = setup_of(r.lights, glm::vec3(0.0f), true);
  const glm::vec3 v{-3.0f, 0.0f, 4.0f};
  r.m.shininess = 0.0f;
  EXPECT_TRUE(Near(light_terms(s, r.m, v, kUp).specular, glm::vec3(1.0f, 0.5f, 0.25f)));
  r.m.shininess = 1.0f;
  EXPECT_TRUE(Near(light_terms(s, r.m, v, kUp).specular, glm::vec3(0.0f)));
  // And at an ordinary point (infinite viewer, n.h = 0.9487) shininess 0 still gives s_m * s_l.
  r.m.shininess = 0.0f;
  EXPECT_TRUE(Near(light_terms(setup_of(r.lights), r.m, kOrigin, kUp).specular, glm::vec3(1.0f, 0.5f, 0.25f)));
}

// ---------------------------------------------------------------------------------------------
// Spot lights. A spot at the eye-space origin pointing down -z; the point V is lit with the
// normal n = l (n.l = 1), m = 1 everywhere, light ambient 0.25, diffuse 0.5, specular 0 unless
// said, no attenuation (k = 1,0,0). Inside with factor f: primary = f * (0.25 + 0.5).

Light spot_at_origin(float cutoff, float exponent) {
  Light l = dark_light({0.0f, 0.0f, 0.0f, 1.0f});
  l.ambient = {0.25f, 0.25f, 0.25f, 1.0f};
  l.diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
  l.spot_direction = {0.0f, 0.0f, -1.0f};
  l.spot_cutoff = cutoff;
  l.spot_exponent = exponent;
  return l;
}

SurfaceMaterial white_material() {
  SurfaceMaterial m = black_material();
  m.ambient = m.diffuse = m.specular = glm::vec3(1.0f);
  return m;
}

// primary at eye point v, lit with n = normalize(-v) (facing the light at the origin).
glm::vec3 spot_primary(const Light& light, glm::vec3 v) {
  const std::vector<EyeLight> lights{prepare_light(light, false)};
  return light_terms(setup_of(lights), white_material(), v, glm::normalize(-v)).primary;
}

TEST(LightingSpot, ExactlyOnNinetyDegreeConeIsInside) {
  // V = (1,0,0): -l = (1,0,0), t = dot((1,0,0),(0,0,-1)) = 0 = cos 90 -> inside, 0^0 = 1.
  EXPECT_TRUE(Near(spot_primary(spot_at_origin(90.0f, 0.0f), {1.0f, 0.0f, 0.0f}), glm::vec3(0.75f)));
}

TEST(LightingSpot, ExactlyOnZeroDegreeConeIsInside) {
  // Cutoff 0: cos = 1. V = (0,0,-2) on the axis: t = 1 exactly -> inside, factor 1.
  EXPECT_TRUE(Near(spot_primary(spot_at_origin(0.0f, 0.0f), {0.0f, 0.0f, -2.0f}), glm::vec3(0.75f)));
  // Slightly off the axis: t < 1 -> outside.
  EXPECT_TRUE(Same(spot_primary(spot_at_origin(0.0f, 0.0f), {0.01f, 0.0f, -2.0f}), glm::vec3(0.0f)));
}

TEST(LightingSpot, JustInsideAndJustOutsideNinetyDegrees) {
  // V = (1,0,-0.01): t = 0.01 / |V| > 0 -> inside (factor 1 with exponent 0).
  // V = (1,0, 0.01): t < 0 -> outside: the whole bracket, ambient included, is zero.
  EXPECT_TRUE(Near(spot_primary(spot_at_origin(90.0f, 0.0f), {1.0f, 0.0f, -0.01f}), glm::vec3(0.75f)));
  EXPECT_TRUE(Same(spot_primary(spot_at_origin(90.0f, 0.0f), {1.0f, 0.0f, 0.01f}), glm::vec3(0.0f)));
}

TEST(LightingSpot, JustInsideAndJustOutsideSixtyDegrees) {
  // V = 2 (sin a, 0, -cos a): t = cos a. a = 59.9 deg: t = 0.50151 >= 0.5 inside;
  // a = 60.1 deg: t = 0.49849 < 0.5 outside.
  const float in = glm::radians(59.9f), out = glm::radians(60.1f);
  const Light l = spot_at_origin(60.0f, 0.0f);
  EXPECT_TRUE(Near(spot_primary(l, 2.0f * glm::vec3(std::sin(in), 0.0f, -std::cos(in))), glm::vec3(0.75f)));
  EXPECT_TRUE(Same(spot_primary(l, 2.0f * glm::vec3(std::sin(out), 0.0f, -std::cos(out))), glm::vec3(0.0f)));
}

TEST(LightingSpot, ExponentFallOffScalesEveryTerm) {
  // V = (3,0,-4): d = 5, -l = (0.6,0,-0.8), t = 0.8; exponent 3: 0.8^3 = 0.512.
  // primary = 0.512 * (0.25 + 0.5) = 0.384; with specular s_l = 1, shininess 0 (n.l = 1 > 0):
  // specular = 0.512.
  Light l = spot_at_origin(90.0f, 3.0f);
  l.specular = glm::vec4(1.0f);
  const std::vector<EyeLight> lights{prepare_light(l, false)};
  const glm::vec3 v{3.0f, 0.0f, -4.0f};
  const LightTerms t = light_terms(setup_of(lights), white_material(), v, glm::normalize(-v));
  EXPECT_TRUE(Near(t.primary, glm::vec3(0.384f)));
  EXPECT_TRUE(Near(t.specular, glm::vec3(0.512f)));
  // Exponent 128 on the axis (t = 1): 1^128 = 1.
  EXPECT_TRUE(Near(spot_primary(spot_at_origin(45.0f, 128.0f), {0.0f, 0.0f, -3.0f}), glm::vec3(0.75f)));
}

TEST(LightingSpot, SpotConeOnDirectionalLight) {
  // l = (0,0,1), s = (0,-0.6,-0.8): t = 0.8, exponent 2 -> 0.64 (cutoff 45 inside).
  // n = (0,0,1), n.l = 1: primary = 0.64 * (0.25 + 0.5) = 0.48. Cutoff 30: outside -> 0.
  Light l = spot_at_origin(45.0f, 2.0f);
  l.position = {0.0f, 0.0f, 1.0f, 0.0f};
  l.spot_direction = {0.0f, -3.0f, -4.0f};
  std::vector<EyeLight> lights{prepare_light(l, false)};
  EXPECT_TRUE(Near(light_terms(setup_of(lights), white_material(), kOrigin, kUp).primary, glm::vec3(0.48f)));
  l.spot_cutoff = 30.0f;
  lights = {prepare_light(l, false)};
  EXPECT_TRUE(Same(light_terms(setup_of(lights), white_material(), kOrigin, kUp).primary, glm::vec3(0.0f)));
  // Exactly on a 90 degree cone: s = (0,-1,0), t = dot((0,0,-1),(0,-1,0)) = 0 -> inside, 0^0 = 1.
  l.spot_cutoff = 90.0f;
  l.spot_exponent = 0.0f;
  l.spot_direction = {0.0f, -1.0f, 0.0f};
  lights = {prepare_light(l, false)};
  EXPECT_TRUE(Near(light_terms(setup_of(lights), white_material(), kOrigin, kUp).primary, glm::vec3(0.75f)));
}

// ---------------------------------------------------------------------------------------------
// Distance attenuation.

TEST(LightingAttenuation, OneOverQuadraticInDistance) {
  // Light at the origin, V = (0,0,-2): d = 2, l = (0,0,1) = n. Colours: ambient 0.3 (a_m red),
  // diffuse 0.6 (d_m green), specular 0.9 (s_m blue, shininess 0, n.l = 1 > 0).
  // Unattenuated: primary (0.3, 0.6, 0), specular (0, 0, 0.9); divide by k0 + 2 k1 + 4 k2.
  struct Case {
    float k0, k1, k2, denominator;
  } cases[] = {
      {1.0f, 0.0f, 0.0f, 1.0f},   // default: 1
      {2.0f, 0.0f, 0.0f, 2.0f},   // 2
      {0.0f, 1.0f, 0.0f, 2.0f},   // 1 * d = 2
      {0.0f, 0.0f, 1.0f, 4.0f},   // 1 * d^2 = 4
      {1.0f, 0.5f, 0.25f, 3.0f},  // 1 + 0.5 * 2 + 0.25 * 4 = 3
  };
  SurfaceMaterial m = black_material();
  m.ambient = {1.0f, 0.0f, 0.0f};
  m.diffuse = {0.0f, 1.0f, 0.0f};
  m.specular = {0.0f, 0.0f, 1.0f};
  for (const Case& k : cases) {
    SCOPED_TRACE(k.denominator);
    Light l = dark_light({0.0f, 0.0f, 0.0f, 1.0f});
    l.ambient = glm::vec4(0.3f);
    l.diffuse = glm::vec4(0.6f);
    l.specular = glm::vec4(0.9f);
    l.constant_attenuation = k.k0;
    l.linear_attenuation = k.k1;
    l.quadratic_attenuation = k.k2;
    const std::vector<EyeLight> lights{prepare_light(l, false)};
    const LightTerms t = light_terms(setup_of(lights), m, {0.0f, 0.0f, -2.0f}, kUp);
    EXPECT_TRUE(Near(t.primary, glm::vec3(0.3f, 0.6f, 0.0f) / k.denominator));
    EXPECT_TRUE(Near(t.specular, glm::vec3(0.0f, 0.0f, 0.9f) / k.denominator));
  }
}

TEST(LightingAttenuation, DirectionalLightIsNeverAttenuated) {
  // w = 0 with k = (2,1,1): factor stays 1; l = (0,0,1) = n -> diffuse 1 * 0.5.
  Light l = dark_light({0.0f, 0.0f, 1.0f, 0.0f});
  l.diffuse = glm::vec4(0.5f);
  l.constant_attenuation = 2.0f;
  l.linear_attenuation = 1.0f;
  l.quadratic_attenuation = 1.0f;
  const std::vector<EyeLight> lights{prepare_light(l, false)};
  EXPECT_TRUE(Near(light_terms(setup_of(lights), white_material(), {5.0f, 5.0f, -20.0f}, kUp).primary,
                   glm::vec3(0.5f)));
}

TEST(LightingAttenuation, PositionalLightWithWNotOne) {
  // P = (0,0,4,2) -> point (0,0,2). V = (2,0,2): P/w - V = (-2,0,0), d = 2, l = (-1,0,0);
  // n = (-1,0,0): n.l = 1; k2 = 1: 1 / 4 -> diffuse 0.25. (Using P.xyz unscaled would give
  // l = normalize(-2,0,2), d^2 = 8: 0.7071 / 8 = 0.088.) P = (0,0,-4,-2) is the same point.
  for (glm::vec4 p : {glm::vec4(0.0f, 0.0f, 4.0f, 2.0f), glm::vec4(0.0f, 0.0f, -4.0f, -2.0f)}) {
    SCOPED_TRACE(str(p));
    Light l = dark_light(p);
    l.diffuse = glm::vec4(1.0f);
    l.constant_attenuation = 0.0f;
    l.quadratic_attenuation = 1.0f;
    const std::vector<EyeLight> lights{prepare_light(l, false)};
    EXPECT_TRUE(Near(light_terms(setup_of(lights), white_material(), {2.0f, 0.0f, 2.0f}, {-1.0f, 0.0f, 0.0f}).primary,
                     glm::vec3(0.25f)));
  }
}

// ---------------------------------------------------------------------------------------------
// Alpha, clamping, separate specular, two-sided, several lights, input ranges, degenerate input.

TEST(LightingResult, AlphaIsDiffuseAlphaNotSummed) {
  // Three white lights and emission: rgb saturates, alpha stays d_m.a = 0.3.
  const std::vector<EyeLight> lights{prepare_light(Light::directional({0.0f, 0.0f, 1.0f}), false),
                                     prepare_light(Light::directional({0.0f, 1.0f, 1.0f}), false),
                                     prepare_light(Light::point({0.0f, 0.0f, 1.0f}), false)};
  SurfaceMaterial m = white_material();
  m.emission = glm::vec3(0.5f);
  m.alpha = 0.3f;
  const glm::vec4 c = light_surface(setup_of(lights, glm::vec3(0.2f)), m, kOrigin, kUp);
  EXPECT_EQ(c.a, 0.3f);
  EXPECT_TRUE(Near(glm::vec3(c), glm::vec3(1.0f)));
  // Alpha outside [0,1] is clamped.
  m.alpha = 1.5f;
  EXPECT_EQ(light_surface(setup_of(lights), m, kOrigin, kUp).a, 1.0f);
  m.alpha = -0.5f;
  EXPECT_EQ(light_surface(setup_of(lights), m, kOrigin, kUp).a, 0.0f);
}

TEST(LightingResult, LightColoursOutsideUnitRangeUsedAsGivenThenEachChannelClamped) {
  // l = (0,0.6,0.8), n.l = 0.8, d_l = (2, 0.5, -1), d_m = 1: terms 0.8 * d_l = (1.6, 0.4, -0.8)
  // (not clamped on input); the stored colour clamps each channel: (1, 0.4, 0).
  Light l = dark_light(kLight34);
  l.diffuse = {2.0f, 0.5f, -1.0f, 1.0f};
  const std::vector<EyeLight> lights{prepare_light(l, false)};
  const SurfaceMaterial m = white_material();
  EXPECT_TRUE(Near(light_terms(setup_of(lights), m, kOrigin, kUp).primary, glm::vec3(1.6f, 0.4f, -0.8f)));
  EXPECT_TRUE(Near(light_surface(setup_of(lights), m, kOrigin, kUp), glm::vec4(1.0f, 0.4f, 0.0f, 1.0f)));
  // A material above 1 and a global ambient above 1: a_m * a_g = 2 * 0.25 = 0.5, 1.5 * 2 = 3 -> 1.
  SurfaceMaterial bright = black_material();
  bright.ambient = {2.0f, 1.5f, -1.0f};
  const std::vector<EyeLight> none;
  EXPECT_TRUE(Near(light_terms(setup_of(none, {0.25f, 2.0f, 0.5f}), bright, kOrigin, kUp).primary,
                   glm::vec3(0.5f, 3.0f, -0.5f)));
  EXPECT_TRUE(Near(light_surface(setup_of(none, {0.25f, 2.0f, 0.5f}), bright, kOrigin, kUp),
                   glm::vec4(0.5f, 1.0f, 0.0f, 1.0f)));
}

TEST(LightingResult, SeparateSpecularClampsEachPartBeforeAdding) {
  // l = n = (0,0,1). d_l = (-0.5, 0.25, 1.5), d_m = 1: primary (-0.5, 0.25, 1.5).
  // s_l = (0.9, 0.25, 0.3), s_m = 1, shininess 0: specular (0.9, 0.25, 0.3).
  // Single colour: clamp(p + s) = clamp(0.4, 0.5, 1.8) = (0.4, 0.5, 1).
  // Separate: clamp(p) + clamp(s) = (0 + 0.9, 0.25 + 0.25, 1 + 0.3) = (0.9, 0.5, 1.3); the red
  // channel shows the difference (0.4 vs 0.9). light_surface documents rgb up to 2 here; the
  // framebuffer clamps the blue 1.3 to 1 when it stores it.
  Light l = dark_light({0.0f, 0.0f, 1.0f, 0.0f});
  l.diffuse = {-0.5f, 0.25f, 1.5f, 1.0f};
  l.specular = {0.9f, 0.25f, 0.3f, 1.0f};
  const std::vector<EyeLight> lights{prepare_light(l, false)};
  const SurfaceMaterial m = white_material();
  EXPECT_TRUE(Near(light_surface(setup_of(lights, glm::vec3(0.0f), false, false), m, kOrigin, kUp),
                   glm::vec4(0.4f, 0.5f, 1.0f, 1.0f)));
  EXPECT_TRUE(Near(light_surface(setup_of(lights, glm::vec3(0.0f), false, true), m, kOrigin, kUp),
                   glm::vec4(0.9f, 0.5f, 1.3f, 1.0f)));
}

TEST(LightingResult, BackFaceIsLitWithNegatedNormalAndBackMaterial) {
  // The surface's normal n = (0,0,-1) faces away from l = (0,0.6,0.8): the front gets only
  // a_m * a_l = 0.2 * 0.5 = 0.1. The caller lights the back with -n = (0,0,1) and the back
  // material: diffuse 0.8 * (0.5, 0.25, 1) = (0.4, 0.2, 0.8); specular (n.h)^2 = 0.9 (see
  // SpecularInfiniteViewer) * 0.5 = 0.45; ambient 0.2 * 0.5 = 0.1.
  // Sum (0.95, 0.75, 1.35) -> clamped (0.95, 0.75, 1), alpha of the back diffuse 0.5.
  Light l = dark_light(kLight34);
  l.ambient = glm::vec4(0.5f);
  l.diffuse = l.specular = glm::vec4(1.0f);
  const std::vector<EyeLight> lights{prepare_light(l, false)};
  SurfaceMaterial front = white_material();
  front.ambient = glm::vec3(0.2f);
  SurfaceMaterial back = black_material();
  back.ambient = glm::vec3(0.2f);
  back.diffuse = {0.5f, 0.25f, 1.0f};
  back.specular = glm::vec3(0.5f);
  back.shininess = 2.0f;
  back.alpha = 0.5f;
  const glm::vec3 n{0.0f, 0.0f, -1.0f};
  const glm::vec3 v{0.0f, 0.0f, -5.0f};
  const LightingSetup s = setup_of(lights);
  EXPECT_TRUE(Near(light_surface(s, front, v, n), glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)));
  EXPECT_TRUE(Near(light_surface(s, back, v, -n), glm::vec4(0.95f, 0.75f, 1.0f, 0.5f)));
}

TEST(LightingResult, SeveralLightsSum) {
  // V = origin, n = (0,0,1), a_m = d_m = 1, e_m = 0.05, a_g = 0.1:
  //  base: 0.05 + 0.1 = 0.15 each channel
  //  A directional (0,0,1), a_l (0,0.05,0), d_l (0.25,0,0): n.l = 1 -> (0.25, 0.05, 0)
  //  B directional (0,3,4), d_l (0,0.5,0): n.l = 0.8 -> (0, 0.4, 0)
  //  C spot at (0,0,2) pointing +z, away from V (t = -1 < cos 45): nothing, its ambient 1 neither
  //  D point at (0,0,2), d_l (0,0,1), k = (0,0,1): d = 2 -> 1/4, n.l = 1 -> (0, 0, 0.25)
  // Total (0.4, 0.6, 0.4).
  Light a = dark_light({0.0f, 0.0f, 1.0f, 0.0f});
  a.ambient = {0.0f, 0.05f, 0.0f, 1.0f};
  a.diffuse = {0.25f, 0.0f, 0.0f, 1.0f};
  Light b = dark_light(kLight34);
  b.diffuse = {0.0f, 0.5f, 0.0f, 1.0f};
  Light c = dark_light({0.0f, 0.0f, 2.0f, 1.0f});
  c.ambient = c.diffuse = glm::vec4(1.0f);
  c.spot_direction = {0.0f, 0.0f, 1.0f};
  c.spot_cutoff = 45.0f;
  Light d = dark_light({0.0f, 0.0f, 2.0f, 1.0f});
  d.diffuse = {0.0f, 0.0f, 1.0f, 1.0f};
  d.constant_attenuation = 0.0f;
  d.quadratic_attenuation = 1.0f;
  const std::vector<EyeLight> lights{prepare_light(a, false), prepare_light(b, false), prepare_light(c, false),
                                     prepare_light(d, false)};
  SurfaceMaterial m = black_material();
  m.ambient = m.diffuse = glm::vec3(1.0f);
  m.emission = glm::vec3(0.05f);
  EXPECT_TRUE(Near(light_terms(setup_of(lights, glm::vec3(0.1f)), m, kOrigin, kUp).primary,
                   glm::vec3(0.4f, 0.6f, 0.4f)));
}

bool all_finite(const glm::vec4& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

TEST(LightingResult, ZeroLengthNormalGivesNoNaN) {
  // n = 0: n.l = 0 -> no diffuse, no specular; ambient terms only:
  // e_m 0.1 + a_m * a_g (0.5 * 0.2) + a_m * a_l (0.5 * 0.2 for each of the two lights) = 0.4.
  Light dir = Light::directional({0.0f, 0.6f, 0.8f});
  dir.ambient = glm::vec4(0.2f);
  Light point = Light::point({1.0f, 2.0f, 3.0f});
  point.ambient = glm::vec4(0.2f);
  const std::vector<EyeLight> lights{prepare_light(dir, true), prepare_light(point, true)};
  SurfaceMaterial m = white_material();
  m.ambient = glm::vec3(0.5f);
  m.emission = glm::vec3(0.1f);
  for (bool local : {false, true}) {
    const glm::vec4 c = light_surface(setup_of(lights, glm::vec3(0.2f), local), m, {0.0f, 0.0f, -2.0f}, glm::vec3(0.0f));
    EXPECT_TRUE(Near(c, glm::vec4(0.4f, 0.4f, 0.4f, 1.0f))) << "local viewer " << local;
  }
}

TEST(LightingResult, PointAtTheLightAndAtTheEyeGivesNoNaN) {
  // V equal to the light's position (d = 0, l undefined) with k = (0,0,1) (denominator 0), and
  // V at the eye with local viewer (e undefined), shininess 0: every channel stays finite.
  // The light has no ambient and n.l = 0 (l undefined), so only a_m * a_g = 0.2 remains.
  Light l = Light::point({0.0f, 0.0f, 0.0f});
  l.ambient = glm::vec4(0.0f);
  l.constant_attenuation = 0.0f;
  l.quadratic_attenuation = 1.0f;
  const std::vector<EyeLight> lights{prepare_light(l, true)};
  for (bool local : {false, true}) {
    const glm::vec4 c = light_surface(setup_of(lights, glm::vec3(0.2f), local), white_material(), kOrigin, kUp);
    EXPECT_TRUE(all_finite(c)) << str(c);
    EXPECT_TRUE(Near(c, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f))) << "local viewer " << local;
  }
}

}  // namespace
