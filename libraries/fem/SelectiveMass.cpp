#include "fem/SelectiveMass.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "fem/ConjugateGradients.hpp"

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
    const auto jacobi = [this](std::size_t i, const Eigen::Vector3d& r) {
        return Eigen::Vector3d(r.x() / diagonal_[3 * i], r.y() / diagonal_[3 * i + 1], r.z() / diagonal_[3 * i + 2]);
    };
    return conjugateGradients(rhs, a, [&](const NodalVectors& p, NodalVectors& q) { multiply(p, q, threads); }, jacobi, threads, tolerance,
                              maxIterations, scratch_, "selective mass scaling: the mass matrix solve");
}

} // namespace softgrain::fem
