#include "fem/ReciprocalMass.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "fem/ConjugateGradients.hpp"

namespace softgrain::fem {

ReciprocalMass::ReciprocalMass(std::span<const mesh::Hex> hexes, std::vector<std::array<double, 8>> elementShares, double beta,
                               int smoothingPasses, std::span<const double> lumpedMass, std::vector<std::uint8_t> freeComponents, Means means,
                               std::vector<Body> bodies)
    : hexes_(hexes.begin(), hexes.end()), share_(std::move(elementShares)), lumped_(lumpedMass.begin(), lumpedMass.end()),
      free_(std::move(freeComponents)), adjacency_(hexes, lumpedMass.size()), beta_(beta), passes_(smoothingPasses)
{
    const std::size_t nElements = hexes_.size(), nNodes = lumped_.size();
    if (share_.size() != nElements || free_.size() != nNodes)
        throw std::invalid_argument("ReciprocalMass: element shares and free components must match the mesh");
    if (!(beta_ >= 0) || passes_ < 1) throw std::invalid_argument("ReciprocalMass: beta must be >= 0 and the smoothing passes >= 1");
    entryShare_ = adjacency_.entryShares(share_);
    inMeans_ = free_;
    if (means == Means::withBoardMotion) {
        bodies_ = std::move(bodies);
        for (const Body& body : bodies_) {
            if (body.offsets.size() != body.nodes.size() || !(body.mass > 0))
                throw std::invalid_argument("ReciprocalMass: a body needs an offset per node and a positive mass");
            for (const auto n : body.nodes) {
                if (free_.at(n) != 0) throw std::invalid_argument("ReciprocalMass: a body's node has free components");
                inMeans_[n] = 7u;
            }
        }
    }
    const bool wholeElement = means != Means::overFreeMass;
    meanWeight_.resize(nElements);
    for (std::size_t e = 0; e < nElements; ++e)
        for (int c = 0; c < 3; ++c) {
            double meanMass = 0, wholeMass = 0;
            for (int a = 0; a < 8; ++a) {
                wholeMass += share_[e][a];
                if ((inMeans_[hexes_[e][a]] >> c) & 1u) meanMass += share_[e][a];
            }
            // (An element with nothing in its mean has no mean: 0 either way.)
            meanWeight_[e][c] = meanMass > 0 ? 1.0 / (wholeElement ? wholeMass : meanMass) : 0.0;
        }
}

Eigen::Matrix3d ReciprocalMass::worldInertia(std::size_t b, std::span<const Eigen::Matrix3d> rotations) const
{
    const Eigen::Matrix3d& R = rotations[b];
    return R * bodies_[b].inertia * R.transpose();
}

void ReciprocalMass::placeOnTiedNodes(NodalVectors& v, std::span<const Eigen::Matrix3d> rotations) const
{
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const Eigen::Vector3d linear = v[bodyEntry(b)], angular = v[bodyEntry(b) + 1];
        for (std::size_t k = 0; k < bodies_[b].nodes.size(); ++k)
            v.set(bodies_[b].nodes[k], linear + angular.cross(rotations[b] * bodies_[b].offsets[k]));
    }
}

