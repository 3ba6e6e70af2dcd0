// Unit tests of src/framebuffer: size checks of create() and wrap(), addressing of rows and
// pixels with y up (owned storage, and caller memory with a row length, bottom or top row
// first), clears with a colour mask and an area, read-back, and PNG output errors.
#include "support/raster_probe.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace shade::test {
namespace {

using Rgba = std::array<std::uint8_t, 4>;

TEST(Framebuffer, CreateRejectsSizesOutsideOneToKMaxSize) {
  ASSERT_EQ(Framebuffer::kMaxSize, 16384);
  const int bad[][2] = {{0, 10}, {10, 0}, {0, 0}, {-1, 5}, {5, -3}, {16385, 1}, {1, 16385}, {-2147483647 - 1, 1}};
  for (const auto& s : bad) {
    const auto fb = Framebuffer::create(s[0], s[1]);
    ASSERT_FALSE(fb) << s[0] << "x" << s[1];
    // The message names the size it refused.
    EXPECT_NE(fb.message().find(std::to_string(s[0]) + "x" + std::to_string(s[1])), std::string::npos) << fb.message();
  }
  for (const auto& s : {std::array<int, 2>{1, 1}, std::array<int, 2>{16384, 1}, std::array<int, 2>{1, 16384}}) {
    const auto fb = Framebuffer::create(s[0], s[1]);
    ASSERT_TRUE(fb) << fb.message();
    EXPECT_EQ(fb->width(), s[0]);
    EXPECT_EQ(fb->height(), s[1]);
  }
}

TEST(Framebuffer, CreateStartsBlackWithDepthOne) {
  auto fb = Framebuffer::create(3, 2);
  ASSERT_TRUE(fb);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      EXPECT_EQ(fb->pixel(x, y), (Rgba{0, 0, 0, 0}));
      EXPECT_EQ(fb->depth(x, y), 1.0f);
    }
}

// Row y = 0 is the bottom row; to_rgba_top_down() puts it last.
TEST(Framebuffer, RowsAreAddressedWithYUp) {
  auto fb = Framebuffer::create(4, 3);
  ASSERT_TRUE(fb);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      std::uint8_t* p = fb->row(y) + 4 * x;
      p[0] = std::uint8_t(x);
      p[1] = std::uint8_t(y);
      p[2] = 7;
      p[3] = 255;
      fb->depth_row(y)[x] = float(10 * y + x);
    }
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(fb->pixel(x, y), (Rgba{std::uint8_t(x), std::uint8_t(y), 7, 255}));
      EXPECT_EQ(fb->depth(x, y), float(10 * y + x));
    }
  const std::vector<std::uint8_t> image = fb->to_rgba_top_down();
  ASSERT_EQ(image.size(), 4u * 3u * 4u);
  // Image row 0 is window row 2; pixel (1, 2) is at byte 4 * 1, pixel (3, 0) at (2 * 4 + 3) * 4.
  EXPECT_EQ(image[4 * 1 + 0], 1);
  EXPECT_EQ(image[4 * 1 + 1], 2);
  EXPECT_EQ(image[(2 * 4 + 3) * 4 + 0], 3);
  EXPECT_EQ(image[(2 * 4 + 3) * 4 + 1], 0);
  // Outside the framebuffer: transparent black and depth 1.
  EXPECT_EQ(fb->pixel(-1, 0), (Rgba{0, 0, 0, 0}));
  EXPECT_EQ(fb->pixel(4, 0), (Rgba{0, 0, 0, 0}));
  EXPECT_EQ(fb->pixel(0, 3), (Rgba{0, 0, 0, 0}));
  EXPECT_EQ(fb->depth(0, -1), 1.0f);
}

// Caller memory: 5 x 3 pixels in rows of 7 (two padding pixels), bottom row first or top row
// first. Pixel (x, y) is at byte 4 (7 y + x), or 4 (7 (2 - y) + x) with the top row first.
TEST(Framebuffer, WrapAddressesCallerMemoryWithRowLength) {
  for (bool top_first : {false, true}) {
    std::vector<std::uint8_t> memory(7 * 3 * 4, 0xAB);
    auto fb = Framebuffer::wrap(memory.data(), 5, 3, 7, top_first);
    ASSERT_TRUE(fb) << fb.message();
    auto at = [&](int x, int y) { return std::size_t(4 * (7 * (top_first ? 2 - y : y) + x)); };
    fb->row(1)[4 * 2 + 0] = 9;  // pixel (2, 1)
    EXPECT_EQ(memory[at(2, 1)], 9);
    memory[at(4, 0) + 1] = 42;
    EXPECT_EQ(fb->pixel(4, 0)[1], 42);
    memory[at(0, 2) + 3] = 17;
    EXPECT_EQ(fb->pixel(0, 2)[3], 17);
    // Clearing writes the 5 x 3 pixels and never the padding.
    fb->clear_color({1.0f, 0.0f, 1.0f, 1.0f});
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 7; ++x)
        for (int k = 0; k < 4; ++k) {
          const std::uint8_t want = x < 5 ? (k == 1 ? 0 : 255) : 0xAB;
          EXPECT_EQ(memory[at(x, y) + std::size_t(k)], want) << x << "," << y << " byte " << k << (top_first ? " top first" : "");
        }
    EXPECT_EQ(fb->depth(4, 2), 1.0f);  // depth is owned, cleared to 1
  }
}

