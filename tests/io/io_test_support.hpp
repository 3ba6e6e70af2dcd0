// Helpers of the io tests: a fresh scratch folder per test, file writing, and running a
// function as another user (root reads every file, so "unreadable" needs a user who cannot).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace shade::io::test {

// SHADE_IO_OUTPUT_DIR/<suite>.<test>/, emptied.
std::filesystem::path scratch_dir();

void write_file(const std::filesystem::path& path, const std::string& bytes);
std::string read_file(const std::filesystem::path& path);

// `bytes` pseudo-random bytes (a fixed sequence for a seed).
std::string random_bytes(std::size_t bytes, std::uint32_t seed);

// Runs `check` in a child process; as root the child first becomes the user "nobody" (uid
// 65534), so that a file with mode 000 is unreadable to it. Returns check's result; false when
// the child cannot be started or dies.
bool as_unprivileged_user(const std::function<bool()>& check);

// The file names (not paths) in `directory`, sorted.
std::vector<std::string> files_in(const std::filesystem::path& directory);

}  // namespace shade::io::test
