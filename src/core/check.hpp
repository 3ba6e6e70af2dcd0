// Internal invariant checks: a failed check prints the expression, the values involved and the
// place, then stops. They guard the library's own logic, never user input (that gets a Status).
#pragma once

#include <cstdio>
#include <cstdlib>

namespace shade::detail {
[[noreturn]] inline void check_failed(const char* expr, const char* file, int line, const char* what) {
  std::fprintf(stderr, "shade: internal check failed: %s (%s) at %s:%d\n", expr, what, file, line);
  std::abort();
}
}  // namespace shade::detail

// SHADE_CHECK(cond, "format", values...) : the message is formatted only when it fails.
#define SHADE_CHECK(cond, ...)                                                        \
  do {                                                                                \
    if (!(cond)) [[unlikely]] {                                                       \
      char shade_check_buf_[256];                                                     \
      std::snprintf(shade_check_buf_, sizeof shade_check_buf_, __VA_ARGS__);          \
      ::shade::detail::check_failed(#cond, __FILE__, __LINE__, shade_check_buf_);     \
    }                                                                                 \
  } while (0)
