#pragma once
// A grasp's pull test read from the solver's object history (demFemSolver's objectForce.dat):
// how hard the fingers hold the object along the pull, and where it slips.
//
// Along the pull direction e the fingers' resisting force is R = -F . e, F the membrane's contact
// force on the object; the pull displacement is u = (c - c_pull) . e, c the object's centre and
// c_pull its centre when the pull starts. The holding force is the peak of R from the pull's
// start on (the Coulomb limit of the grip once the object slips: R stays at or falls from it);
// the displacement at slip is u at that peak. Before the pull, a free object has been released
// under its weight: it is held when it moved less than `heldTolerance` along the pull (down, out
// of the grip) between its release and the pull; moving against it (the fingers squeezing it up
// into the grip) is held too.
#include <vector>

#include <Eigen/Core>

#include "postProcessing/ResultTable.hpp"

namespace softgrain::postProcessing {

struct PullTest {
    Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();   // of the pull, unit
    double releaseTime = 0;      // s: the object free (or moving) from here
    double pullStart = 0;        // s
    double heldTolerance = 0;    // m: the largest drift along the pull, before it, of an object held
};

struct FingerGrip {
    double resistingForce = 0;   // N, along the pull
    double normalForce = 0;      // N
    double area = 0;             // m^2
};

struct HoldingResult {
    double holdingForce = 0;        // N: the peak resisting force from the pull's start on
    double peakTime = 0;            // s
    double slipDisplacement = 0;    // m: the pull displacement at the peak
    double driftBeforePull = 0;     // m: how far the object moved along the pull from its release to the pull's start
    double moveBeforePull = 0;      // m: how far it moved in all
    bool heldBeforePull = false;
    double lastDisplacement = 0;    // m: at the end of the record
    // At the pull's start (the grip the actuation made) and at the peak, finger by finger.
    std::vector<FingerGrip> gripAtPull, gripAtPeak;
    double contactAreaAtPull = 0, normalForceAtPull = 0;
    // The pull's rows: time, u, R, contacts, area, normal force, and R of each finger.
    std::vector<std::vector<double>> curve;
};

// `history`: the columns RunHistory writes (time, centre_*, force_*, contacts, area, normalForce,
// fingerK_force_*, fingerK_area, fingerK_normalForce). Throws core::InputError naming `file` when a
// column is missing or the record ends before the pull.
HoldingResult analysePull(const ParsedTable& history, const std::filesystem::path& file, const PullTest& test);

} // namespace softgrain::postProcessing
