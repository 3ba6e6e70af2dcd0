// Golden-image comparison for tests: loads PNGs (stb_image), compares RGBA8 images under a stated
// tolerance and, on failure, writes the actual image and an amplified difference image into
// SHADE_TEST_OUTPUT_DIR. SHADE_UPDATE_GOLDEN=1 rewrites the golden file instead of comparing.
#pragma once

#include <shade/shade.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shade::test {

// RGBA8, tightly packed, top row first (the order of image files).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

Image image_of(const Framebuffer& framebuffer);
// Nothing and a message in `error` when the file is missing or not a PNG that decodes.
std::optional<Image> load_png(const std::string& path, std::string& error);
Status save_png(const Image& image, const std::string& path);

// A pixel "exceeds" when any of its four channels differs by more than `channel` (in 1/255
// steps); the images match when at most `fraction` of the pixels exceed.
struct Tolerance {
  int channel = 2;
  double fraction = 0.005;
};

struct ImageDifference {
  bool same_size = false;
  int max_channel_difference = 0;  // over all pixels and channels
  std::size_t pixels_exceeding = 0;
  std::size_t pixels = 0;
  bool within(const Tolerance& t) const {
    return same_size && double(pixels_exceeding) <= t.fraction * double(pixels);
  }
};

ImageDifference compare_images(const Image& actual, const Image& expected, const Tolerance& tolerance);

// |actual - expected| per colour channel times `amplification` (clamped to 255), alpha 255;
// the images must have the same size.
Image difference_image(const Image& actual, const Image& expected, int amplification);

// Compares `actual` with SHADE_GOLDEN_DIR/<golden_name>.png. On a mismatch (or a missing golden
// file) writes SHADE_TEST_OUTPUT_DIR/<golden_name><variant>.actual.png and .diff.png (x16) and
// names them in the failure message. With SHADE_UPDATE_GOLDEN=1 in the environment it writes
// the golden file and succeeds. `variant` tells runs apart that share one golden file (e.g.
// ".tiled").
::testing::AssertionResult matches_golden(const Framebuffer& actual, const std::string& golden_name,
                                          const Tolerance& tolerance, const std::string& variant = "");

}  // namespace shade::test
