// The accumulation buffer (GL 2.1 section 4.2.4): glAccum (ACCUM, LOAD, RETURN, MULT, ADD),
// glClearAccum, its part of glClear, and GL_ACCUM_*_BITS / GL_ACCUM_CLEAR_VALUE. The buffer holds
// four signed 16-bit values a pixel, v / 32767 (Mesa's RGBA_SNORM16, the 16 bits a channel Mesa
// gives a context that asks for any), and every operation does Mesa's arithmetic on them
// (float products truncated to 16 bits), so that results match Mesa's to the bit; where Mesa's
// 16-bit sums wrap around, these saturate (GL leaves overflow undefined). The operations cover
// the framebuffer inside the scissor box when the scissor test is on; RETURN writes through the
// colour write mask and nothing else (GL: pixel ownership, scissor, dither and masks only).
#include "context.hpp"
#include "query.hpp"

#include <algorithm>
#include <cmath>
#include <new>

using namespace shade::gl;

namespace {

constexpr float kSnormScale = 32767.0f;

std::int16_t saturate16(std::int32_t v) { return std::int16_t(std::clamp(v, -32768, 32767)); }

// The accumulation buffer for the bound framebuffer's size, made (zeroed) when the size changed;
// nullptr (after GL_OUT_OF_MEMORY) when it cannot be had.
std::int16_t* accum_buffer(Context& c, const char* where) {
  if (c.accum_width != c.width || c.accum_height != c.height || c.accum.empty()) {
    try {
      c.accum.assign(std::size_t(c.width) * std::size_t(c.height) * 4, 0);
    } catch (const std::bad_alloc&) {
      c.accum.clear();
      c.accum.shrink_to_fit();
      c.accum_width = c.accum_height = 0;
      set_error(c, GL_OUT_OF_MEMORY, where);
      return nullptr;
    }
    c.accum_width = c.width;
    c.accum_height = c.height;
  }
  return c.accum.data();
}

// The pixels an operation covers: the framebuffer, cut by the scissor box when it is on.
shade::Rect covered(const Context& c) {
  int x0 = 0, y0 = 0, x1 = c.width, y1 = c.height;
  if (c.scissor_test) {
    x0 = std::max(x0, c.scissor_x);
    y0 = std::max(y0, c.scissor_y);
    x1 = int(std::min<std::int64_t>(x1, std::int64_t(c.scissor_x) + c.scissor_width));
    y1 = int(std::min<std::int64_t>(y1, std::int64_t(c.scissor_y) + c.scissor_height));
  }
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

// A colour buffer pixel as the user's buffer stores it, each channel in [0, 1]: the framebuffer
// of a 5-6-5 or alpha-less OSMesa format is an RGBA8 shadow that holds more than the buffer does.
glm::vec4 stored_color(const Context& c, const std::uint8_t* p) {
  glm::vec4 v(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f);
  switch (c.format) {
    case OSMESA_RGB_565: {
      // Rounded to 5, 6 and 5 bits as the shadow's conversion does (context.cpp's to_user).
      const unsigned r = (p[0] * 31u + 127u) / 255u, g = (p[1] * 63u + 127u) / 255u, b = (p[2] * 31u + 127u) / 255u;
      return {float(r << 3 | r >> 2) / 255.0f, float(g << 2 | g >> 4) / 255.0f, float(b << 3 | b >> 2) / 255.0f, 1.0f};
    }
    case OSMESA_RGB: case OSMESA_BGR: v.a = 1.0f; return v;
    default: return v;
  }
}

// v clamped to [lo, hi], NaN (a NaN or infinite glAccum value times a zero colour) to 0: GL
// leaves such values undefined, and the conversion to an integer must stay defined.
float clamp_number(float v, float lo, float hi) { return v == v ? std::clamp(v, lo, hi) : 0.0f; }

// Mesa's float to 8-bit conversion: clamped, times 255, rounded to nearest even.
std::uint8_t to_unorm8(float v) {
  return std::uint8_t(std::lrint(clamp_number(v, 0.0f, 1.0f) * 255.0f));
}

// LOAD (acc = colour x value) and ACCUM (acc += colour x value).
void load_or_accumulate(Context& c, std::int16_t* acc, const shade::Rect& r, float value, bool load) {
  const float scale = value * kSnormScale;
  for (int y = r.y; y < r.y + r.height; ++y) {
    const std::uint8_t* row = c.framebuffer->row(y);
    std::int16_t* a = acc + (std::size_t(y) * std::size_t(c.width) + std::size_t(r.x)) * 4;
    for (int x = r.x; x < r.x + r.width; ++x, a += 4) {
      const glm::vec4 color = stored_color(c, row + 4 * x);
      for (int k = 0; k < 4; ++k) {
        // The float product truncated to an integer, as Mesa's (GLshort) cast does.
        const std::int32_t v = std::int32_t(clamp_number(color[k] * scale, -32768.0f, 32767.0f));
        a[k] = load ? std::int16_t(v) : saturate16(a[k] + v);
      }
    }
  }
}

// ADD (acc += value) and MULT (acc *= value).
void add_or_multiply(Context& c, std::int16_t* acc, const shade::Rect& r, float value, bool add) {
  const std::int32_t increment = std::int32_t(clamp_number(value * kSnormScale, -65536.0f, 65536.0f));
  for (int y = r.y; y < r.y + r.height; ++y) {
    std::int16_t* a = acc + (std::size_t(y) * std::size_t(c.width) + std::size_t(r.x)) * 4;
    for (int i = 0; i < 4 * r.width; ++i)
      a[i] = add ? saturate16(a[i] + increment)
                 : std::int16_t(clamp_number(float(a[i]) * value, -32768.0f, 32767.0f));
  }
}

// RETURN: colour = acc x value, clamped, through the colour write mask.
void return_colors(Context& c, const std::int16_t* acc, const shade::Rect& r, float value) {
  const float scale = value / kSnormScale;
  const std::array<bool, 4> mask = written_color_mask(c);
  for (int y = r.y; y < r.y + r.height; ++y) {
    std::uint8_t* row = c.framebuffer->row(y);
    const std::int16_t* a = acc + (std::size_t(y) * std::size_t(c.width) + std::size_t(r.x)) * 4;
    for (int x = r.x; x < r.x + r.width; ++x, a += 4)
      for (int k = 0; k < 4; ++k)
        if (mask[std::size_t(k)]) row[4 * x + k] = to_unorm8(float(a[k]) * scale);
  }
  c.shadow_dirty = true;
}

void accum(Context& c, GLenum op, float value) {
  if (!outside_begin_end(c, "glAccum")) return;
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    return set_error(c, GL_INVALID_ENUM, "glAccum");
  if (c.accum_bits == 0) return set_error(c, GL_INVALID_OPERATION, "glAccum");
  // Like Mesa: nothing happens in selection and feedback mode, which write no pixels.
  if (c.render_mode != GL_RENDER || !ensure_framebuffer(c)) return;
  const shade::Rect r = covered(c);
  if (r.width == 0 || r.height == 0) return;
  std::int16_t* acc = accum_buffer(c, "glAccum");
  if (acc == nullptr) return;
  // The colour buffer is read or written here: every queued draw lands first.
  c.renderer.finish();
  switch (op) {
    // ACCUM and LOAD read the read buffer: under glReadBuffer(GL_NONE) there is nothing to read
    // (no error, as Mesa).
    case GL_ACCUM:
      if (value != 0.0f && c.read_buffer != GL_NONE) load_or_accumulate(c, acc, r, value, false);
      break;
    case GL_LOAD:
      if (c.read_buffer != GL_NONE) load_or_accumulate(c, acc, r, value, true);
      break;
    case GL_RETURN: return_colors(c, acc, r, value); break;
    case GL_MULT:
      if (value != 1.0f) add_or_multiply(c, acc, r, value, false);
      break;
    default:
      if (value != 0.0f) add_or_multiply(c, acc, r, value, true);
      break;
  }
}

}  // namespace

namespace shade::gl {

void clear_accum(Context& c) {
  if (c.accum_bits == 0 || c.width == 0 || c.height == 0) return;
  const shade::Rect r = covered(c);
  if (r.width == 0 || r.height == 0) return;
  std::int16_t* acc = accum_buffer(c, "glClear");
  if (acc == nullptr) return;
  // Mesa's FLOAT_TO_SHORT: (int(65535 v) - 1) / 2, the division truncating.
  std::int16_t value[4];
  for (int k = 0; k < 4; ++k) value[k] = std::int16_t((std::int32_t(65535.0f * c.accum_clear[k]) - 1) / 2);
  for (int y = r.y; y < r.y + r.height; ++y) {
    std::int16_t* a = acc + (std::size_t(y) * std::size_t(c.width) + std::size_t(r.x)) * 4;
    for (int x = 0; x < r.width; ++x, a += 4) std::copy(value, value + 4, a);
  }
}

bool query_accum(const Context& c, GLenum pname, Value& out) {
  switch (pname) {
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
      out = integers({double(c.accum_bits)});
      return true;
    case GL_ACCUM_CLEAR_VALUE: out = vec(c.accum_clear, 4, Kind::Normalized); return true;
    default: return false;
  }
}

}  // namespace shade::gl

extern "C" {

GLAPI void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
  dispatch([=](Context& c) { accum(c, op, value); });
}

GLAPI void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  dispatch([=](Context& c) {
    if (!outside_begin_end(c, "glClearAccum")) return;
    auto clamp = [](float v) { return clamp_number(v, -1.0f, 1.0f); };
    c.accum_clear = {clamp(red), clamp(green), clamp(blue), clamp(alpha)};
  });
}

}  // extern "C"
