#include "mesh/GripperGeometry.hpp"

#include <cmath>
#include <numbers>

namespace softgrain::mesh {

std::string toString(ChamberVariant variant)
{
    return variant == ChamberVariant::dualChamber ? "dualChamber" : "singleChamber";
}

double GripperGeometry::width() const { return 2 * t0 + a1 + t2 + a2; }

std::vector<Box> GripperGeometry::cavities() const
{
    const double yLow = t0, yHigh = b - t0, zLow = -L + t1, zHigh = -t1;
    if (variant == ChamberVariant::singleChamber)   // one cavity where the two and the film were
        return {{t0, width() - t0, yLow, yHigh, zLow, zHigh}};
    return {{t0, t0 + a1, yLow, yHigh, zLow, zHigh}, {t0 + a1 + t2, t0 + a1 + t2 + a2, yLow, yHigh, zLow, zHigh}};
}

double GripperGeometry::solidVolume() const
{
    double volume = width() * b * L;
    for (const auto& c : cavities()) volume -= c.volume();
    return volume;
}

std::vector<double> GripperGeometry::xBreaks() const
{
    if (variant == ChamberVariant::singleChamber) return {0, t0, width() - t0, width()};
    return {0, t0, t0 + a1, t0 + a1 + t2, t0 + a1 + t2 + a2, width()};
}
std::vector<double> GripperGeometry::yBreaks() const { return {0, t0, b - t0, b}; }
std::vector<double> GripperGeometry::zBreaks() const { return {-L, -L + t1, -t1, 0}; }

std::vector<int> GripperGeometry::cells(const std::vector<double>& breaks) const
{
    std::vector<int> counts;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
        const double length = breaks[i + 1] - breaks[i];
        const int byElementSize = static_cast<int>(std::ceil(length / elementSize - 1e-9));
        counts.push_back(std::max(wallCells, byElementSize) << refinement);
    }
    return counts;
}

Eigen::Vector3d GripperGeometry::place(int finger, const Eigen::Vector3d& p) const
{
    if (fingers == 1) return p;
    const double angle = 2 * std::numbers::pi * finger / fingers, c = std::cos(angle), s = std::sin(angle);
    // Radially out along the finger's x, centred in its depth y.
    const double radial = palmRadius + p.x(), tangential = p.y() - 0.5 * b;
    return {c * radial - s * tangential, s * radial + c * tangential, p.z()};
}

Eigen::Vector3d GripperGeometry::local(int finger, const Eigen::Vector3d& w) const
{
    if (fingers == 1) return w;
    const double angle = 2 * std::numbers::pi * finger / fingers, c = std::cos(angle), s = std::sin(angle);
    const double radial = c * w.x() + s * w.y(), tangential = -s * w.x() + c * w.y();
    return {radial - palmRadius, tangential + 0.5 * b, w.z()};
}

GripperGeometry GripperGeometry::read(const core::Dictionary& dict)
{
    GripperGeometry g;
    static const std::vector<std::string> variants{"dualChamber", "singleChamber"};
    const std::string variant = dict.getChoiceOrDefault("variant", variants, "dualChamber");
    g.variant = variant == "singleChamber" ? ChamberVariant::singleChamber : ChamberVariant::dualChamber;
    g.a1 = dict.getPositiveOrDefault("a1", g.a1);
    g.a2 = dict.getPositiveOrDefault("a2", g.a2);
    g.t0 = dict.getPositiveOrDefault("t0", g.t0);
    g.t1 = dict.getPositiveOrDefault("t1", g.t1);
    g.t2 = dict.getPositiveOrDefault("t2", g.t2);
    g.b = dict.getPositiveOrDefault("b", g.b);
    g.L = dict.getPositiveOrDefault("L", g.L);
    g.elementSize = dict.getPositiveOrDefault("elementSize", g.elementSize);
    g.wallCells = dict.getOrDefault<int>("wallCells", g.wallCells);
    g.refinement = dict.getOrDefault<int>("refinement", g.refinement);

    if (g.wallCells < 2)
        throw dict.error("wallCells", "expected at least 2 cells through every wall (one cell cannot carry bending), found " + std::to_string(g.wallCells));
    if (g.refinement < 0 || g.refinement > 4)
        throw dict.error("refinement", "expected a refinement level from 0 to 4 (each level is 8x the elements), found " + std::to_string(g.refinement));
    if (g.b <= 2 * g.t0)
        throw dict.error("b", "the depth b (walls included) must exceed 2 t0 = " + std::to_string(2 * g.t0) + " m so that the chambers have room");
    if (g.L <= 2 * g.t1)
        throw dict.error("L", "the length L (caps included) must exceed 2 t1 = " + std::to_string(2 * g.t1) + " m so that the chambers have room");
    const struct { const char* keyword; double size; } cavitySizes[] = {
        {"a1", g.a1}, {"a2", g.a2}, {"b", g.b - 2 * g.t0}, {"L", g.L - 2 * g.t1}};
    for (const auto& c : cavitySizes)
        if (c.size < g.elementSize)
            throw dict.error(dict.found(c.keyword) ? c.keyword : "elementSize",
                             "a cavity dimension (" + std::to_string(c.size) + " m, from " + c.keyword + ") is narrower than elementSize = "
                                 + std::to_string(g.elementSize) + " m: reduce elementSize or widen the cavity");
    if (dict.found("gripper")) {
        const core::Dictionary& gripper = dict.subDict("gripper");
        g.fingers = gripper.get<int>("fingers");
        if (g.fingers < 2 || g.fingers > 4)
            throw gripper.error("fingers", "expected 2, 3 or 4 fingers (one finger: leave the gripper sub-dictionary out), found " + std::to_string(g.fingers));
        g.palmRadius = gripper.getPositive("palmRadius");
        // Neighbouring fingers must not overlap at the palm: the half-depth b/2 of each at the
        // inner face, turned by 2 pi / fingers.
        const double halfAngle = std::numbers::pi / g.fingers;
        // (Fingers that just touch would share nodes once gmsh merges duplicates: refused too.)
        if (g.fingers > 2 && g.palmRadius * std::tan(halfAngle) <= 0.5 * g.b * (1 + 1e-9))
            throw gripper.error("palmRadius", "the fingers overlap at the palm: with " + std::to_string(g.fingers) + " fingers of depth b = "
                                                  + std::to_string(g.b) + " m the palm radius must be at least " + std::to_string(0.5 * g.b / std::tan(halfAngle)) + " m");
    }
    const double longest = std::max({g.width(), g.b, g.L});
    const double cellsAlong = longest / g.elementSize * (1 << g.refinement);
    if (cellsAlong > 2000)
        throw dict.error("elementSize", "gives " + std::to_string(static_cast<long>(cellsAlong)) + " cells along the longest side; expected at most 2000");
    return g;
}

} // namespace softgrain::mesh
