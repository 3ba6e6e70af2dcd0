// The built-in demo: a matte, a plastic and a metal object on a floor under a directional light,
// a spot light and a glowing bulb, rendered as one labelled panel per shading model.
#pragma once

#include <shade/shade.hpp>

#include <span>

namespace shade_demo {

// The demo scene shaded with `shading`, framed for a viewport of `aspect` = width / height.
shade::Scene make_demo_scene(float aspect, shade::Shading shading);

// The label of a panel: "flat", "Gouraud" or "Phong".
const char* panel_label(shade::Shading shading);

// A width x height image of the demo cut into one panel per entry of `panels`, left to right,
// each with the same camera and a label naming its shading model. Fails when the image is
// narrower than one pixel per panel or the size is outside Framebuffer's limits.
shade::Expected<shade::Framebuffer> render_demo(shade::Renderer& renderer, int width, int height,
                                                std::span<const shade::Shading> panels);

}  // namespace shade_demo
