#include "fem/SelectiveMass.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

#include "fem/ParallelReduce.hpp"

namespace softgrain::fem {

SelectiveMass::SelectiveMass(std::span<const mesh::Hex> hexes, std::vector<std::array<double, 8>> elementShares, std::vector<double> beta,
                             std::span<const double> lumpedMass, std::vector<std::uint8_t> freeComponents)
    : hexes_(hexes.begin(), hexes.end()), share_(std::move(elementShares)), beta_(std::move(beta)), lumped_(lumpedMass.begin(), lumpedMass.end()),
      free_(std::move(freeComponents)), adjacency_(hexes, lumpedMass.size())
{
    const std::size_t nElements = hexes_.size(), nNodes = lumped_.size();
    if (share_.size() != nElements || beta_.size() != nElements || free_.size() != nNodes)
        throw std::invalid_argument("SelectiveMass: element shares, beta and free components must match the mesh");
    elementMass_.resize(nElements);
    for (std::size_t e = 0; e < nElements; ++e) {
        elementMass_[e] = 0;
        for (double d : share_[e]) elementMass_[e] += d;
        if (!(beta_[e] >= 0)) throw std::invalid_argument("SelectiveMass: beta must be >= 0");
        largestBeta_ = std::max(largestBeta_, beta_[e]);
    }
    selfWeight_.assign(nNodes, 0.0);
    diagonal_.assign(3 * nNodes, 0.0);
    pointLoadMass_.assign(nNodes, 0.0);
    for (std::size_t i = 0; i < nNodes; ++i) {
        double added = 0;
        for (auto k = adjacency_.start[i]; k < adjacency_.start[i + 1]; ++k) {
            const auto e = adjacency_.element[k];
            const double d = share_[e][adjacency_.local[k]];
            selfWeight_[i] += beta_[e] * d;
            added += beta_[e] * d * (1.0 - d / elementMass_[e]);
        }
        for (int c = 0; c < 3; ++c) diagonal_[3 * i + c] = lumped_[i] + ((free_[i] >> c) & 1u ? added : 0.0);
    }
    // Point-load masses from each node's patch of elements: the patch's nodes with their whole
    // lumped masses plus the patch elements' A_e. x.M x is at least that for any x, so the patch's
    // inverse at the node bounds (M^-1)_ii from above and its reciprocal the mass from below.
    for (std::size_t i = 0; i < nNodes; ++i) {
        if (free_[i] == 0 || selfWeight_[i] == 0) {
            pointLoadMass_[i] = lumped_[i];
            continue;
        }
        std::vector<std::int32_t> patch;
        for (auto k = adjacency_.start[i]; k < adjacency_.start[i + 1]; ++k)
            for (auto n : hexes_[adjacency_.element[k]]) patch.push_back(n);
        std::sort(patch.begin(), patch.end());
        patch.erase(std::unique(patch.begin(), patch.end()), patch.end());
        const auto local = [&patch](std::int32_t n) { return std::lower_bound(patch.begin(), patch.end(), n) - patch.begin(); };
        Eigen::MatrixXd m = Eigen::MatrixXd::Zero(patch.size(), patch.size());
        for (std::size_t a = 0; a < patch.size(); ++a) m(a, a) = lumped_[patch[a]];
        for (auto k = adjacency_.start[i]; k < adjacency_.start[i + 1]; ++k) {
            const auto e = adjacency_.element[k];
            for (int a = 0; a < 8; ++a)
                for (int b = 0; b < 8; ++b) {
                    const double da = share_[e][a], db = share_[e][b];
                    m(local(hexes_[e][a]), local(hexes_[e][b])) += beta_[e] * ((a == b ? da : 0.0) - da * db / elementMass_[e]);
                }
        }
        Eigen::VectorXd unit = Eigen::VectorXd::Zero(patch.size());
        const auto self = local(static_cast<std::int32_t>(i));
        unit(self) = 1.0;
        pointLoadMass_[i] = 1.0 / m.ldlt().solve(unit)(self);
    }
}

void SelectiveMass::elementMeans(const NodalVectors& x, NodalVectors& mean, int threads) const
{
    // The mass-weighted mean of each element's free components (the others count as zero: P x).
    const std::int64_t n = std::int64_t(hexes_.size());
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 4096)
    for (std::int64_t e = 0; e < n; ++e) {
        double sx = 0, sy = 0, sz = 0;
        if (beta_[e] > 0)
            for (int a = 0; a < 8; ++a) {
                const auto node = hexes_[e][a];
                const double d = share_[e][a];
                const std::uint8_t f = free_[node];
                if (f & 1u) sx += d * x.x[node];
                if (f & 2u) sy += d * x.y[node];
                if (f & 4u) sz += d * x.z[node];
            }
        const double w = beta_[e] / elementMass_[e];
        mean.x[e] = w * sx;
        mean.y[e] = w * sy;
        mean.z[e] = w * sz;
    }
}

