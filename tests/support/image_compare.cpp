// Golden-image comparison (see image_compare.hpp): PNG decoding through stb_image (PNG only),
// encoding through Framebuffer::write_png so the test writes what the library writes.
#include "support/image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace shade::test {

Image image_of(const Framebuffer& framebuffer) {
  return Image{framebuffer.width(), framebuffer.height(), framebuffer.to_rgba_top_down()};
}

std::optional<Image> load_png(const std::string& path, std::string& error) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!data) {
    error = path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "cannot be read");
    return std::nullopt;
  }
  Image image{width, height, std::vector<std::uint8_t>(data, data + std::size_t(width) * std::size_t(height) * 4)};
  stbi_image_free(data);
  return image;
}

Status save_png(const Image& image, const std::string& path) {
  // Framebuffer::wrap views memory it may write, hence the copy; rows are top first.
  std::vector<std::uint8_t> pixels = image.rgba;
  auto framebuffer = Framebuffer::wrap(pixels.data(), image.width, image.height, image.width, true);
  if (!framebuffer) return framebuffer.status();
  return framebuffer->write_png(path);
}

ImageDifference compare_images(const Image& actual, const Image& expected, const Tolerance& tolerance) {
  ImageDifference d;
  d.same_size = actual.width == expected.width && actual.height == expected.height &&
                actual.rgba.size() == expected.rgba.size();
  if (!d.same_size) return d;
  d.pixels = std::size_t(actual.width) * std::size_t(actual.height);
  for (std::size_t p = 0; p < d.pixels; ++p) {
    int worst = 0;
    for (std::size_t k = 0; k < 4; ++k)
      worst = std::max(worst, std::abs(int(actual.rgba[4 * p + k]) - int(expected.rgba[4 * p + k])));
    d.max_channel_difference = std::max(d.max_channel_difference, worst);
    if (worst > tolerance.channel) ++d.pixels_exceeding;
  }
  return d;
}

Image difference_image(const Image& actual, const Image& expected, int amplification) {
  Image out{actual.width, actual.height, std::vector<std::uint8_t>(actual.rgba.size(), 255)};
  for (std::size_t i = 0; i < actual.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const int d = std::abs(int(actual.rgba[i]) - int(expected.rgba[i])) * amplification;
    out.rgba[i] = std::uint8_t(std::min(d, 255));
  }
  return out;
}

::testing::AssertionResult matches_golden(const Framebuffer& actual_framebuffer, const std::string& golden_name,
                                          const Tolerance& tolerance, const std::string& variant) {
  namespace fs = std::filesystem;
  const Image actual = image_of(actual_framebuffer);
  const std::string golden_path = std::string(SHADE_GOLDEN_DIR) + "/" + golden_name + ".png";

  const char* update = std::getenv("SHADE_UPDATE_GOLDEN");
  if (update && std::strcmp(update, "1") == 0) {
    if (Status s = save_png(actual, golden_path); !s)
      return ::testing::AssertionFailure() << "cannot update " << golden_path << ": " << s.message();
    return ::testing::AssertionSuccess() << "updated " << golden_path;
  }

  std::string error;
  const std::optional<Image> expected = load_png(golden_path, error);
  ImageDifference d;
  if (expected) {
    d = compare_images(actual, *expected, tolerance);
    if (d.within(tolerance)) return ::testing::AssertionSuccess();
  }

  // A failure: leave the evidence where a person can look at it.
  const fs::path out_dir = SHADE_TEST_OUTPUT_DIR;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  const std::string stem = (out_dir / (golden_name + variant)).string();
  const std::string actual_path = stem + ".actual.png";
  ::testing::AssertionResult result = ::testing::AssertionFailure();
  if (Status s = save_png(actual, actual_path); !s)
    result << "(cannot write " << actual_path << ": " << s.message() << ") ";
  if (!expected)
    return result << "golden image missing or unreadable: " << error << "; actual image written to " << actual_path
                  << " (run with SHADE_UPDATE_GOLDEN=1 to create the golden file)";
  if (!d.same_size)
    return result << golden_name << variant << ": size " << actual.width << "x" << actual.height << " but golden "
                  << expected->width << "x" << expected->height << "; actual: " << actual_path;
  const std::string diff_path = stem + ".diff.png";
  if (Status s = save_png(difference_image(actual, *expected, 16), diff_path); !s)
    result << "(cannot write " << diff_path << ": " << s.message() << ") ";
  return result << golden_name << variant << ": " << d.pixels_exceeding << " of " << d.pixels
                << " pixels differ by more than " << tolerance.channel << "/255 (allowed: "
                << tolerance.fraction * 100.0 << "%), largest difference " << d.max_channel_difference
                << "/255; actual: " << actual_path << ", difference x16: " << diff_path;
}

}  // namespace shade::test
