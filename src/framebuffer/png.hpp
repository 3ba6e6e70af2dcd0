// PNG encoding of tightly packed RGBA8 images, top row first (stb_image_write underneath).
#pragma once

#include <shade/shade.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace shade::detail {
Expected<std::vector<std::uint8_t>> encode_png(int width, int height, const std::vector<std::uint8_t>& rgba);
Status write_png_file(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);
}  // namespace shade::detail
