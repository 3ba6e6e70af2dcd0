// Compares two PNG frames of the benchmark (llvmpipe's and shade's) so that a fast wrong picture
// cannot pass: prints "diff off=<share of pixels with a channel off by more than 2/255>
// max=<largest channel difference, 0-255> ...", optionally writes |a - b| x 8 as a PNG, and exits 1
// when the share is above --max-off (a fraction). Exit 2: unreadable or differently sized images.
// stb's inlined code trips -Wnull-dereference even from a system header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
};

Image load(const char* path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path, &image.width, &image.height, &channels, 4);
  if (data == nullptr) {
    std::fprintf(stderr, "image_diff: cannot read %s: %s\n", path, stbi_failure_reason());
    std::exit(2);
  }
  image.rgba.assign(data, data + std::size_t(image.width) * std::size_t(image.height) * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: image_diff A.png B.png [--diff OUT.png] [--max-off FRACTION]\n");
    return 2;
  }
  std::string diff_path;
  double max_off = 1.0;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--diff") == 0) diff_path = argv[i + 1];
    else if (std::strcmp(argv[i], "--max-off") == 0) max_off = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "image_diff: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  const Image a = load(argv[1]), b = load(argv[2]);
  if (a.width != b.width || a.height != b.height) {
    std::fprintf(stderr, "image_diff: %s is %dx%d, %s is %dx%d\n", argv[1], a.width, a.height, argv[2], b.width,
                 b.height);
    return 2;
  }
  const std::size_t pixels = std::size_t(a.width) * std::size_t(a.height);
  std::size_t off = 0;
  int largest = 0;
  std::vector<unsigned char> diff(pixels * 4);
  for (std::size_t p = 0; p < pixels; ++p) {
    int pixel_largest = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const int d = std::abs(int(a.rgba[4 * p + k]) - int(b.rgba[4 * p + k]));
      pixel_largest = std::max(pixel_largest, d);
      if (k < 3) diff[4 * p + k] = static_cast<unsigned char>(std::min(255, 8 * d));
    }
    diff[4 * p + 3] = 255;
    off += pixel_largest > 2;
    largest = std::max(largest, pixel_largest);
  }
  const double share = double(off) / double(pixels);
  std::printf("diff off=%.6f max=%d pixels=%zu width=%d height=%d\n", share, largest, pixels, a.width, a.height);
  if (!diff_path.empty() && stbi_write_png(diff_path.c_str(), a.width, a.height, 4, diff.data(), a.width * 4) == 0) {
    std::fprintf(stderr, "image_diff: cannot write %s\n", diff_path.c_str());
    return 2;
  }
  return share > max_off ? 1 : 0;
}
