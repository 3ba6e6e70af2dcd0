// Frame arena: a bump allocator for per-frame data (triangle setups, draw states). Memory is
// kept across frames (reset() rewinds, never frees), so a steady frame allocates nothing.
#pragma once

#include "core/large_alloc.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

namespace shade::detail {

class FrameArena {
public:
  explicit FrameArena(std::size_t block_bytes = std::size_t{1} << 20) : block_bytes_(block_bytes) {}
  FrameArena(const FrameArena&) = delete;
  FrameArena& operator=(const FrameArena&) = delete;

  void* allocate(std::size_t bytes, std::size_t align) {
    std::size_t at = aligned_offset(align);
    if (current_ >= blocks_.size() || at + bytes > blocks_[current_].size) {
      next_block(bytes + align);
      at = aligned_offset(align);
    }
    used_ = at + bytes;
    total_ += bytes;
    return blocks_[current_].data.get() + at;
  }

  // Uninitialised storage for n trivially destructible objects.
  template <class T> T* allocate_array(std::size_t n) {
    static_assert(std::is_trivially_destructible_v<T>);
    return static_cast<T*>(allocate(sizeof(T) * (n ? n : 1), alignof(T)));
  }
  template <class T, class... Args> T* make(Args&&... args) {
    static_assert(std::is_trivially_destructible_v<T>);
    return new (allocate(sizeof(T), alignof(T))) T{static_cast<Args&&>(args)...};
  }

  void reset() {
    current_ = 0;
    used_ = 0;
    total_ = 0;
  }
  // Bytes handed out since the last reset.
  std::size_t bytes_used() const { return total_; }

private:
  struct Block {
    std::unique_ptr<std::byte[], LargeDeleter> data;
    std::size_t size = 0;
  };
  std::size_t aligned_offset(std::size_t align) const {
    if (current_ >= blocks_.size()) return 0;
    auto base = reinterpret_cast<std::uintptr_t>(blocks_[current_].data.get());
    return ((base + used_ + align - 1) & ~(std::uintptr_t(align) - 1)) - base;
  }
  void next_block(std::size_t at_least) {
    if (current_ < blocks_.size() && used_ > 0) ++current_;
    while (current_ < blocks_.size() && blocks_[current_].size < at_least) ++current_;
    if (current_ >= blocks_.size()) {
      std::size_t size = at_least > block_bytes_ ? at_least : block_bytes_;
      blocks_.push_back(Block{std::unique_ptr<std::byte[], LargeDeleter>(static_cast<std::byte*>(allocate_large(size))), size});
      current_ = blocks_.size() - 1;
    }
    used_ = 0;
  }

  std::vector<Block> blocks_;
  std::size_t block_bytes_;
  std::size_t current_ = 0;
  std::size_t used_ = 0;
  std::size_t total_ = 0;
};

}  // namespace shade::detail
