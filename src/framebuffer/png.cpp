// PNG output through stb_image_write (Debian libstb-dev), kept in this one file.
#include "framebuffer/png.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#endif
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace shade::detail {
namespace {
void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}
}  // namespace

Expected<std::vector<std::uint8_t>> encode_png(int width, int height, const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> out;
  if (!stbi_write_png_to_func(append, &out, width, height, 4, rgba.data(), width * 4))
    return Status::error("PNG encoding failed");
  return out;
}

Status write_png_file(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
  auto png = encode_png(width, height, rgba);
  if (!png) return png.status();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return Status::error("cannot write " + path + ": " + std::strerror(errno));
  const std::size_t written = std::fwrite(png->data(), 1, png->size(), f);
  const int write_errno = errno;
  if (std::fclose(f) != 0 || written != png->size()) {
    std::remove(path.c_str());
    return Status::error("cannot write " + path + ": " + std::strerror(write_errno ? write_errno : EIO));
  }
  return Status::success();
}
}  // namespace shade::detail