TEST(Framebuffer, WrapRejectsBadArguments) {
  std::vector<std::uint8_t> memory(64 * 4);
  EXPECT_FALSE(Framebuffer::wrap(nullptr, 4, 4, 4, false));
  const auto short_rows = Framebuffer::wrap(memory.data(), 8, 2, 7, false);
  ASSERT_FALSE(short_rows);
  EXPECT_NE(short_rows.message().find("7"), std::string::npos) << short_rows.message();
  EXPECT_FALSE(Framebuffer::wrap(memory.data(), 0, 2, 4, false));
  EXPECT_FALSE(Framebuffer::wrap(memory.data(), 2, -1, 4, true));
  EXPECT_FALSE(Framebuffer::wrap(memory.data(), 16385, 1, 16385, true));
}

// The renderer writes wrapped memory in window coordinates too: a triangle over the bottom-left
// pixel's centre lands in the last row of top-row-first memory.
TEST(Framebuffer, RendererWritesWrappedTopRowFirstMemory) {
  std::vector<std::uint8_t> memory(6 * 4 * 4, 0);
  auto fb = Framebuffer::wrap(memory.data(), 4, 4, 6, true);
  ASSERT_TRUE(fb);
  auto r = Renderer::create({1, Backend::Auto});
  ASSERT_TRUE(r);
  // Corners (0.25, 0.25), (0.9, 0.25), (0.25, 0.9): only the centre (0.5, 0.5) is inside.
  const glm::vec4 p[3] = {window_point(0.25, 0.25), window_point(0.9, 0.25), window_point(0.25, 0.9)};
  DrawCall call = window_call(p, 4, 4);
  call.color = {0.0f, 1.0f, 0.0f, 1.0f};
  ASSERT_TRUE(r->draw(*fb, call));
  r->finish();
  for (std::size_t i = 0; i < memory.size(); i += 4) {
    const bool bottom_left = i == std::size_t(4 * (6 * 3 + 0));
    EXPECT_EQ(memory[i + 1], bottom_left ? 255 : 0) << "byte " << i;
  }
}

// clear_color converts with round(c * 255) and clamps; the mask keeps channels; the area is
// clipped to the framebuffer.
TEST(Framebuffer, ClearHonoursMaskAndArea) {
  auto fb = Framebuffer::create(5, 4);
  ASSERT_TRUE(fb);
  fb->clear_color({0.1f, 0.2f, 0.3f, 0.4f});  // 25.5 + 0.5 -> 26, 51.5 -> 51, 77, 102.5 -> 102
  EXPECT_EQ(fb->pixel(0, 0), (Rgba{26, 51, 77, 102}));
  // 0.5 -> 128, 0.25 -> 64, 2 -> 255, -1 -> 0; only red and blue written, in x 1..2, y 1.
  fb->clear_color({0.5f, 2.0f, 0.25f, -1.0f}, Rect{1, 1, 2, 1}, {true, false, true, false});
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) {
      const bool in = y == 1 && (x == 1 || x == 2);
      EXPECT_EQ(fb->pixel(x, y), in ? (Rgba{128, 51, 64, 102}) : (Rgba{26, 51, 77, 102})) << x << "," << y;
    }
  // An area hanging over the edge is clipped; an empty or negative one changes nothing.
  fb->clear_color({1, 1, 1, 1}, Rect{3, 2, 10, 10});
  EXPECT_EQ(fb->pixel(4, 3), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(fb->pixel(3, 2), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(fb->pixel(2, 2), (Rgba{26, 51, 77, 102}));
  EXPECT_EQ(fb->pixel(3, 1), (Rgba{26, 51, 77, 102}));
  fb->clear_color({0, 0, 0, 0}, Rect{0, 0, -3, 2});
  fb->clear_color({0, 0, 0, 0}, Rect{-10, -10, 5, 5});
  EXPECT_EQ(fb->pixel(0, 0), (Rgba{26, 51, 77, 102}));
  // Depth: clamped to [0, 1], inside the area only.
  fb->clear_depth(0.25f, Rect{0, 0, 2, 2});
  EXPECT_EQ(fb->depth(1, 1), 0.25f);
  EXPECT_EQ(fb->depth(2, 1), 1.0f);
  fb->clear_depth(7.0f);
  EXPECT_EQ(fb->depth(4, 3), 1.0f);
  fb->clear_depth(-2.0f);
  EXPECT_EQ(fb->depth(0, 0), 0.0f);
}

TEST(Framebuffer, WritePngReportsTheUnwritablePath) {
  auto fb = Framebuffer::create(2, 2);
  ASSERT_TRUE(fb);
  const std::string path = "/nonexistent-shade-directory/sub/out.png";
  const Status s = fb->write_png(path);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  // A directory is not writable as a file either.
  const Status d = fb->write_png("/");
  ASSERT_FALSE(d);
  EXPECT_NE(d.message().find("/"), std::string::npos);
  // An empty framebuffer says so, naming the path.
  const Framebuffer empty;
  const Status e = empty.write_png("/tmp/never.png");
  ASSERT_FALSE(e);
  EXPECT_NE(e.message().find("/tmp/never.png"), std::string::npos) << e.message();
}

TEST(Framebuffer, PngBytesStartWithTheSignature) {
  auto fb = Framebuffer::create(3, 2);
  ASSERT_TRUE(fb);
  const auto png = fb->encode_png();
  ASSERT_TRUE(png) << png.message();
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  ASSERT_GE(png->size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ((*png)[std::size_t(i)], signature[i]);
  save_png(*fb, "framebuffer_small");  // fails the test if it cannot be written
}

}  // namespace
}  // namespace shade::test
