#pragma once
#include <cstddef>

namespace softgrain::dem {

// Loops over fewer particles than this run on one thread: for small scenes the cost of waking
// the OpenMP team exceeds the work.
inline constexpr std::size_t minimumParallelSize = 2000;

} // namespace softgrain::dem
