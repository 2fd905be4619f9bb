#pragma once
// Preconditioned conjugate gradients on nodal vectors, for the symmetric positive definite
// operators of selective mass scaling (SelectiveMass's M, ReciprocalMass's H). The sums are
// blocked as deterministicSum's, so the result is bitwise the same for any thread count.
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <Eigen/Core>

#include "fem/NodalVectors.hpp"
#include "fem/ParallelReduce.hpp"

namespace softgrain::fem {

struct ConjugateGradientScratch {
    NodalVectors residual, preconditioned, direction, product;
};

// Solves A x = b with x the first guess on entry. apply(p, q) sets q = A p; precondition(i, r_i)
// returns z_i = P r_i for node i (P symmetric positive definite, an approximate inverse of A).
// Converged when r.P r <= tolerance^2 b.P b; returns the iterations taken, throws
// std::runtime_error naming `what` after maxIterations.
template <class Apply, class Precondition>
int conjugateGradients(const NodalVectors& b, NodalVectors& x, Apply&& apply, Precondition&& precondition, int threads, double tolerance,
                       int maxIterations, ConjugateGradientScratch& scratch, std::string_view what)
{
    const std::size_t n = b.size();
    for (auto* v : {&scratch.residual, &scratch.preconditioned, &scratch.direction, &scratch.product})
        if (v->size() != n) *v = NodalVectors(n);
    if (x.size() != n) x = NodalVectors(n);
    NodalVectors &r = scratch.residual, &z = scratch.preconditioned, &p = scratch.direction, &q = scratch.product;
    apply(x, q);
    const auto start = deterministicSum<2>(n, threads, [&](std::size_t i) {
        r.set(i, b[i] - q[i]);
        z.set(i, precondition(i, r[i]));
        p.set(i, z[i]);
        return std::array<double, 2>{r[i].dot(z[i]), b[i].dot(precondition(i, b[i]))};
    });
    double rz = start[0];
    const double target = tolerance * tolerance * start[1];
    if (rz <= target) return 0;
    for (int it = 1; it <= maxIterations; ++it) {
        apply(p, q);
        const double pq = deterministicSum<1>(n, threads, [&](std::size_t i) { return std::array<double, 1>{p[i].dot(q[i])}; })[0];
        const double step = rz / pq;
        const double rzNew = deterministicSum<1>(n, threads, [&](std::size_t i) {
            x.add(i, step * p[i]);
            r.add(i, -step * q[i]);
            z.set(i, precondition(i, r[i]));
            return std::array<double, 1>{r[i].dot(z[i])};
        })[0];
        if (rzNew <= target) return it;
        const double ratio = rzNew / rz;
        rz = rzNew;
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 8192)
        for (std::int64_t i = 0; i < std::int64_t(n); ++i) p.set(i, z[i] + ratio * p[i]);
    }
    std::ostringstream msg;
    msg << what << " did not converge in " << maxIterations << " conjugate-gradient iterations (relative residual "
        << std::sqrt(rz / start[1]) << ", tolerance " << tolerance << ")";
    throw std::runtime_error(msg.str());
}

} // namespace softgrain::fem
