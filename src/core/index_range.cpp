#include "core/index_range.hpp"

#include <algorithm>

namespace shade::detail {

// Millions of indices a frame in a large GL draw (glDrawElements' client arrays carry no
// length, so the vertices a draw reads are known only from its indices). The loop vectorizes;
// on x86-64 it is compiled for AVX-512, AVX2 and the baseline and the loader picks the one this
// CPU runs (unsigned minimum and maximum are single instructions from SSE4.1 on, emulated on
// SSE2). Not under ThreadSanitizer: the loader runs the clones' resolver before TSan's runtime
// is up, and the instrumented resolver crashes the program at start.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void uint_range(const std::uint32_t* p, std::size_t count, std::uint32_t& lo, std::uint32_t& hi) {
  std::uint32_t l = ~std::uint32_t(0), h = 0;
  for (std::size_t k = 0; k < count; ++k) {
    l = std::min(l, p[k]);
    h = std::max(h, p[k]);
  }
  lo = l;
  hi = h;
}

}  // namespace shade::detail
