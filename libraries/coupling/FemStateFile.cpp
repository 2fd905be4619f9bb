#include "coupling/FemStateFile.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/FileText.hpp"
#include "core/InputError.hpp"
#include "coupling/BinaryStream.hpp"

namespace softgrain::coupling {
namespace {

// Version 3 added the critical-step calibration at the end (the limit, the element estimate it was
// made with, the fingerprint of the model it was made for); version 2 files (without it) still
// read, and their restart calibrates the step again at the restart state. Version 4 added the
// momenta and accelerations of selective mass scaling (a restart from an older file computes the
// momenta from the velocities and solves from zero: equal to the uninterrupted run within the
// solves' tolerance).
constexpr char magic[] = "softgrain fem.state 4\n";
constexpr char magicVersion3[] = "softgrain fem.state 3\n";
constexpr char magicVersion2[] = "softgrain fem.state 2\n";

} // namespace

// The size of fem::SolverState when this file last listed all its fields (x86-64, libstdc++): a
// new field changes it, and then the restart file must gain the field too, or restarts would
// silently lose it.
static_assert(sizeof(fem::SolverState) == 736 && sizeof(fem::RigidBodyState) == 192,
              "fem::SolverState changed: write and read its new fields in FemStateFile.cpp");

void writeFemState(const std::filesystem::path& file, const fem::SolverState& s)
{
    Writer w;
    w.raw(magic, sizeof magic - 1);
    w.number(s.time);
    w.number(s.previousStep);
    w.word(static_cast<std::uint64_t>(s.stepCount));
    w.nodal(s.position);
    w.nodal(s.velocity);
    w.nodal(s.previousExternalForce);
    w.nodal(s.previousInternalForce);
    w.nodal(s.previousDampingForce);
    w.number(s.adaptiveDamping);
    w.count(s.elementRotation.size());
    for (const auto& q : s.elementRotation) w.matrix(q.coeffs());
    w.array(s.eigenstrainSensitivity);
    w.array(s.previousEigenstrain);
    w.count(s.rigidBodies.size());
    for (const auto& b : s.rigidBodies) {
        w.matrix(b.centre);
        w.matrix(b.rotation);
        w.matrix(b.velocity);
        w.matrix(b.angularVelocity);
        w.matrix(b.previousInternalForce);
        w.matrix(b.previousInternalTorque);
    }
    const auto& e = s.energy;
    for (double v : {e.internal, e.hourglass, e.kinetic, e.externalWork, e.eigenstrainWork, e.damping, e.hourglassDissipation, e.initial}) w.number(v);
    w.number(s.previousKinetic);
    w.number(s.pendingDissipation);
    w.number(s.calibratedCriticalStep);
    w.number(s.calibrationElementEstimate);
    w.word(s.calibrationModel);
    w.nodal(s.momentum);
    w.nodal(s.acceleration);
    core::writeFileAtomically(file, w.bytes());
}

fem::SolverState readFemState(const std::filesystem::path& file)
{
    const std::optional<std::string> bytes = core::readFileText(file);
    if (!bytes) throw core::InputError({file.string(), 0}, "", "cannot open the membrane restart state");
    return parseFemState(*bytes, file.string());
}

fem::SolverState parseFemState(const std::string& bytes, const std::string& file)
{
    static_assert(sizeof magic == sizeof magicVersion2 && sizeof magic == sizeof magicVersion3);
    const bool version2 = bytes.compare(0, sizeof magicVersion2 - 1, magicVersion2) == 0;
    const bool version3 = bytes.compare(0, sizeof magicVersion3 - 1, magicVersion3) == 0;
    if (!version2 && !version3 && bytes.compare(0, sizeof magic - 1, magic) != 0)
        throw core::InputError({file, 0}, "", "not a softgrain fem.state file of version 2, 3 or 4 (written by another version?)");
    Reader r(bytes.substr(sizeof magic - 1), file);
    fem::SolverState s;
    s.time = r.number();
    s.previousStep = r.number();
    // Not a length: a long run on a small mesh has more steps than its file has bytes.
    const std::uint64_t steps = r.word();
    if (steps > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) throw r.error("a negative step count");
    s.stepCount = static_cast<std::int64_t>(steps);
    s.position = r.nodal();
    s.velocity = r.nodal();
    s.previousExternalForce = r.nodal();
    s.previousInternalForce = r.nodal();
    s.previousDampingForce = r.nodal();
    if (s.velocity.size() != s.position.size()) throw r.error("velocities for another node count than the positions");
    s.adaptiveDamping = r.number();
    s.elementRotation.resize(r.count(4 * sizeof(double)));
    for (auto& q : s.elementRotation) r.matrix(q.coeffs());
    s.eigenstrainSensitivity = r.array();
    s.previousEigenstrain = r.array();
    s.rigidBodies.resize(r.count(24 * sizeof(double)));
    for (auto& b : s.rigidBodies) {
        r.matrix(b.centre);
        r.matrix(b.rotation);
        r.matrix(b.velocity);
        r.matrix(b.angularVelocity);
        r.matrix(b.previousInternalForce);
        r.matrix(b.previousInternalTorque);
    }
    auto& e = s.energy;
    for (double* v : {&e.internal, &e.hourglass, &e.kinetic, &e.externalWork, &e.eigenstrainWork, &e.damping, &e.hourglassDissipation, &e.initial}) *v = r.number();
    s.previousKinetic = r.number();
    s.pendingDissipation = r.number();
    if (!version2) {
        s.calibratedCriticalStep = r.number();
        s.calibrationElementEstimate = r.number();
        s.calibrationModel = r.word();
        const auto valid = [](double v) { return std::isfinite(v) && v >= 0; };
        if (!valid(s.calibratedCriticalStep) || !valid(s.calibrationElementEstimate) ||
            (s.calibratedCriticalStep > 0) != (s.calibrationElementEstimate > 0))
            throw r.error("a critical-step calibration that is negative, not finite or half missing");
    }
    if (!version2 && !version3) {
        s.momentum = r.nodal();
        s.acceleration = r.nodal();
        for (const auto* v : {&s.momentum, &s.acceleration})
            if (v->size() != 0 && v->size() != s.position.size()) throw r.error("momenta or accelerations for another node count than the positions");
    }
    r.requireEnd();
    return s;
}

} // namespace softgrain::coupling
