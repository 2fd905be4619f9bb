// coreSharingProbe: do this machine's cores share their execution units or their memory path?
//
//   g++ -O2 -march=native -fopenmp -I/usr/include/eigen3 benchmarks/machine/coreSharingProbe.cpp -o coreSharingProbe
//   OMP_WAIT_POLICY=passive ./coreSharingProbe        (on an otherwise idle machine)
//
// Runs the same work per thread on 1 thread and on 2 threads at once and prints the throughput
// ratio (2 threads / 1 thread; 2.0 = two independent cores) of five kernels:
//   1. independent multiply-adds in registers, enough of them to keep the FP units busy
//      (throughput-bound: two hyperthreads of one physical core share the units and give ~1.0;
//      two cores give ~2.0),
//   2. a dependent chain of square roots and divisions (latency-bound: even two hyperthreads of
//      one core give ~2.0, since one thread alone leaves the units idle while it waits),
//   3. a stream over a 64 MB array per thread (memory bandwidth),
//   4. the same over 3 MB per thread (about half the benchmark bed's packed records, neighbour
//      list and springs: beyond a core's 1 MB second-level cache),
//   5. the same over 0.4 MB per thread (inside a core's second-level cache: ~2.0 on two cores
//      whatever their memory path; ~1.0 on two hyperthreads, which share the load/store units).
// A DEM force sweep mixes kernels 2 to 4. A virtual machine's "2 cores" may be two hyperthreads
// of one host core, which lscpu and /sys inside the guest do not show; kernels 1 and 5 do.
// Measured here (docs/performance-dem.md, 18 Dec 2026): 1.12-1.13, 1.92-1.98, 0.87-1.10, 0.80-1.00, 0.88-0.99.
#include <Eigen/Core>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

double fmaThroughput(long iterations)
{
    // Twelve independent accumulators of four doubles in registers, more than the FMA units'
    // latency times their count, so that the loop is bound by their throughput: two hyperthreads
    // of one core then share it. (Kept in locals: an array of accumulators is kept in memory by
    // the compiler, and the loop is then bound by the store unit instead.)
    using V = Eigen::Array4d;
    V a0 = V::Constant(1.00), a1 = V::Constant(1.01), a2 = V::Constant(1.02), a3 = V::Constant(1.03);
    V a4 = V::Constant(1.04), a5 = V::Constant(1.05), a6 = V::Constant(1.06), a7 = V::Constant(1.07);
    V a8 = V::Constant(1.08), a9 = V::Constant(1.09), a10 = V::Constant(1.10), a11 = V::Constant(1.11);
    const V x = V::Constant(0.999999), y = V::Constant(1e-7);
    for (long i = 0; i < iterations; ++i) {
        a0 = a0 * x + y; a1 = a1 * x + y; a2 = a2 * x + y; a3 = a3 * x + y;
        a4 = a4 * x + y; a5 = a5 * x + y; a6 = a6 * x + y; a7 = a7 * x + y;
        a8 = a8 * x + y; a9 = a9 * x + y; a10 = a10 * x + y; a11 = a11 * x + y;
    }
    return (a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8 + a9 + a10 + a11).sum();
}

double latencyChain(long iterations)
{
    double v = 2.0;
    for (long i = 0; i < iterations; ++i) v = std::sqrt(v + 1.0) / 1.0000001 + 0.5;
    return v;
}

double stream(std::vector<double>& data, int passes)
{
    // Independent iterations (vectorised, no reduction chain): bound by the bytes moved.
    for (int p = 0; p < passes; ++p)
        for (std::size_t i = 0; i < data.size(); ++i) data[i] = data[i] * 0.5 + 1.0;
    return data.front() + data.back();
}

// Wall seconds for `threads` threads each running body(thread) once, all started together.
template <class Body>
double timeThreads(int threads, Body body)
{
    double sink = 0, seconds = 0;
#pragma omp parallel num_threads(threads) reduction(+ : sink)
    {
#pragma omp barrier
        const auto start = std::chrono::steady_clock::now();
        sink += body(omp_get_thread_num());
#pragma omp barrier
#pragma omp master
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if (sink == 42.0) std::printf(" "); // keeps the work from being optimised away
    return seconds;
}

template <class Body>
void report(const char* name, Body body)
{
    double best1 = 1e300, best2 = 1e300;
    for (int round = 0; round < 3; ++round) {
        best1 = std::min(best1, timeThreads(1, body));
        best2 = std::min(best2, timeThreads(2, body));
    }
    // Each thread did the same work: throughput ratio = 2 x (1-thread time / 2-thread time).
    std::printf("%-34s 1 thread %.3f s, 2 threads %.3f s: throughput ratio %.2f\n", name, best1, best2,
                2.0 * best1 / best2);
}

} // namespace

int main()
{
    std::printf("coreSharingProbe: %d threads available; ratio 2.0 = two independent cores\n", omp_get_max_threads());
    report("1. independent FMAs (FP units)", [](int) { return fmaThroughput(100'000'000); });
    report("2. sqrt/division chain (latency)", [](int) { return latencyChain(40'000'000); });
    std::vector<std::vector<double>> arrays(2, std::vector<double>(8'000'000, 1.0)); // 64 MB each
    report("3. stream, 64 MB per thread", [&](int t) { return stream(arrays[t], 10); });
    std::vector<std::vector<double>> small(2, std::vector<double>(375'000, 1.0)); // 3 MB each
    report("4. stream, 3 MB per thread", [&](int t) { return stream(small[t], 200); });
    std::vector<std::vector<double>> tiny(2, std::vector<double>(50'000, 1.0)); // 0.4 MB each
    report("5. stream, 0.4 MB per thread", [&](int t) { return stream(tiny[t], 1500); });
    return 0;
}
