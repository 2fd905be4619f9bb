#include "postProcessing/HoldingForce.hpp"

#include <string>

#include "core/InputError.hpp"

namespace softgrain::postProcessing {
namespace {

struct FingerColumns {
    std::size_t fx, fy, fz, area, normal;
};

Eigen::Vector3d vectorAt(const std::vector<double>& row, std::size_t x, std::size_t y, std::size_t z) { return {row[x], row[y], row[z]}; }

} // namespace

HoldingResult analysePull(const ParsedTable& h, const std::filesystem::path& file, const PullTest& test)
{
    const auto column = [&](const std::string& name) { return h.column(name, file); };
    const std::size_t time = column("time"), cx = column("centre_x"), cy = column("centre_y"), cz = column("centre_z");
    const std::size_t fx = column("force_x"), fy = column("force_y"), fz = column("force_z");
    const std::size_t contacts = column("contacts"), area = column("area"), normal = column("normalForce");
    std::vector<FingerColumns> fingers;
    for (std::size_t k = 1;; ++k) {
        const std::string prefix = "finger" + std::to_string(k) + "_";
        bool present = false;
        for (const auto& c : h.columns) present = present || c.name == prefix + "force_x";
        if (!present) break;
        fingers.push_back({column(prefix + "force_x"), column(prefix + "force_y"), column(prefix + "force_z"), column(prefix + "area"),
                           column(prefix + "normalForce")});
    }
    if (h.rows.empty() || h.rows.back()[time] < test.pullStart)
        throw core::InputError({file.string(), 0}, "", "the record ends at t = " + (h.rows.empty() ? std::string("(no row)") : std::to_string(h.rows.back()[time]))
                                                          + " s, before the pull starts at " + std::to_string(test.pullStart) + " s: run the solver further (endTime)");
    const Eigen::Vector3d e = test.direction.normalized();
    const auto grips = [&](const std::vector<double>& row) {
        std::vector<FingerGrip> g;
        for (const auto& f : fingers) g.push_back({-vectorAt(row, f.fx, f.fy, f.fz).dot(e), row[f.normal], row[f.area]});
        return g;
    };

    HoldingResult r;
    // The last rows at or before the release and the pull's start: the states the drift compares.
    std::size_t atRelease = 0, atPull = 0;
    for (std::size_t i = 0; i < h.rows.size(); ++i) {
        if (h.rows[i][time] <= test.releaseTime) atRelease = i;
        if (h.rows[i][time] <= test.pullStart) atPull = i;
    }
    const auto centre = [&](std::size_t i) { return vectorAt(h.rows[i], cx, cy, cz); };
    r.driftBeforePull = (centre(atPull) - centre(atRelease)).dot(e);
    r.moveBeforePull = (centre(atPull) - centre(atRelease)).norm();
    r.heldBeforePull = r.driftBeforePull <= test.heldTolerance;
    r.gripAtPull = grips(h.rows[atPull]);
    r.contactAreaAtPull = h.rows[atPull][area];
    r.normalForceAtPull = h.rows[atPull][normal];

    std::size_t peak = atPull;
    r.holdingForce = -vectorAt(h.rows[atPull], fx, fy, fz).dot(e) + 0.0;   // + 0: no -0 when nothing touches
    for (std::size_t i = atPull; i < h.rows.size(); ++i) {
        const auto& row = h.rows[i];
        const double u = (centre(i) - centre(atPull)).dot(e), resisting = -vectorAt(row, fx, fy, fz).dot(e);
        std::vector<double> point{row[time], u, resisting, row[contacts], row[area], row[normal]};
        for (const auto& g : grips(row)) point.push_back(g.resistingForce);
        r.curve.push_back(std::move(point));
        if (resisting > r.holdingForce) {
            r.holdingForce = resisting;
            peak = i;
        }
        r.lastDisplacement = u;
    }
    r.peakTime = h.rows[peak][time];
    r.slipDisplacement = (centre(peak) - centre(atPull)).dot(e);
    r.gripAtPeak = grips(h.rows[peak]);
    return r;
}

} // namespace softgrain::postProcessing
