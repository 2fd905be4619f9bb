#pragma once
// Sums over many items that come out bitwise the same for any thread count: items are summed in
// fixed blocks (each block serially, blocks in parallel), then the block sums serially in order.
#include <array>
#include <cstddef>
#include <vector>

namespace softgrain::fem {

inline constexpr std::size_t kReductionBlock = 2048;

// f(i) returns std::array<double, K>; the result is the element-wise sum over i in [0, n).
template <std::size_t K, class Function>
std::array<double, K> deterministicSum(std::size_t n, int threads, Function&& f)
{
    const std::size_t blocks = (n + kReductionBlock - 1) / kReductionBlock;
    std::vector<std::array<double, K>> partial(blocks);
#pragma omp parallel for schedule(static) num_threads(threads) if (blocks > 1)
    for (std::size_t b = 0; b < blocks; ++b) {
        std::array<double, K> sum{};
        const std::size_t end = std::min(n, (b + 1) * kReductionBlock);
        for (std::size_t i = b * kReductionBlock; i < end; ++i) {
            const std::array<double, K> v = f(i);
            for (std::size_t k = 0; k < K; ++k) sum[k] += v[k];
        }
        partial[b] = sum;
    }
    std::array<double, K> total{};
    for (const auto& p : partial)
        for (std::size_t k = 0; k < K; ++k) total[k] += p[k];
    return total;
}

} // namespace softgrain::fem
