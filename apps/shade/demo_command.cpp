// `shade demo`: renders the built-in scene (demo_scene.hpp) with one shading model, or with
// flat, Gouraud and Phong side by side, and writes it as a PNG.
#include "cli_support.hpp"
#include "commands.hpp"
#include "demo_scene.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace shade_cli {
namespace {

struct DemoOptions {
  ImageOptions image;
  std::string shading = "all";
};

// Default sizes: 512 x 512 a panel.
constexpr int kPanelSide = 512;

int fail(const std::string& message) {
  std::fprintf(stderr, "shade demo: %s\n", message.c_str());
  return kExitFailure;
}

int run_demo(const DemoOptions& options) {
  std::vector<shade::Shading> panels;
  if (options.shading == "flat" || options.shading == "all") panels.push_back(shade::Shading::Flat);
  if (options.shading == "gouraud" || options.shading == "all") panels.push_back(shade::Shading::Gouraud);
  if (options.shading == "phong" || options.shading == "all") panels.push_back(shade::Shading::Phong);
  const int count = int(panels.size());

  ImageSize size{count == 1 ? 768 : kPanelSide * count, kPanelSide};
  if (!options.image.size.empty()) {
    std::string why;
    size = *parse_image_size(options.image.size, why);  // already checked by image_size_check
    if (size.width < count) {
      std::fprintf(stderr, "shade: --size: '%s': the width must be at least %d, one pixel per panel\n",
                   options.image.size.c_str(), count);
      return kExitUsage;
    }
  }

  auto output = PngOutput::open(options.image.output);
  if (!output) return fail(output.message());
  auto renderer = shade::Renderer::create(options.image.renderer_options());
  if (!renderer) return fail(renderer.message());
  auto image = shade_demo::render_demo(*renderer, size.width, size.height, panels);
  if (!image) return fail(image.message());
  auto png = image->encode_png();
  if (!png) return fail(png.message());
  if (shade::Status s = output->commit(*png); !s) return fail(s.message());
  return kExitOk;
}

}  // namespace

void add_demo_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* demo = app.add_subcommand(
      "demo", "Render the built-in scene: flat, Gouraud and Phong shading side by side (or one of them)");
  add_image_options(*demo, options->image, "demo.png");
  demo->add_option("--shading", options->shading,
                   "flat, gouraud, phong, or all: the three side by side (default size 1536x512; one "
                   "panel: 768x512)")
      ->type_name("MODEL")
      ->check(one_of_check({"flat", "gouraud", "phong", "all"}))
      ->capture_default_str();
  demo->callback([options, &exit_code] { exit_code = run_demo(*options); });
}

}  // namespace shade_cli
