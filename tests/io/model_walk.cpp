// shade_model_walk [--top-level-only] SHADE DIR OUTDIR: renders every file under DIR (recursively,
// or only DIR's own files) with one `shade render` batch at 64x48 (each file in its own worker
// process, as users' batches run) and checks the promise of issue 5 for each file: either a PNG
// that decodes and is not blank (some pixel differs from the magenta background it asks for), or
// no PNG, no temporary file, and exactly one line on stderr that names the file; and for the run:
// exit code 0 or 1 (never 3, a crashed worker, nor 2, nor a signal, nor a hang: 120 s a file).
// Prints one line per file and a summary; exits 1 when any file broke the promise.
// In a sanitizer build AddressSanitizer and UBSan watch every worker, but LeakSanitizer is
// turned off for the walk: its check at each worker's end costs about as much as the rest of
// the worker (50-100 ms a file, 602 files), and the code a worker runs is leak-checked by the
// io unit and CLI tests; Assimp's own leaks are suppressed anyway (src/io/assimp_assert.cpp).
#include "support/image_compare.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

struct Run {
  int status = 0;
  std::string err;
};

// The environment for `shade render`: ours, with LeakSanitizer off (see the top).
std::vector<std::string> walk_environment() {
  std::vector<std::string> env;
  bool asan_options = false;
  for (char** e = environ; *e; ++e) {
    std::string entry = *e;
    if (entry.rfind("ASAN_OPTIONS=", 0) == 0) {
      entry += ":detect_leaks=0";
      asan_options = true;
    }
    env.push_back(entry);
  }
  if (!asan_options) env.push_back("ASAN_OPTIONS=detect_leaks=0");
  return env;
}

// Runs argv with stdout to /dev/null and stderr captured.
Run run(const std::vector<std::string>& args) {
  Run r;
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) {
    r.status = -1;
    return r;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", 0x1 /* O_WRONLY */, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_strings = walk_environment();
  std::vector<char*> env;
  for (std::string& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (spawned != 0) {
    ::close(pipe_fds[0]);
    r.status = -1;
    r.err = std::strerror(spawned);
    return r;
  }
  char buffer[4096];
  ssize_t n;
  while ((n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0) r.err.append(buffer, std::size_t(n));
  ::close(pipe_fds[0]);
  ::waitpid(pid, &r.status, 0);
  return r;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

// "" when the PNG decodes and has a pixel that is not the magenta background.
std::string check_png(const std::string& path) {
  std::string error;
  const auto image = shade::test::load_png(path, error);
  if (!image) return "the PNG does not decode: " + error;
  bool drawn = false;
  for (std::size_t i = 0; i < image->rgba.size() && !drawn; i += 4) {
    const std::uint8_t* p = image->rgba.data() + i;
    drawn = std::abs(p[0] - 255) > 2 || p[1] > 2 || std::abs(p[2] - 255) > 2;
  }
  if (image->width != 64 || image->height != 48)
    return "the PNG is " + std::to_string(image->width) + "x" + std::to_string(image->height) + ", not 64x48";
  return drawn ? "" : "the PNG is blank (only background)";
}

bool leftovers(const fs::path& directory) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(directory, ec))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  bool top_level_only = false;
  if (!args.empty() && args[0] == "--top-level-only") {
    top_level_only = true;
    args.erase(args.begin());
  }
  if (args.size() != 3) {
    std::fprintf(stderr, "usage: shade_model_walk [--top-level-only] SHADE DIR OUTDIR\n");
    return 2;
  }
  const std::string shade = args[0];
  const fs::path root = args[1], out = args[2];
  std::error_code ec;
  fs::remove_all(out, ec);
  fs::create_directories(out, ec);

  std::vector<fs::path> files;
  if (top_level_only) {
    for (const auto& e : fs::directory_iterator(root, ec))
      if (e.is_regular_file()) files.push_back(e.path());
  } else {
    for (const auto& e : fs::recursive_directory_iterator(root, ec))
      if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::printf("no files under %s\n", root.c_str());
    return 0;
  }

  std::vector<std::string> command = {shade, "render"};
  for (const fs::path& f : files) command.push_back(f.string());
  for (const char* a : {"-o", "", "--size", "64x48", "--quiet", "--background", "1,0,1", "--threads", "1", "--timeout", "120"})
    command.push_back(a);
  command[files.size() + 3] = (out / "{index}.png").string();
  const auto start = std::chrono::steady_clock::now();
  const Run r = run(command);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int rendered = 0, failed_cleanly = 0, broken = 0;
  auto broke = [&](const std::string& what) {
    ++broken;
    std::printf("BROKEN  %s\n", what.c_str());
  };
  if (r.status == -1) broke("cannot run " + shade + ": " + r.err);
  else if (WIFSIGNALED(r.status)) broke("shade render was killed by signal " + std::to_string(WTERMSIG(r.status)) + ": " + r.err);
  else if (WEXITSTATUS(r.status) != 0 && WEXITSTATUS(r.status) != 1)
    broke("shade render exited with code " + std::to_string(WEXITSTATUS(r.status)) + ":\n" + r.err);

  // Which lines of stderr name which file (a line belongs to the longest file name it starts with,
  // so that "a.obj" does not claim the line of "a.obj.bak").
  std::vector<std::string> lines = lines_of(r.err);
  std::vector<std::vector<std::string>> lines_of_file(files.size());
  for (const std::string& line : lines) {
    std::size_t owner = files.size();
    for (std::size_t i = 0; i < files.size(); ++i) {
      const std::string prefix = "shade render: " + files[i].string() + ": ";
      if (line.rfind(prefix, 0) == 0 && (owner == files.size() || files[i].string().size() > files[owner].string().size()))
        owner = i;
    }
    if (owner == files.size()) broke("a line of stderr names no file: " + line);
    else lines_of_file[owner].push_back(line.substr(("shade render: " + files[owner].string() + ": ").size()));
  }

  const std::size_t width = std::to_string(files.size()).size();
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string number = std::to_string(i + 1);
    number.insert(0, width - number.size(), '0');
    const std::string png = (out / (number + ".png")).string();
    const std::string file = files[i].string();
    const bool exists = fs::exists(png, ec);
    std::string problem;
    if (exists) {
      problem = check_png(png);
      if (problem.empty() && !lines_of_file[i].empty()) problem = "a PNG and a message: " + lines_of_file[i][0];
      if (problem.empty()) {
        ++rendered;
        std::printf("ok      %s\n", file.c_str());
      }
    } else if (lines_of_file[i].size() != 1) {
      problem = "no PNG and " + std::to_string(lines_of_file[i].size()) + " messages";
      for (const std::string& l : lines_of_file[i]) problem += "\n        " + l;
    } else {
      ++failed_cleanly;
      std::printf("failed  %s: %s\n", file.c_str(), lines_of_file[i][0].c_str());
    }
    if (!problem.empty()) broke(file + ": " + problem);
  }
  if (leftovers(out)) broke("a temporary file was left in " + out.string());
  std::fflush(stdout);
  std::printf("%zu files under %s: %d rendered, %d failed cleanly, %d broke the promise (%.1f s)\n", files.size(),
              root.c_str(), rendered, failed_cleanly, broken, seconds);
  return broken == 0 ? 0 : 1;
}
