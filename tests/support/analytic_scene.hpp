// Helpers of the analytic lighting tests (tests/analytic/): the back end x thread cases every
// analytic test runs under, pixel-centre rays onto a plane (to know each pixel's own position
// in closed form), 8-bit expectations and a per-pixel comparison report.
#pragma once

#include <gtest/gtest.h>
#include <shade/shade.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace shade::test::analytic {

// One way of running the renderer: Reference or Tiled, 1 or 2 threads.
struct BackendCase {
  Backend backend = Backend::Reference;
  int threads = 1;
};
std::vector<BackendCase> all_backend_cases();
// For INSTANTIATE_TEST_SUITE_P: "Reference_1", "Tiled_2", ...
std::string backend_case_name(const testing::TestParamInfo<BackendCase>& info);

RendererOptions options_of(const BackendCase& c);

// The 8-bit value the spec stores for a float colour channel: round(clamp(c, 0, 1) * 255).
int unorm8(double c);

// The point where the ray through the centre of pixel (px, py) (window coordinates, y up) of a
// width x height viewport meets the plane dot(normal, p) = offset. Positions are in the space
// that `clip_from_space` maps to clip coordinates (world for clip_from_eye * eye_from_world,
// eye for clip_from_eye alone). Computed in double from the inverse matrix.
glm::dvec3 pixel_on_plane(const glm::mat4& clip_from_space, int width, int height, int px, int py,
                          const glm::dvec3& normal, double offset);

// Collects per-pixel comparisons of RGB against expected 8-bit values; reports how many pixels
// differ by more than the tolerance and the first few of them.
class PixelReport {
public:
  void expect(int x, int y, const std::array<std::uint8_t, 4>& actual, const std::array<int, 3>& expected,
              int tolerance);
  int checked() const { return checked_; }
  int failed() const { return failed_; }
  testing::AssertionResult result() const;

private:
  int checked_ = 0;
  int failed_ = 0;
  std::string first_failures_;
};

// Writes `fb` to SHADE_TEST_OUTPUT_DIR/analytic/<name>.png when `failed` is true or the
// environment sets SHADE_WRITE_TEST_IMAGES=1 (to look at the images by hand).
void save_image(const Framebuffer& fb, const std::string& name, bool failed);

}  // namespace shade::test::analytic
