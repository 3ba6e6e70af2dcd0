// A current OSMesa context on a small RGBA buffer for the GL unit tests, through the public C API
// only (the tests link libshadegl like any program).
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#define GL_PHONG_HINT_WIN 0x80EB
#endif

class GlTest : public ::testing::Test {
protected:
  static constexpr int kWidth = 64, kHeight = 64;

  void SetUp() override {
    pixels_.assign(std::size_t(kWidth) * kHeight * 4, 0);
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    ASSERT_NE(context_, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
  }
  void TearDown() override {
    if (context_) OSMesaDestroyContext(context_);
  }

  // The pixel at window (x, y) after glFinish; rows are bottom first.
  std::array<int, 4> pixel(int x, int y) {
    glFinish();
    const std::uint8_t* p = pixels_.data() + (std::size_t(y) * kWidth + std::size_t(x)) * 4;
    return {p[0], p[1], p[2], p[3]};
  }

  // A quad over the whole viewport at z (identity matrices), with normal (0, 0, nz).
  static void full_screen_quad(float z = 0.0f, float nz = 1.0f) {
    glNormal3f(0.0f, 0.0f, nz);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, z);
    glVertex3f(1.0f, -1.0f, z);
    glVertex3f(1.0f, 1.0f, z);
    glVertex3f(-1.0f, 1.0f, z);
    glEnd();
  }

  std::vector<std::uint8_t> pixels_;
  OSMesaContext context_ = nullptr;
};

// Rounds a colour in [0, 1] to the 8-bit value the framebuffer stores (spec section 1).
inline int to8(double c) { return int(c * 255.0 + 0.5); }
