// The golden-image comparison itself (support/image_compare): the tolerance counts what it says,
// the difference image is the amplified difference, PNGs round-trip, and a mismatch leaves the
// actual and difference images in SHADE_TEST_OUTPUT_DIR.
#include "support/image_compare.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace {

using shade::test::compare_images;
using shade::test::Image;
using shade::test::Tolerance;

Image grey(int width, int height, std::uint8_t value) {
  Image im{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 4, value)};
  for (std::size_t i = 3; i < im.rgba.size(); i += 4) im.rgba[i] = 255;
  return im;
}

TEST(ImageCompare, IdenticalImagesMatchWithNoDifference) {
  const Image a = grey(10, 10, 100);
  const auto d = compare_images(a, a, Tolerance{0, 0.0});
  EXPECT_TRUE(d.within(Tolerance{0, 0.0}));
  EXPECT_EQ(d.max_channel_difference, 0);
  EXPECT_EQ(d.pixels_exceeding, 0u);
  EXPECT_EQ(d.pixels, 100u);
}

TEST(ImageCompare, CountsPixelsOverTheChannelTolerance) {
  const Image expected = grey(10, 10, 100);
  Image actual = expected;
  actual.rgba[4 * 7 + 1] = 103;  // pixel 7, green: 3 over
  actual.rgba[4 * 8 + 2] = 98;   // pixel 8, blue: 2 under, within 2/255
  const auto d = compare_images(actual, expected, Tolerance{2, 0.005});
  EXPECT_EQ(d.max_channel_difference, 3);
  EXPECT_EQ(d.pixels_exceeding, 1u);
  // 1 pixel of 100 is 1%: over 0.5%, within 1%.
  EXPECT_FALSE(d.within(Tolerance{2, 0.005}));
  EXPECT_TRUE(d.within(Tolerance{2, 0.01}));
  // At 3/255 per channel nothing exceeds.
  EXPECT_EQ(compare_images(actual, expected, Tolerance{3, 0.0}).pixels_exceeding, 0u);
}

TEST(ImageCompare, DifferentSizesNeverMatch) {
  const auto d = compare_images(grey(10, 10, 0), grey(10, 9, 0), Tolerance{255, 1.0});
  EXPECT_FALSE(d.same_size);
  EXPECT_FALSE(d.within(Tolerance{255, 1.0}));
}

TEST(ImageCompare, DifferenceImageIsTheAmplifiedAbsoluteDifference) {
  Image a = grey(2, 1, 10), b = grey(2, 1, 4);
  b.rgba[4] = 200;  // second pixel, red
  const Image d = shade::test::difference_image(a, b, 16);
  EXPECT_EQ(d.rgba[0], 96);   // |10 - 4| * 16
  EXPECT_EQ(d.rgba[3], 255);  // alpha opaque
  EXPECT_EQ(d.rgba[4], 255);  // |10 - 200| * 16 clamped
}

TEST(ImageCompare, PngRoundTripsExactly) {
  Image a = grey(5, 3, 0);
  for (std::size_t i = 0; i < a.rgba.size(); ++i) a.rgba[i] = std::uint8_t(i * 37 % 256);
  const std::string dir = SHADE_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/image_compare_roundtrip.png";
  ASSERT_TRUE(shade::test::save_png(a, path));
  std::string error;
  const std::optional<Image> b = shade::test::load_png(path, error);
  ASSERT_TRUE(b) << error;
  EXPECT_EQ(b->width, 5);
  EXPECT_EQ(b->height, 3);
  EXPECT_EQ(b->rgba, a.rgba);
}

TEST(ImageCompare, MissingGoldenFailsAndWritesTheActualImage) {
  // This case must compare, not update: hide SHADE_UPDATE_GOLDEN for its duration.
  const char* update = std::getenv("SHADE_UPDATE_GOLDEN");
  const std::optional<std::string> saved = update ? std::optional<std::string>(update) : std::nullopt;
  unsetenv("SHADE_UPDATE_GOLDEN");
  const std::string actual_path = std::string(SHADE_TEST_OUTPUT_DIR) + "/no_such_golden.check.actual.png";
  std::filesystem::remove(actual_path);

  auto fb = shade::Framebuffer::create(4, 4);
  ASSERT_TRUE(fb);
  const ::testing::AssertionResult r = shade::test::matches_golden(*fb, "no_such_golden", Tolerance{}, ".check");
  if (saved) setenv("SHADE_UPDATE_GOLDEN", saved->c_str(), 1);

  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find(actual_path), std::string::npos) << r.message();
  EXPECT_TRUE(std::filesystem::exists(actual_path));
  EXPECT_FALSE(std::filesystem::exists(std::string(SHADE_GOLDEN_DIR) + "/no_such_golden.png"));
}

}  // namespace
