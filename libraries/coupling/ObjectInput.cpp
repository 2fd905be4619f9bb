#include "coupling/ObjectInput.hpp"

#include <array>
#include <string_view>

#include "core/Selection.hpp"

namespace softgrain::coupling {
namespace {

using core::Dictionary;

struct ObjectShapeEntry {
    std::string_view name;
    fem::ObjectGeometry (*make)(const Dictionary& size);
};

Eigen::Vector3d positiveVector(const Dictionary& d, std::string_view keyword)
{
    const auto v = d.get<Eigen::Vector3d>(keyword);
    if (!(v.minCoeff() > 0)) throw d.error(keyword, "expected three positive lengths (m)");
    return v;
}

const std::array<ObjectShapeEntry, 3> kObjectShapes{{
    {"box", [](const Dictionary& d) { return fem::ObjectGeometry::box(positiveVector(d, "size")); }},
    {"cylinder", [](const Dictionary& d) { return fem::ObjectGeometry::cylinder(d.getPositive("radius"), d.getPositive("length")); }},
    {"sphere", [](const Dictionary& d) { return fem::ObjectGeometry::sphere(d.getPositive("radius")); }},
}};

struct ObjectMotionEntry {
    std::string_view name;
    fem::ObjectMotion motion;
};
const std::array<ObjectMotionEntry, 2> kObjectMotions{{{"free", fem::ObjectMotion::free}, {"prescribed", fem::ObjectMotion::prescribed}}};

} // namespace

fem::VectorRamp readRamp(const Dictionary& d, std::string_view valueKeyword)
{
    fem::VectorRamp ramp;
    ramp.value = d.get<Eigen::Vector3d>(valueKeyword);
    ramp.startTime = d.found("startTime") ? d.getInRange("startTime", 0.0, 1e30) : 0.0;
    ramp.rampTime = d.found("rampTime") ? d.getInRange("rampTime", 0.0, 1e30) : 0.0;
    return ramp;
}

ObjectSettings readObject(const Dictionary& d, const Eigen::Vector3d& gravity, const core::Messages& out)
{
    ObjectSettings s;
    const ObjectShapeEntry& shape = core::selectByName(d, "shape", "object shape", kObjectShapes, out);
    const fem::ObjectGeometry geometry = shape.make(d.subDict(shape.name));
    const Eigen::Vector3d centre = d.get<Eigen::Vector3d>("centre");
    if (d.found("density") == d.found("mass"))
        throw d.error(d.found("mass") ? "mass" : "density", "expected one of density (kg/m^3) and mass (kg), not both or neither");
    const double density = d.found("density") ? d.getPositive("density") : d.getPositive("mass") / geometry.volume();
    s.object = fem::RigidObject::solid(geometry, density, centre);
    if (d.found("orientation")) s.object.state.rotation = fem::rotationFromVector(d.get<Eigen::Vector3d>("orientation"));
    s.object.motion = core::selectByName(d, "motion", "object motion", kObjectMotions, out, "free").motion;
    if (s.object.motion == fem::ObjectMotion::prescribed) {
        s.object.prescribed = readRamp(d.subDict("prescribed"), "velocity");
        s.object.state.velocity = s.object.prescribed.at(0.0);
        for (const char* freeOnly : {"releaseTime", "pull", "gravity"})
            if (d.found(freeOnly)) throw d.error(freeOnly, "expected only with motion free (a prescribed object follows prescribed/velocity)");
    } else {
        d.allowUnread("prescribed");
        s.object.releaseTime = d.found("releaseTime") ? d.getInRange("releaseTime", 0.0, 1e30) : 0.0;
        s.object.gravity = d.found("gravity") ? d.get<Eigen::Vector3d>("gravity") : gravity;
        if (d.found("pull")) s.object.pull = readRamp(d.subDict("pull"), "force");
    }
    const Dictionary& c = d.subDict("contact");
    s.contact.normalStiffness = c.getPositive("stiffness");
    s.contact.friction = c.getInRange("friction", 0.0, 10.0);
    s.contact.dampingRatio = c.found("dampingRatio") ? c.getInRange("dampingRatio", 0.0, 10.0) : 0.0;
    s.contact.maxPenetration = c.getPositive("maxPenetration");
    out.info("Object: %s of %.4g kg at (%g %g %g) m, %s; contact %.4g Pa/m, friction %g\n", std::string(shape.name).c_str(), s.object.mass,
             centre.x(), centre.y(), centre.z(), s.object.motion == fem::ObjectMotion::free ? "free" : "moved at a prescribed velocity",
             s.contact.normalStiffness, s.contact.friction);
    return s;
}

} // namespace softgrain::coupling
