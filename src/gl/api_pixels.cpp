// glReadPixels (GL 2.1 section 4.3.2): colour (RGBA, RGB, one channel, luminance) and
// DEPTH_COMPONENT in every GL 1.1 integer type and FLOAT, packed with the glPixelStore pack
// parameters. Depth is quantized to the context's GL_DEPTH_BITS, as Mesa's fixed-point depth
// buffer reads back. Pixels outside the framebuffer are left unchanged.
#include "context.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace shade::gl;

namespace {

int type_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
  }
}

int format_components(GLenum format) {
  switch (format) {
    case GL_RGBA: return 4;
    case GL_RGB: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT: return 1;
    default: return 0;
  }
}

// Stores v in [0, 1] as `type` (GL 2.1 table 4.7: unsigned round(v (2^b - 1)), signed
// round((v (2^b - 1) - 1) / 2)).
void store(GLenum type, double v, unsigned char* p, bool swap) {
  v = std::clamp(v, 0.0, 1.0);
  auto put = [&](auto x) {
    unsigned char bytes[sizeof x];
    std::memcpy(bytes, &x, sizeof x);
    if (swap) std::reverse(bytes, bytes + sizeof x);
    std::memcpy(p, bytes, sizeof x);
  };
  switch (type) {
    case GL_UNSIGNED_BYTE: put(GLubyte(std::lround(v * 255.0))); break;
    case GL_BYTE: put(GLbyte(std::lround((v * 255.0 - 1.0) / 2.0))); break;
    case GL_UNSIGNED_SHORT: put(GLushort(std::lround(v * 65535.0))); break;
    case GL_SHORT: put(GLshort(std::lround((v * 65535.0 - 1.0) / 2.0))); break;
    case GL_UNSIGNED_INT: put(GLuint(std::llround(v * 4294967295.0))); break;
    case GL_INT: put(GLint(std::llround((v * 4294967295.0 - 1.0) / 2.0))); break;
    case GL_FLOAT: put(GLfloat(v)); break;
    default: break;
  }
}

// The colour components `format` takes from a pixel (0-1 each), in order.
int components_of(GLenum format, const std::uint8_t* px, double out[4]) {
  const double r = px[0] / 255.0, g = px[1] / 255.0, b = px[2] / 255.0, a = px[3] / 255.0;
  switch (format) {
    case GL_RGBA: out[0] = r; out[1] = g; out[2] = b; out[3] = a; return 4;
    case GL_RGB: out[0] = r; out[1] = g; out[2] = b; return 3;
    case GL_RED: out[0] = r; return 1;
    case GL_GREEN: out[0] = g; return 1;
    case GL_BLUE: out[0] = b; return 1;
    case GL_ALPHA: out[0] = a; return 1;
    case GL_LUMINANCE: out[0] = std::min(1.0, r + g + b); return 1;  // L = R + G + B, clamped
    case GL_LUMINANCE_ALPHA: out[0] = std::min(1.0, r + g + b); out[1] = a; return 2;
    default: return 0;
  }
}

}  // namespace

namespace shade::gl {
// A stored depth as the fixed-point depth buffer of `bits` bits holds it.
double quantize_depth(float d, int bits) {
  const double scale = std::ldexp(1.0, bits) - 1.0;
  return std::round(double(std::clamp(d, 0.0f, 1.0f)) * scale) / scale;
}
}  // namespace shade::gl

extern "C" {

GLAPI void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                   GLvoid* pixels) {
  Context* c = current();
  if (c == nullptr || !outside_begin_end(*c, "glReadPixels")) return;
  if (width < 0 || height < 0) return set_error(*c, GL_INVALID_VALUE, "glReadPixels");
  if (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX) {
    // RGBA mode and no stencil buffer (GL 2.1 section 4.3.2).
    return set_error(*c, GL_INVALID_OPERATION, "glReadPixels");
  }
  const int n = format_components(format);
  const int s = type_bytes(type);
  if (n == 0 || s == 0) return set_error(*c, GL_INVALID_ENUM, "glReadPixels");
  if (format == GL_DEPTH_COMPONENT && c->depth_bits == 0) return set_error(*c, GL_INVALID_OPERATION, "glReadPixels");
  if (pixels == nullptr || width == 0 || height == 0) return;
  if (!ensure_framebuffer(*c)) return;
  finish(*c);

  // Row stride in bytes (GL 2.1 equation 3.13) and the skipped start.
  const PixelStore& ps = c->pack;
  const std::size_t row_pixels = std::size_t(ps.row_length > 0 ? ps.row_length : width);
  const std::size_t raw = row_pixels * std::size_t(n) * std::size_t(s);
  const std::size_t k = std::size_t(ps.alignment);
  const std::size_t stride = std::size_t(s) >= k ? raw : (raw + k - 1) / k * k;
  unsigned char* base = static_cast<unsigned char*>(pixels) + std::size_t(ps.skip_rows) * stride +
                        std::size_t(ps.skip_pixels) * std::size_t(n) * std::size_t(s);
  const bool swap = ps.swap_bytes && s > 1;
  const shade::Framebuffer& fb = *c->framebuffer;
  for (GLsizei j = 0; j < height; ++j) {
    const std::int64_t fy = std::int64_t(y) + j;
    if (fy < 0 || fy >= fb.height()) continue;
    unsigned char* row = base + std::size_t(j) * stride;
    for (GLsizei i = 0; i < width; ++i) {
      const std::int64_t fx = std::int64_t(x) + i;
      if (fx < 0 || fx >= fb.width()) continue;
      unsigned char* out = row + std::size_t(i) * std::size_t(n) * std::size_t(s);
      if (format == GL_DEPTH_COMPONENT) {
        const double d = quantize_depth(fb.depth_row(int(fy))[fx], c->depth_bits);
        if (type == GL_FLOAT) {
          const GLfloat f = GLfloat(d);
          std::memcpy(out, &f, 4);
          if (swap) std::reverse(out, out + 4);
        } else {
          store(type, d, out, swap);
        }
        continue;
      }
      double v[4];
      const int m = components_of(format, fb.row(int(fy)) + 4 * fx, v);
      for (int q = 0; q < m; ++q) store(type, v[q], out + q * s, swap);
    }
  }
}

}  // extern "C"
