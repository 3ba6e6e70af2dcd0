// Memory for large buffers (frame arenas, framebuffers) on transparent huge pages where the
// system offers them on request (Linux, THP in "madvise" mode, as on Debian). The renderer
// reaches all over these buffers (a tile's 64 rows are 64 pages of a 1024-pixel framebuffer
// apart; a tile's triangles index all over the vertex arrays), and with 4 KiB pages a frame
// spends much of its time in TLB misses. Smaller blocks come from the usual heap.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace shade::detail {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

// Uninitialised memory, as from operator new; blocks of 2 MiB or more are 2 MiB aligned and
// offered to the kernel for huge pages. Throws std::bad_alloc. Free with free_large().
inline void* allocate_large(std::size_t bytes) {
  if (bytes >= kHugePage) {
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
#endif
    return p;
  }
  void* p = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
  if (!p) throw std::bad_alloc();
  return p;
}
inline void free_large(void* p) noexcept { std::free(p); }

struct LargeDeleter {
  void operator()(void* p) const noexcept { free_large(p); }
};

// A std::allocator for vectors of large buffers.
template <class T> struct LargeAllocator {
  using value_type = T;
  LargeAllocator() = default;
  template <class U> LargeAllocator(const LargeAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(allocate_large(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t) noexcept { free_large(p); }
  template <class U> bool operator==(const LargeAllocator<U>&) const noexcept { return true; }
};

}  // namespace shade::detail
