#pragma once
// The dual-chamber finger's geometry (paper's Fig. 7, Table 1) and its mesh resolution, read from
// system/gripperMeshDict.
//
// Conventions (documented in docs/mesh.md): x is the bending direction, y the depth, z the
// finger's axis. The top face (fixed) is at z = 0 and the free end (tip) at z = -L. The
// cross-section is  t0 | a1 | t2 | a2 | t0  in x, and b in y *including* the two walls t0, so a
// cavity is a_k x (b - 2 t0) x (L - 2 t1). L is the whole length including both caps t1.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/Dictionary.hpp"

namespace softgrain::mesh {

enum class ChamberVariant { dualChamber, singleChamber };

struct Box {
    double x0, x1, y0, y1, z0, z1;
    double volume() const { return (x1 - x0) * (y1 - y0) * (z1 - z0); }
};

struct GripperGeometry {
    ChamberVariant variant = ChamberVariant::dualChamber;
    double a1 = 0.020, a2 = 0.020;   // chamber widths
    double t0 = 0.002;               // outer walls
    double t1 = 0.004;               // top and bottom caps
    double t2 = 0.002;               // middle film
    double b = 0.040;                // depth, walls included
    double L = 0.108;                // length, caps included

    // Resolution: target element size, the least number of cells through any wall, and a
    // refinement level that halves every cell (8x the elements) per level.
    double elementSize = 0.002;
    int wallCells = 2;
    int refinement = 0;

    // A gripper of several such fingers (the sub-dictionary gripper { fingers N; palmRadius r; }):
    // the fingers hang from a palm at z = 0, spread evenly about the gripper's axis (the z axis),
    // each turned so that its chamber 1 faces the axis, the inner face (x = 0 of the finger's own
    // frame) at palmRadius from it. Finger k (0-based) sits at the angle 2 pi k / fingers, its own
    // x axis pointing radially outward. One finger: the finger's own frame, unmoved.
    int fingers = 1;
    double palmRadius = 0;
    // A point of the finger's own frame (the single finger's coordinates) placed as finger k.
    [[nodiscard]] Eigen::Vector3d place(int finger, const Eigen::Vector3d& local) const;
    // Back into the finger's own frame.
    [[nodiscard]] Eigen::Vector3d local(int finger, const Eigen::Vector3d& world) const;

    double width() const;                 // outer width in x
    std::vector<Box> cavities() const;    // one per chamber, chamber1 first
    double solidVolume() const;           // exact membrane volume

    // Break points of the structured cross-section and axis, and cells per interval.
    std::vector<double> xBreaks() const;
    std::vector<double> yBreaks() const;
    std::vector<double> zBreaks() const;
    std::vector<int> cells(const std::vector<double>& breaks) const;

    // Reads and checks the dictionary; every bad value is an InputError naming file:line.
    static GripperGeometry read(const core::Dictionary& dict);
};

std::string toString(ChamberVariant variant);

} // namespace softgrain::mesh