void SelectiveMass::multiply(const NodalVectors& x, NodalVectors& y, int threads) const
{
    const std::size_t nNodes = lumped_.size();
    if (scratchMean_.size() != hexes_.size()) scratchMean_ = NodalVectors(hexes_.size());
    if (y.size() != nNodes) y = NodalVectors(nNodes);
    elementMeans(x, scratchMean_, threads);   // beta_e times the mean
    const NodalVectors& mean = scratchMean_;
    // (A P x)_i = sum_e beta_e d_ei (x_i - mean_e), gathered per node: no write conflicts.
#pragma omp parallel for schedule(static) num_threads(threads) if (nNodes >= 8192)
    for (std::int64_t i = 0; i < std::int64_t(nNodes); ++i) {
        const Eigen::Vector3d g = adjacency_.gather(i, share_, mean);
        const double m = lumped_[i], s = selfWeight_[i];
        const std::uint8_t f = free_[i];
        y.x[i] = m * x.x[i] + ((f & 1u) ? s * x.x[i] - g.x() : 0.0);
        y.y[i] = m * x.y[i] + ((f & 2u) ? s * x.y[i] - g.y() : 0.0);
        y.z[i] = m * x.z[i] + ((f & 4u) ? s * x.z[i] - g.z() : 0.0);
    }
}

int SelectiveMass::solve(const NodalVectors& rhs, NodalVectors& a, int threads, double tolerance, int maxIterations) const
{
    const std::size_t n = lumped_.size();
    for (auto* v : {&scratchP_, &scratchQ_, &scratchZ_, &scratchR_})
        if (v->size() != n) *v = NodalVectors(n);
    if (a.size() != n) a = NodalVectors(n);
    NodalVectors &r = scratchR_, &z = scratchZ_, &p = scratchP_, &q = scratchQ_;
    const auto& dinv = diagonal_;
    multiply(a, q, threads);
    // r = b - M a, z = D^-1 r, and the norms r.D^-1 r of r and of b.
    const auto start = deterministicSum<2>(n, threads, [&](std::size_t i) {
        r.x[i] = rhs.x[i] - q.x[i];
        r.y[i] = rhs.y[i] - q.y[i];
        r.z[i] = rhs.z[i] - q.z[i];
        z.x[i] = r.x[i] / dinv[3 * i];
        z.y[i] = r.y[i] / dinv[3 * i + 1];
        z.z[i] = r.z[i] / dinv[3 * i + 2];
        p.x[i] = z.x[i];
        p.y[i] = z.y[i];
        p.z[i] = z.z[i];
        return std::array<double, 2>{r.x[i] * z.x[i] + r.y[i] * z.y[i] + r.z[i] * z.z[i],
                                     rhs.x[i] * rhs.x[i] / dinv[3 * i] + rhs.y[i] * rhs.y[i] / dinv[3 * i + 1] + rhs.z[i] * rhs.z[i] / dinv[3 * i + 2]};
    });
    double rz = start[0];
    const double target = tolerance * tolerance * start[1];
    if (rz <= target) return 0;
    for (int it = 1; it <= maxIterations; ++it) {
        multiply(p, q, threads);
        const double pq = deterministicSum<1>(n, threads, [&](std::size_t i) {
            return std::array<double, 1>{p.x[i] * q.x[i] + p.y[i] * q.y[i] + p.z[i] * q.z[i]};
        })[0];
        const double step = rz / pq;
        const double rzNew = deterministicSum<1>(n, threads, [&](std::size_t i) {
            a.x[i] += step * p.x[i];
            a.y[i] += step * p.y[i];
            a.z[i] += step * p.z[i];
            r.x[i] -= step * q.x[i];
            r.y[i] -= step * q.y[i];
            r.z[i] -= step * q.z[i];
            z.x[i] = r.x[i] / dinv[3 * i];
            z.y[i] = r.y[i] / dinv[3 * i + 1];
            z.z[i] = r.z[i] / dinv[3 * i + 2];
            return std::array<double, 1>{r.x[i] * z.x[i] + r.y[i] * z.y[i] + r.z[i] * z.z[i]};
        })[0];
        if (rzNew <= target) return it;
        const double ratio = rzNew / rz;
        rz = rzNew;
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 8192)
        for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
            p.x[i] = z.x[i] + ratio * p.x[i];
            p.y[i] = z.y[i] + ratio * p.y[i];
            p.z[i] = z.z[i] + ratio * p.z[i];
        }
    }
    std::ostringstream msg;
    msg << "selective mass scaling: the mass matrix solve did not converge in " << maxIterations << " iterations (relative residual "
        << std::sqrt(rz / start[1]) << ", tolerance " << tolerance << ")";
    throw std::runtime_error(msg.str());
}

} // namespace softgrain::fem
