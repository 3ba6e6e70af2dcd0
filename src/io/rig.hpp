// The default light rig, used when neither the model files nor the user give a light: a
// headlight (a directional light from the eye, so every visible face is lit) plus a stronger key
// light from the upper left, both in eye coordinates so that the rig follows any camera.
#pragma once

#include <shade/shade.hpp>

#include <vector>

namespace shade::io {

// Two eye-space directional lights:
//   key:       towards (-0.5, 0.7, 0.5) (upper left, in front), diffuse 0.65, specular 0.6
//   headlight: towards (0, 0, 1) (the eye),                     diffuse 0.45, specular 0.2
// Facing the eye, a surface gets 0.45 + 0.65 * 0.50 = 0.78 of its diffuse colour (the key's n.l
// there is 0.5 / |(-0.5, 0.7, 0.5)| = 0.50), plus the light model's ambient: bright, never
// clipped for a diffuse of 0.8 and below, with a visible gradient from the key.
std::vector<Light> default_rig();

}  // namespace shade::io
