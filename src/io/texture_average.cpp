// Texture average colours (texture_average.hpp) through stb_image, compiled here with static
// linkage so that it cannot clash with another copy in the program.
#include "io/texture_average.hpp"

#include <assimp/scene.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#if defined(__GNUC__)
// stb_image's code inlined into this file's functions; GCC reports that after the pop below,
// so this one stays off for the whole file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace shade::io {

namespace {

// Images larger than this are not decoded (a 64 MB file of a texture is not worth the time).
constexpr std::uintmax_t kMaxTextureFileBytes = std::uintmax_t(64) << 20;

std::optional<glm::vec4> average_rgba8(const unsigned char* pixels, std::size_t count) {
  if (count == 0) return std::nullopt;
  double sum[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < 4; ++c) sum[c] += pixels[4 * i + std::size_t(c)];
  const double scale = 1.0 / (255.0 * double(count));
  return glm::vec4(float(sum[0] * scale), float(sum[1] * scale), float(sum[2] * scale), float(sum[3] * scale));
}

}  // namespace

std::optional<glm::vec4> average_color_of_image(const std::uint8_t* bytes, std::size_t size) {
  if (!bytes || size == 0 || size > kMaxTextureFileBytes) return std::nullopt;
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load_from_memory(bytes, int(size), &width, &height, &channels, 4);
  if (!pixels) return std::nullopt;
  const auto average = average_rgba8(pixels, std::size_t(width) * std::size_t(height));
  stbi_image_free(pixels);
  return average;
}

std::optional<glm::vec4> average_color_of_image_file(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size == 0 || size > kMaxTextureFileBytes) return std::nullopt;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return std::nullopt;
  std::vector<std::uint8_t> bytes(size);
  const std::size_t got = std::fread(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  if (got != bytes.size()) return std::nullopt;
  return average_color_of_image(bytes.data(), bytes.size());
}

std::optional<glm::vec4> average_color_of_texture(const aiScene& scene, const std::string& model_directory,
                                                  const std::string& reference, std::string& where) {
  if (reference.empty()) return std::nullopt;
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(reference.c_str())) {
    where = "embedded";
    if (embedded->mHeight == 0)
      return average_color_of_image(reinterpret_cast<const std::uint8_t*>(embedded->pcData), embedded->mWidth);
    if (!embedded->pcData) return std::nullopt;
    const std::size_t count = std::size_t(embedded->mWidth) * std::size_t(embedded->mHeight);
    std::vector<unsigned char> rgba(count * 4);
    for (std::size_t i = 0; i < count; ++i) {
      const aiTexel& t = embedded->pcData[i];
      rgba[4 * i] = t.r;
      rgba[4 * i + 1] = t.g;
      rgba[4 * i + 2] = t.b;
      rgba[4 * i + 3] = t.a;
    }
    return average_rgba8(rgba.data(), count);
  }
  namespace fs = std::filesystem;
  std::string name = reference;
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  std::replace(name.begin(), name.end(), '\\', '/');
  const fs::path given(name);
  std::vector<fs::path> candidates;
  if (given.is_absolute()) candidates.push_back(given);
  candidates.push_back(fs::path(model_directory) / given);
  candidates.push_back(fs::path(model_directory) / given.filename());
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) continue;
    where = candidate.string();
    return average_color_of_image_file(candidate.string());
  }
  return std::nullopt;
}

}  // namespace shade::io