double ReciprocalMass::pointLoadInverseMass(std::size_t node, int c) const
{
    // Sparse products with S = D^-1/2 C D^-1/2 on the component's free nodes, from e_i outwards.
    std::vector<std::pair<std::int32_t, double>> vector{{static_cast<std::int32_t>(node), 1.0}}, next;
    const auto applyS = [&](const std::vector<std::pair<std::int32_t, double>>& in, std::vector<std::pair<std::int32_t, double>>& out) {
        out.clear();
        std::vector<std::int32_t> elements;
        for (const auto& [j, value] : in)
            for (auto k = adjacency_.start[j]; k < adjacency_.start[j + 1]; ++k) elements.push_back(adjacency_.element[k]);
        std::sort(elements.begin(), elements.end());
        elements.erase(std::unique(elements.begin(), elements.end()), elements.end());
        for (const auto e : elements) {
            double mean = 0;   // sum_a d_a x_a / sqrt(m_a), over the element's free nodes
            for (int a = 0; a < 8; ++a) {
                const auto n = hexes_[e][a];
                if (!((free_[n] >> c) & 1u)) continue;
                const auto at = std::lower_bound(in.begin(), in.end(), std::make_pair(n, -1e300));
                if (at != in.end() && at->first == n) mean += share_[e][a] * at->second / std::sqrt(lumped_[n]);
            }
            if (mean == 0) continue;
            mean *= meanWeight_[e][c];
            for (int a = 0; a < 8; ++a) {
                const auto n = hexes_[e][a];
                if ((free_[n] >> c) & 1u) out.emplace_back(n, share_[e][a] * mean / std::sqrt(lumped_[n]));
            }
        }
        std::sort(out.begin(), out.end());
        std::size_t kept = 0;   // sum the entries of each node
        for (std::size_t k = 0; k < out.size(); ++k) {
            if (kept > 0 && out[kept - 1].first == out[k].first) out[kept - 1].second += out[k].second;
            else out[kept++] = out[k];
        }
        out.resize(kept);
    };
    const auto squaredNorm = [](const std::vector<std::pair<std::int32_t, double>>& v) {
        double sum = 0;
        for (const auto& entry : v) sum += entry.second * entry.second;
        return sum;
    };
    applyS(vector, next);   // S e_i
    double smooth = 0;
    if (passes_ == 1) {
        const auto at = std::lower_bound(next.begin(), next.end(), std::make_pair(static_cast<std::int32_t>(node), -1e300));
        smooth = (at != next.end() && at->first == static_cast<std::int32_t>(node)) ? at->second : 0.0;
    } else if (passes_ <= 3) {
        smooth = squaredNorm(next);   // (S^2)_ii, equal for p = 2, a bound for p = 3
    } else {
        applyS(next, vector);         // S^2 e_i
        if (passes_ >= 16) {          // S^4 e_i: (S^8)_ii, two rings further
            applyS(vector, next);
            applyS(next, vector);
        }
        smooth = squaredNorm(vector); // (S^4)_ii, or (S^8)_ii
    }
    return (1.0 / (1.0 + beta_) + beta_ / (1.0 + beta_) * smooth) / lumped_[node];
}

std::span<const double> ReciprocalMass::pointLoadMasses() const
{
    if (pointLoadMass_.empty()) {
        pointLoadMass_.assign(lumped_.size(), 0.0);
        for (std::size_t i = 0; i < lumped_.size(); ++i) {
            double largest = 0;
            for (int c = 0; c < 3; ++c)
                if ((free_[i] >> c) & 1u) largest = std::max(largest, pointLoadInverseMass(i, c));
            pointLoadMass_[i] = largest > 0 ? 1.0 / largest : lumped_[i];
        }
    }
    return pointLoadMass_;
}

void ReciprocalMass::smooth(const NodalVectors& in, NodalVectors& out, int threads, std::span<const Eigen::Matrix3d> rotations) const
{
    const std::size_t nElements = hexes_.size(), nNodes = lumped_.size();
    if (mean_.size() != nElements) mean_.resize(nElements);
    // Each element's mean of the nodes in its means (over those or its whole mass), then each
    // free node's mass-weighted mean of those.
#pragma omp parallel for schedule(static) num_threads(threads) if (nElements >= 4096)
    for (std::int64_t e = 0; e < std::int64_t(nElements); ++e) {
        double sx = 0, sy = 0, sz = 0;
        for (int a = 0; a < 8; ++a) {
            const auto n = hexes_[e][a];
            const double d = share_[e][a];
            const std::uint8_t f = inMeans_[n];
            sx += (f & 1u) ? d * in.x[n] : 0.0;
            sy += (f & 2u) ? d * in.y[n] : 0.0;
            sz += (f & 4u) ? d * in.z[n] : 0.0;
        }
        mean_[e] = {sx * meanWeight_[e][0], sy * meanWeight_[e][1], sz * meanWeight_[e][2]};
    }
#pragma omp parallel for schedule(static) num_threads(threads) if (nNodes >= 8192)
    for (std::int64_t i = 0; i < std::int64_t(nNodes); ++i) {
        const Eigen::Vector3d g = adjacency_.gather(i, entryShare_, mean_);
        const double w = 1.0 / lumped_[i];
        const std::uint8_t f = free_[i];
        out.x[i] = (f & 1u) ? w * g.x() : in.x[i];
        out.y[i] = (f & 2u) ? w * g.y() : in.y[i];
        out.z[i] = (f & 4u) ? w * g.z() : in.z[i];
    }
    // A body: (D_q^-1 C_q q)_body = q_body + D_body^-1 sum over its nodes of G_i^T (g_i - m_i G_i q_body),
    // G_i q_body its rigid motion at node i (the tied node's entry of in), g_i the node's share of
    // the element means. (Its own mass, an element of its own, returns its input.)
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const Body& body = bodies_[b];
        Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
        for (std::size_t k = 0; k < body.nodes.size(); ++k) {
            const auto n = body.nodes[k];
            const Eigen::Vector3d excess = adjacency_.gather(n, entryShare_, mean_) - lumped_[n] * in[n];
            force += excess;
            moment += (rotations[b] * body.offsets[k]).cross(excess);
        }
        const std::size_t entry = bodyEntry(b);
        out.set(entry, in[entry] + force / body.mass);
        out.set(entry + 1, in[entry + 1] + worldInertia(b, rotations).inverse() * moment);
    }
    placeOnTiedNodes(out, rotations);
}

