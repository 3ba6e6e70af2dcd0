// The `shade` executable (SHADE_BINARY_DIR/bin/shade) run as a user would: bad command lines
// exit 2 with one line on stderr naming the option and leave no file behind; write failures
// exit 1; good runs write a PNG of the requested size (to a file or to stdout).
#include "support/image_compare.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct ShadeRun {
  int exit_code = -1;  // -1: could not be run
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// Runs bin/shade with `args` in `dir`, stdout and stderr captured in files outside `dir`.
ShadeRun run_shade(const std::vector<std::string>& args, const fs::path& dir) {
  const std::string binary = std::string(SHADE_BINARY_DIR) + "/bin/shade";
  const fs::path out_path = dir.string() + ".stdout", err_path = dir.string() + ".stderr";
  std::vector<std::string> argv_storage{binary};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  ShadeRun r;
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 || chdir(dir.c_str()) != 0) _exit(126);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  if (pid > 0 && waitpid(pid, &status, 0) == pid) {
    // As a shell reports it: 128 + the signal's number when the process was killed.
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.exit_code = 128 + WTERMSIG(status);
  }
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

// A fresh, empty directory for one test.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(SHADE_TEST_OUTPUT_DIR) / "cli" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

std::size_t lines_in(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

TEST(Cli, BinaryExists) {
  ASSERT_TRUE(fs::exists(std::string(SHADE_BINARY_DIR) + "/bin/shade"))
      << "build the shade_cli target first";
}

struct BadCase {
  std::vector<std::string> args;
  std::string option;  // must appear in the message
};

TEST(Cli, BadCommandLinesExitTwoWithOneLineNamingTheOption) {
  const std::vector<BadCase> cases = {
      {{"--size", "0x512"}, "--size"},        {{"--size", "512x0"}, "--size"},
      {{"--size", "-5x10"}, "--size"},        {{"--size", "abcx10"}, "--size"},
      {{"--size", "12x"}, "--size"},          {{"--size", "x12"}, "--size"},
      {{"--size", "640"}, "--size"},          {{"--size", "16385x16"}, "--size"},
      {{"--size", "99999999999999999999x2"}, "--size"},
      {{"--size", "2x10"}, "--size"},  // three panels need three columns
      {{"--size"}, "--size"},                 {{"--shading", "toon"}, "--shading"},
      {{"--threads", "-1"}, "--threads"},     {{"--threads", "many"}, "--threads"},
      {{"--threads", "100000"}, "--threads"}, {{"--backend", "gpu"}, "--backend"},
      {{"--frobnicate"}, "--frobnicate"},
  };
  const fs::path dir = fresh_dir("bad");
  for (const BadCase& c : cases) {
    std::vector<std::string> args{"demo", "-o", (dir / "out.png").string()};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const ShadeRun r = run_shade(args, dir);
    std::string shown;
    for (const std::string& a : c.args) shown += a + " ";
    EXPECT_EQ(r.exit_code, 2) << shown << "stderr: " << r.err;
    EXPECT_EQ(lines_in(r.err), 1u) << shown << "stderr: " << r.err;
    EXPECT_EQ(r.err.back(), '\n') << shown;
    EXPECT_NE(r.err.find(c.option), std::string::npos) << shown << "stderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << shown;
    EXPECT_TRUE(files_in(dir).empty()) << shown << "left a file behind";
  }
}

TEST(Cli, UnknownCommandAndMissingCommandExitTwo) {
  const fs::path dir = fresh_dir("no_command");
  const ShadeRun none = run_shade({}, dir);
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_EQ(lines_in(none.err), 1u) << none.err;
  const ShadeRun unknown = run_shade({"paint"}, dir);
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
  EXPECT_EQ(lines_in(unknown.err), 1u) << unknown.err;
  EXPECT_NE(unknown.err.find("'paint' is not a command"), std::string::npos) << unknown.err;
}

TEST(Cli, OutputNamingADirectoryIsRefused) {
  const fs::path dir = fresh_dir("to_directory");
  fs::create_directory(dir / "images");
  const ShadeRun r = run_shade({"demo", "--size", "30x10", "-o", "images"}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines_in(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("--output"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("directory"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in(dir / "images").empty());
}

TEST(Cli, UnwritableOutputExitsOneWithOneLine) {
  const fs::path dir = fresh_dir("unwritable");
  const ShadeRun r = run_shade({"demo", "--size", "30x10", "-o", "missing/out.png"}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(lines_in(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("missing/out.png"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(Cli, DemoWritesAPngOfTheRequestedSize) {
  const fs::path dir = fresh_dir("good");
  // An old file of that name is replaced whole.
  std::ofstream(dir / "phong.png") << "old contents";
  const ShadeRun r = run_shade({"demo", "--size", "96x64", "--shading", "phong", "--threads", "2", "-o", "phong.png"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  std::string error;
  const auto image = shade::test::load_png((dir / "phong.png").string(), error);
  ASSERT_TRUE(image) << error;
  EXPECT_EQ(image->width, 96);
  EXPECT_EQ(image->height, 64);
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"phong.png"}) << "a temporary file was left behind";
}

TEST(Cli, DemoDefaultsToAllPanelsInDemoPng) {
  const fs::path dir = fresh_dir("defaults");
  const ShadeRun r = run_shade({"demo", "--backend", "reference", "--size", "90x30"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string error;
  const auto image = shade::test::load_png((dir / "demo.png").string(), error);
  ASSERT_TRUE(image) << error;
  EXPECT_EQ(image->width, 90);
  EXPECT_EQ(image->height, 30);
}

TEST(Cli, DashWritesThePngToStdout) {
  const fs::path dir = fresh_dir("stdout");
  const ShadeRun r = run_shade({"demo", "--size", "60x20", "--backend", "tiled", "-o", "-"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_GE(r.out.size(), 24u);
  EXPECT_EQ(r.out.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: width and height as big-endian 32-bit numbers at bytes 16 and 20.
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(r.out[at])) << 24) | (std::uint32_t(std::uint8_t(r.out[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(r.out[at + 2])) << 8) | std::uint32_t(std::uint8_t(r.out[at + 3]));
  };
  EXPECT_EQ(be32(16), 60u);
  EXPECT_EQ(be32(20), 20u);
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(Cli, HelpExitsZeroAndListsTheOptions) {
  const fs::path dir = fresh_dir("help");
  const ShadeRun top = run_shade({"--help"}, dir);
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("demo"), std::string::npos) << top.out;
  const ShadeRun demo = run_shade({"demo", "--help"}, dir);
  EXPECT_EQ(demo.exit_code, 0);
  for (const char* option : {"--output", "--size", "--shading", "--threads", "--backend"})
    EXPECT_NE(demo.out.find(option), std::string::npos) << option << " missing from:\n" << demo.out;
}

}  // namespace
