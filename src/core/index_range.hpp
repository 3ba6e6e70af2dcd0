// The smallest and largest index of an index list (Renderer::index_range splits long lists
// over its threads).
#pragma once

#include <cstddef>
#include <cstdint>

namespace shade::detail {

// The smallest and largest of p[0, count) in lo and hi; ~0u and 0 when count is 0.
void uint_range(const std::uint32_t* p, std::size_t count, std::uint32_t& lo, std::uint32_t& hi);

}  // namespace shade::detail