void ReciprocalMass::accelerations(const NodalVectors& force, NodalVectors& acceleration, int threads, std::span<const Eigen::Matrix3d> rotations) const
{
    const std::size_t n = lumped_.size(), nq = size();
    if (force.size() != nq || rotations.size() < bodies_.size())
        throw std::invalid_argument("ReciprocalMass::accelerations: the vector must hold the nodes and the bodies' entries, with a rotation per body");
    for (auto* v : {&scratchA_, &scratchB_})
        if (v->size() != nq) *v = NodalVectors(nq);
    if (acceleration.size() != nq) acceleration = NodalVectors(nq);
    NodalVectors& lumped = scratchA_;   // D_q^-1 f
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 8192)
    for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
        const double w = 1.0 / lumped_[i];
        lumped.x[i] = w * force.x[i];
        lumped.y[i] = w * force.y[i];
        lumped.z[i] = w * force.z[i];
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        lumped.set(bodyEntry(b), force[bodyEntry(b)] / bodies_[b].mass);
        lumped.set(bodyEntry(b) + 1, worldInertia(b, rotations).inverse() * force[bodyEntry(b) + 1]);
    }
    placeOnTiedNodes(lumped, rotations);
    // T^p D^-1 f, ping-ponging between the output and a scratch vector.
    const NodalVectors* from = &lumped;
    for (int pass = 0; pass < passes_; ++pass) {
        NodalVectors& to = (passes_ - pass) % 2 == 1 ? acceleration : scratchB_;
        smooth(*from, to, threads, rotations);
        from = &to;
    }
    const double rough = 1.0 / (1.0 + beta_), smoothWeight = beta_ / (1.0 + beta_);
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 8192)
    for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
        const std::uint8_t f = free_[i];
        acceleration.x[i] = (f & 1u) ? rough * lumped.x[i] + smoothWeight * acceleration.x[i] : lumped.x[i];
        acceleration.y[i] = (f & 2u) ? rough * lumped.y[i] + smoothWeight * acceleration.y[i] : lumped.y[i];
        acceleration.z[i] = (f & 4u) ? rough * lumped.z[i] + smoothWeight * acceleration.z[i] : lumped.z[i];
    }
    for (std::size_t entry = n; entry < nq; ++entry) acceleration.set(entry, rough * lumped[entry] + smoothWeight * acceleration[entry]);
    placeOnTiedNodes(acceleration, rotations);
}

void ReciprocalMass::momentum(const NodalVectors& velocity, NodalVectors& momentum, int threads, std::span<const Eigen::Matrix3d> rotations) const
{
    // Conjugate gradients on H p = v, preconditioned by D_q (H D_q lies within [1 / (1 + beta), 1]),
    // from the lumped momenta D_q v. A tied node's entries take no part: H ignores them and sets
    // them to its body's motion, so the operator here is H on the rest and the identity on them.
    const std::size_t n = lumped_.size(), nq = size();
    if (velocity.size() != nq || rotations.size() < bodies_.size())
        throw std::invalid_argument("ReciprocalMass::momentum: the vector must hold the nodes and the bodies' entries, with a rotation per body");
    std::vector<Eigen::Matrix3d> inertia;
    for (std::size_t b = 0; b < bodies_.size(); ++b) inertia.push_back(worldInertia(b, rotations));
    const auto lumpedMomentum = [&](std::size_t i, const Eigen::Vector3d& v) -> Eigen::Vector3d {
        if (i < n) return lumped_[i] * v;
        const std::size_t b = (i - n) / 2;
        return (i - n) % 2 == 0 ? Eigen::Vector3d(bodies_[b].mass * v) : Eigen::Vector3d(inertia[b] * v);
    };
    NodalVectors target = velocity;
    for (const Body& body : bodies_)
        for (const auto node : body.nodes) target.set(node, Eigen::Vector3d::Zero());
    momentum = NodalVectors(nq);
    for (std::size_t i = 0; i < nq; ++i) momentum.set(i, lumpedMomentum(i, target[i]));
    const auto apply = [&](const NodalVectors& p, NodalVectors& q) {
        accelerations(p, q, threads, rotations);
        for (const Body& body : bodies_)
            for (const auto node : body.nodes) q.set(node, p[node]);
    };
    ConjugateGradientScratch scratch;
    conjugateGradients(target, momentum, apply, lumpedMomentum, threads, 1e-12, 2000, scratch, "reciprocal mass: the momenta of the velocities");
}

} // namespace softgrain::fem
