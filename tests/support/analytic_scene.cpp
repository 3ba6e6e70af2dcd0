// Helpers of the analytic lighting tests (see analytic_scene.hpp).
#include "support/analytic_scene.hpp"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace shade::test::analytic {

std::vector<BackendCase> all_backend_cases() {
  return {{Backend::Reference, 1}, {Backend::Reference, 2}, {Backend::Tiled, 1}, {Backend::Tiled, 2}};
}

std::string backend_case_name(const testing::TestParamInfo<BackendCase>& info) {
  return std::string(info.param.backend == Backend::Reference ? "Reference_" : "Tiled_") +
         std::to_string(info.param.threads);
}

RendererOptions options_of(const BackendCase& c) {
  RendererOptions options;
  options.backend = c.backend;
  options.threads = c.threads;
  return options;
}

int unorm8(double c) {
  c = c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0;
  return static_cast<int>(std::floor(c * 255.0 + 0.5));
}

glm::dvec3 pixel_on_plane(const glm::mat4& clip_from_space, int width, int height, int px, int py,
                          const glm::dvec3& normal, double offset) {
  const glm::dmat4 space_from_clip = glm::inverse(glm::dmat4(clip_from_space));
  const double nx = (double(px) + 0.5) / double(width) * 2.0 - 1.0;
  const double ny = (double(py) + 0.5) / double(height) * 2.0 - 1.0;
  const glm::dvec4 near_h = space_from_clip * glm::dvec4(nx, ny, -1.0, 1.0);
  const glm::dvec4 far_h = space_from_clip * glm::dvec4(nx, ny, 1.0, 1.0);
  const glm::dvec3 a = glm::dvec3(near_h) / near_h.w, b = glm::dvec3(far_h) / far_h.w;
  const double s = (offset - glm::dot(normal, a)) / glm::dot(normal, b - a);
  return a + s * (b - a);
}

void PixelReport::expect(int x, int y, const std::array<std::uint8_t, 4>& actual,
                         const std::array<int, 3>& expected, int tolerance) {
  ++checked_;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) ok = ok && std::abs(int(actual[i]) - expected[i]) <= tolerance;
  if (ok) return;
  if (++failed_ <= 8) {
    std::ostringstream s;
    s << "\n  pixel (" << x << ", " << y << "): got (" << int(actual[0]) << ", " << int(actual[1]) << ", "
      << int(actual[2]) << ") expected (" << expected[0] << ", " << expected[1] << ", " << expected[2]
      << ") +-" << tolerance;
    first_failures_ += s.str();
  }
}

testing::AssertionResult PixelReport::result() const {
  if (failed_ == 0) return testing::AssertionSuccess() << checked_ << " pixels match";
  return testing::AssertionFailure() << failed_ << " of " << checked_ << " pixels differ" << first_failures_;
}

void save_image(const Framebuffer& fb, const std::string& name, bool failed) {
  const char* env = std::getenv("SHADE_WRITE_TEST_IMAGES");
  if (!failed && !(env && std::string(env) == "1")) return;
  const std::filesystem::path dir = std::filesystem::path(SHADE_TEST_OUTPUT_DIR) / "analytic";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (dir / (name + ".png")).string();
  if (Status s = fb.write_png(path); !s) ADD_FAILURE() << "write_png " << path << ": " << s.message();
}

}  // namespace shade::test::analytic
