// aiLight -> shade::Light (light_map.hpp): node transform, per-format spot cones, attenuation
// guards. Angles: Assimp's in radians, GL's cutoff in degrees.
#include "io/light_map.hpp"

#include <assimp/light.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shade::io {

namespace {

constexpr float kPi = glm::pi<float>();
constexpr float kDegreesPerRadian = 180.0f / kPi;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(m[c].x) || !std::isfinite(m[c].y) || !std::isfinite(m[c].z) || !std::isfinite(m[c].w))
      return false;
  return true;
}

bool full_angle_format(SourceFormat f) {
  return f == SourceFormat::Collada || f == SourceFormat::Fbx || f == SourceFormat::Blend ||
         f == SourceFormat::ThreeDs || f == SourceFormat::Ase;
}

std::string number(float v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", double(v));
  return buffer;
}

float clean(float v, float fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

LightFacts read_light_facts(const aiLight& l) {
  LightFacts f;
  switch (l.mType) {
    case aiLightSource_DIRECTIONAL: f.kind = LightKind::Directional; break;
    case aiLightSource_POINT: f.kind = LightKind::Point; break;
    case aiLightSource_SPOT: f.kind = LightKind::Spot; break;
    case aiLightSource_AMBIENT: f.kind = LightKind::Ambient; break;
    case aiLightSource_AREA: f.kind = LightKind::Area; break;
    default: f.kind = LightKind::Undefined; break;
  }
  f.name = l.mName.C_Str();
  f.position = {l.mPosition.x, l.mPosition.y, l.mPosition.z};
  f.direction = {l.mDirection.x, l.mDirection.y, l.mDirection.z};
  f.ambient = {l.mColorAmbient.r, l.mColorAmbient.g, l.mColorAmbient.b};
  f.diffuse = {l.mColorDiffuse.r, l.mColorDiffuse.g, l.mColorDiffuse.b};
  f.specular = {l.mColorSpecular.r, l.mColorSpecular.g, l.mColorSpecular.b};
  f.constant = l.mAttenuationConstant;
  f.linear = l.mAttenuationLinear;
  f.quadratic = l.mAttenuationQuadratic;
  f.inner_cone = l.mAngleInnerCone;
  f.outer_cone = l.mAngleOuterCone;
  return f;
}

SpotCone spot_cone(SourceFormat format, float inner, float outer) {
  SpotCone cone;
  if (!std::isfinite(outer) || outer >= 2.0f * kPi - 1e-3f || outer <= 0.0f) return cone;  // no cone
  inner = std::clamp(clean(inner, 0.0f), 0.0f, outer);

  if (format == SourceFormat::Collada) {
    // inner is <falloff_angle>, the full cone; outer - inner = acos(0.1^(1/falloff_exponent)).
    const float full_degrees = inner * kDegreesPerRadian;
    cone.cutoff_degrees = full_degrees >= 179.0f ? 180.0f : std::min(full_degrees * 0.5f, 90.0f);
    const double spread = double(outer) - double(inner);
    if (spread <= 1e-6) {
      cone.exponent = 128.0f;
    } else if (spread < double(kPi) / 2.0) {
      cone.exponent = float(std::clamp(std::log(0.1) / std::log(std::cos(spread)), 0.0, 128.0));
    } else {
      cone.exponent = 0.0f;
    }
    return cone;
  }

  float inner_half = inner, outer_half = outer;
  if (full_angle_format(format) || outer > kPi / 2.0f + 1e-4f) {
    inner_half *= 0.5f;
    outer_half *= 0.5f;
  }
  cone.cutoff_degrees = std::clamp(outer_half * kDegreesPerRadian, 0.0f, 90.0f);
  const float penumbra_degrees = (outer_half - inner_half) * kDegreesPerRadian;
  const float middle = 0.5f * (inner_half + outer_half);
  if (penumbra_degrees >= 1.0f && middle < kPi / 2.0f) {
    const double c = std::cos(double(middle));
    cone.exponent = float(std::clamp(std::log(0.5) / std::log(c), 0.0, 128.0));
  }
  return cone;
}

Attenuation guard_attenuation(SourceFormat format, Attenuation a, const std::string& who,
                              std::vector<std::string>& notes) {
  auto clean_term = [&](float& v, const char* name) {
    if (!std::isfinite(v) || v < 0.0f) {
      notes.push_back(who + ": " + name + " attenuation " + number(v) + " replaced by 0");
      v = 0.0f;
    }
  };
  if (format != SourceFormat::Collada && format != SourceFormat::Gltf && a.constant == 0.0f && a.linear == 1.0f &&
      a.quadratic == 0.0f) {
    // aiLight's own default, which the readers of formats without attenuation (NFF, OpenGEX,
    // AC3D, ...) leave in place: 1/d would dim their lights with distance in scene units.
    notes.push_back(who + ": attenuation (0, 1, 0), Assimp's default, read as none (1, 0, 0)");
    return {1.0f, 0.0f, 0.0f};
  }
  clean_term(a.constant, "constant");
  clean_term(a.linear, "linear");
  clean_term(a.quadratic, "quadratic");
  if (format == SourceFormat::Fbx && a.constant < 1.0f) {
    notes.push_back(who + ": FBX constant attenuation " + number(a.constant) + " raised to 1");
    a.constant = 1.0f;
  }
  if (a.constant == 0.0f && a.linear == 0.0f && a.quadratic == 0.0f) {
    notes.push_back(who + ": attenuation (0, 0, 0) replaced by (1, 0, 0)");
    a.constant = 1.0f;
  } else if (a.constant < kMinConstantAttenuation) {
    a.constant = kMinConstantAttenuation;
  }
  return a;
}

MappedLight map_light(const LightFacts& f, const glm::mat4& world_from_light, SourceFormat format, float intensity) {
  MappedLight out;
  const std::string who = "light '" + f.name + "'";
  // A light's own ambient colour: glTF has none (Assimp copies colour x intensity into it), and
  // Assimp's Blender reader copies the colour likewise; an ambient equal to the diffuse colour is
  // such a copy (a light that lit the whole scene with its full colour would wash it out).
  const bool copied_ambient = format == SourceFormat::Gltf || (f.ambient == f.diffuse && f.ambient != glm::vec3(0.0f));
  if (copied_ambient && format != SourceFormat::Gltf && f.kind != LightKind::Ambient)
    out.notes.push_back(who + ": ambient colour equal to the diffuse one, a reader's copy; not used");
  const glm::vec3 ambient = (copied_ambient && f.kind != LightKind::Ambient ? glm::vec3(0.0f) : f.ambient) * intensity;
  const glm::vec3 diffuse = f.diffuse * intensity, specular = f.specular * intensity;
  if (!finite(ambient) || !finite(diffuse) || !finite(specular)) {
    out.notes.push_back(who + ": a colour is NaN or infinite; light ignored");
    return out;
  }
  if (ambient == glm::vec3(0.0f) && diffuse == glm::vec3(0.0f) && specular == glm::vec3(0.0f)) {
    // Black lights light nothing, yet would keep the default rig away (OpenGEX files arrive
    // with black lights, Quick3D's default light is black).
    out.notes.push_back(who + ": no colour (black); ignored");
    return out;
  }
  if (f.kind == LightKind::Ambient) {
    // Collada's <ambient> (Blender's hemi lights, too) puts its colour in ambient; some
    // importers put it in diffuse.
    out.ambient = (ambient != glm::vec3(0.0f)) ? ambient : diffuse;
    return out;
  }
  if (f.kind == LightKind::Undefined) {
    out.notes.push_back(who + ": unsupported light type; ignored");
    return out;
  }
  if (!finite(world_from_light) || !finite(f.position) || !finite(f.direction)) {
    out.notes.push_back(who + ": position or direction is NaN or infinite; light ignored");
    return out;
  }

  Light light;
  light.ambient = glm::vec4(ambient, 1.0f);
  light.diffuse = glm::vec4(diffuse, 1.0f);
  light.specular = glm::vec4(specular, 1.0f);
  const glm::vec3 position = glm::vec3(world_from_light * glm::vec4(f.position, 1.0f));
  glm::vec3 direction = glm::mat3(world_from_light) * f.direction;
  const float length = glm::length(direction);
  if (!(length > 1e-20f) || !std::isfinite(length)) {
    if (f.kind == LightKind::Directional || f.kind == LightKind::Spot)
      out.notes.push_back(who + ": direction has no length; using -z");
    direction = {0.0f, 0.0f, -1.0f};
  } else {
    direction /= length;
  }

  if (f.kind == LightKind::Directional) {
    // GL's position of a directional light points towards the light.
    light.position = glm::vec4(-direction, 0.0f);
    out.light = light;
    return out;
  }
  if (f.kind == LightKind::Area) out.notes.push_back(who + ": area light drawn as a point light");
  light.position = glm::vec4(position, 1.0f);
  const Attenuation att = guard_attenuation(format, {f.constant, f.linear, f.quadratic}, who, out.notes);
  light.constant_attenuation = att.constant;
  light.linear_attenuation = att.linear;
  light.quadratic_attenuation = att.quadratic;
  if (f.kind == LightKind::Spot) {
    const SpotCone cone = spot_cone(format, f.inner_cone, f.outer_cone);
    light.spot_direction = direction;
    light.spot_cutoff = cone.cutoff_degrees;
    light.spot_exponent = cone.exponent;
    if (cone.cutoff_degrees == 180.0f) out.notes.push_back(who + ": spot light without a cone drawn as a point light");
  }
  out.light = light;
  return out;
}

}  // namespace shade::io
