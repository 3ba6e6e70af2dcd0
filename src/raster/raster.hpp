// Rasterization: which pixel centres a TriangleSetup covers, handed to the fragment stage.
// Reference: the unreduced 24.8 edge functions evaluated from scratch at every pixel of the
// bounding box (the executable specification). Tiled: the reduced edge equations stepped
// across the part of the triangle inside one tile.
#pragma once

#include "framebuffer/framebuffer_view.hpp"
#include "setup/setup.hpp"

namespace shade::detail {

void raster_reference(const TriangleSetup& t, const FramebufferView& fb);
void raster_tile(const TriangleSetup& t, const Rect& tile, const FramebufferView& fb);

// Lines and points (the same code serves both back ends; `area` limits the pixels written).
void raster_line(const LineSetup& l, const Rect& area, const FramebufferView& fb);
void raster_point(const PointSetup& p, const Rect& area, const FramebufferView& fb);

// Any primitive: in one tile, or (reference) everywhere.
void raster_primitive_tile(const SetupHeader& p, const Rect& tile, const FramebufferView& fb);
void raster_primitive_reference(const SetupHeader& p, const FramebufferView& fb);

// True when the reduced edge equations leave some pixel of `r` possibly covered (a
// conservative test of the rectangle's corners against each edge, used by binning).
bool may_cover(const TriangleSetup& t, const Rect& r);

}  // namespace shade::detail
