// bendingStiffness: the actuated finger's bending stiffness S_a = N' z' / (phi_max - phi') (Eq. 6).
//
// Description
//     The second stage of the paper's Sec. 2.1: from an actuated time directory <t> (default the
//     latest), prepares a probe case postProcessing/bendingStiffness/<t>/probe/ (a copy of the
//     case's system/, constant/, 0/particles and <t>/), adds a tip load to its constant/actuationProperties
//     (tipLoad { force; startTime <t>; rampTime; }) or, with `probe object`, a pad pressed against
//     the tip (constant/objectProperties, below), sets its controlDict to start at <t> and
//     end after the ramp and a hold, and runs demFemSolver there (log: probe/log.demFemSolver).
//     The case itself is not touched. Then, at every probe time, measures the load, the tip
//     displacement, phi_max and the signed tip angle phi, writes
//     postProcessing/bendingStiffness/<t>/bendingStiffness.dat and prints S_a from the last
//     probe time in N m/rad and N m/deg. Definitions: libraries/postProcessing/BendingStiffness.hpp
//     and docs/postProcessing.md.
//
//     system/bendingStiffnessDict:
//         load          0.05;           // N' (N), magnitude of the tip load
//         direction     opposeBending;  // opposeBending (default) | (x y z): the load's direction
//         rampTime      1;              // s, linear ramp from <t>
//         holdTime      0.5;            // s, load held before the measurement
//         writeInterval 0.1;            // s, probe time directories (default rampTime / 10)
//         quasiStatic   { membraneDamping 40; kineticDamping yes; }   // optional: replaces
//                                       // these entries of controlDict's quasiStatic in the probe
//         probe         tipLoad;        // tipLoad (default): N' on the end board's nodes | object:
//                                       // a free rigid pad pressed against the tip's side by N'
//         pad           { thickness 0.005; height 0.013; friction 1; stiffness 5e7; density 1000; }
//                                       // optional, probe object: the pad (a box as wide as the
//                                       // finger is deep plus 20 %, from 1 mm below the tip face
//                                       // up the side the load pushes), its contact, its density
//
//     With `probe object` the probe case has no tipLoad but a constant/objectProperties: the pad,
//     placed 0.05 mm off the side's outermost node over its height and turned with the end board
//     (the tip face's best-fit rotation), free, without gravity, released at <t> and pushed by N'
//     along the load's direction, ramped as the tip load (the paper's "contact with an object").
//     At rest the contact carries N' through the pad's centre, so z' is that centre's height; the
//     report prints the contact's force along the load beside N'.
//
// Usage
//     bendingStiffness [-case DIR] [-time T | -latestTime] [-load N] [-direction '(x y z)']
//                      [-solver PATH] [-overwrite]
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/Application.hpp"
#include "core/Dictionary.hpp"
#include "core/InputError.hpp"
#include "postProcessing/BendingStiffness.hpp"
#include "postProcessing/MembraneSeries.hpp"
#include "postProcessing/ResultTable.hpp"

extern char** environ;

using namespace softgrain;
using namespace softgrain::postProcessing;
namespace fs = std::filesystem;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

const std::vector<std::string> kQuasiStaticKeywords{"membraneMassScaling", "particleDensityScaling", "particleStiffnessScaling",
                                                    "membraneDamping", "particleDamping", "kineticDamping"};

struct ProbeSettings {
    double load = 0;                          // N
    std::optional<Eigen::Vector3d> direction; // empty: oppose the bending
    double rampTime = 0, holdTime = 0, writeInterval = 0;
    std::vector<std::pair<std::string, std::string>> quasiStatic;   // keyword, value text
    bool byObject = false;                    // probe object: a pad pressed against the tip's side
    struct Pad {
        double thickness = 0.005, height = 0.013, friction = 1.0, stiffness = 5e7, density = 1000.0;
    } pad;
};

const std::vector<std::string> kProbes{"object", "tipLoad"};
constexpr double kPadGap = 5e-5;      // m: the pad starts this far off the side face
constexpr double kPadBelowTip = 1e-3; // m: the pad reaches this far below the tip face (its corner nodes inside)

std::string valueText(const core::Entry& e)
{
    std::string text;
    for (const auto& t : e.value) text += (text.empty() || text.back() == '(' || t.text == ")" ? "" : " ") + t.text;
    return text;
}

std::string number(double v)
{
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

std::string vectorText(const Eigen::Vector3d& v)
{
    char text[96];
    std::snprintf(text, sizeof text, "(%.17g %.17g %.17g)", v.x(), v.y(), v.z());
    return text;
}

Eigen::Vector3d parseDirection(const std::string& text, const core::SourceLocation& where)
{
    const auto d = core::Dictionary::parse("direction " + text + ";", where.file);
    return d.get<Eigen::Vector3d>("direction");
}

ProbeSettings readSettings(const core::Case& theCase, const core::ArgList& args)
{
    const auto file = theCase.system("bendingStiffnessDict");
    if (!fs::exists(file)) throw core::InputError({file.string(), 0}, "", "missing: the probe's load, rampTime and holdTime are read from it");
    const auto dict = core::Dictionary::readFile(file);
    ProbeSettings s;
    s.load = args.found("load") ? args.getDouble("load") : dict.getPositive("load");
    if (args.found("load")) dict.allowUnread("load");
    if (!(s.load > 0)) throw core::InputError({"command line", 0}, "-load", "expected a positive load magnitude N' in N");
    if (args.found("direction")) {
        s.direction = parseDirection(args.get("direction"), {"command line", 0});
        dict.allowUnread("direction");
    } else if (dict.found("direction")) {
        const auto& e = dict.entry("direction");
        if (!(e.value.size() == 1 && e.value.front().text == "opposeBending")) s.direction = dict.get<Eigen::Vector3d>("direction");
    }
    if (s.direction && !(s.direction->norm() > 0))
        throw core::InputError({file.string(), 0}, "direction", "expected a non-zero vector (or opposeBending)");
    if (s.direction) *s.direction = s.direction->normalized();
    s.rampTime = dict.getPositive("rampTime");
    s.holdTime = dict.getPositive("holdTime");
    s.writeInterval = dict.getPositiveOrDefault("writeInterval", s.rampTime / 10);
    if (dict.found("quasiStatic")) {
        const auto& q = dict.subDict("quasiStatic");
        for (const auto& keyword : q.keywords()) {
            if (std::find(kQuasiStaticKeywords.begin(), kQuasiStaticKeywords.end(), keyword) == kQuasiStaticKeywords.end()) {
                std::string valid;
                for (const auto& k : kQuasiStaticKeywords) valid += " " + k;
                throw q.error(keyword, "not a quasiStatic entry of controlDict; valid:" + valid);
            }
            s.quasiStatic.emplace_back(keyword, valueText(q.entry(keyword)));
        }
    }
    s.byObject = dict.getChoiceOrDefault("probe", kProbes, "tipLoad") == "object";
    if (s.byObject && fs::exists(theCase.constant("objectProperties")))
        throw core::InputError({theCase.constant("objectProperties").string(), 0}, "",
                               "the case has an object already: probe object needs the finger alone (use probe tipLoad)");
    if (dict.found("pad")) {
        if (!s.byObject) throw dict.error("pad", "is read with 'probe object' only (the probe is tipLoad)");
        const auto& p = dict.subDict("pad");
        s.pad.thickness = p.getPositiveOrDefault("thickness", s.pad.thickness);
        s.pad.height = p.getPositiveOrDefault("height", s.pad.height);
        s.pad.friction = p.getOrDefault<double>("friction", s.pad.friction);
        if (!(s.pad.friction >= 0)) throw p.error("friction", "expected a Coulomb friction coefficient >= 0");
        s.pad.stiffness = p.getPositiveOrDefault("stiffness", s.pad.stiffness);
        s.pad.density = p.getPositiveOrDefault("density", s.pad.density);
    }
    dict.checkAllRead();
    return s;
}

// Where the pad goes: against the finger's side that faces away from the load's direction, at the
// tip, turned with the tip face. The tip face's best-fit rotation R and its centre carry the
// reference (mesh) frame, where the finger hangs along -z with its sides normal to x, to now. The
// nodes as they are now, taken back into that frame, give the side's position over the pad's
// height: a bent finger's side curves by kappa h^2 / 2 over it, so the pad goes off the side's
// outermost node there, not off the tip's corner.
struct PadPose {
    Eigen::Vector3d centre, size, rotationVector;
    double heightAboveTip = 0;   // of the pad's centre, along the finger, m
};

PadPose placePad(const mesh::HexMesh& mesh, const mesh::NodeCoordinates& now, const Eigen::Vector3d& direction, const ProbeSettings::Pad& pad,
                 const fs::path& dictFile)
{
    const TipMeasurement tip(mesh);
    const Eigen::Vector3d referenceCentre = tip.referenceTipCentre(), currentCentre = tip.tipCentre(now);
    const Eigen::Matrix3d rotation = tip.tipRotation(now);
    // The load's direction in the tip frame decides the side: pushing towards +x the pad sits on
    // the -x side. A tip turned 45 deg or more from the load would let the pad slide off.
    const double along = (rotation.transpose() * direction).x();
    if (std::abs(along) < std::cos(std::numbers::pi / 4))
        throw core::InputError({dictFile.string(), 0}, "probe",
                               "the tip has turned 45 deg or more from the load's direction: a pad pushed along it would slide off the tip's side; "
                               "use probe tipLoad");
    const double sense = along > 0 ? -1.0 : 1.0;   // the side, -x or +x in the tip frame
    const double bottom = referenceCentre.z() - kPadBelowTip, top = bottom + pad.height;
    double side = -std::numeric_limits<double>::infinity();   // outermost node along `sense` over the band
    const auto [yMin, yMax] = std::minmax_element(mesh.nodes.y.begin(), mesh.nodes.y.end());
    for (std::size_t k = 0; k < mesh.nodes.x.size(); ++k) {
        const Eigen::Vector3d q = rotation.transpose() * (now[k] - currentCentre) + referenceCentre;
        if (q.z() >= bottom && q.z() <= top) side = std::max(side, sense * q.x());
    }
    const double x = sense * (side + kPadGap + 0.5 * pad.thickness);
    const double lift = 0.5 * pad.height - kPadBelowTip;
    const Eigen::Vector3d inReference(x, referenceCentre.y(), referenceCentre.z() + lift);
    const Eigen::AngleAxisd turn(rotation);
    return {currentCentre + rotation * (inReference - referenceCentre), Eigen::Vector3d(pad.thickness, 1.2 * (*yMax - *yMin), pad.height),
            turn.angle() * turn.axis(), lift};
}

void writePadObject(const fs::path& file, const PadPose& pose, const Eigen::Vector3d& force, const core::TimeDirectory& start, const ProbeSettings& s)
{
    auto object = core::Dictionary::parse("", file.string());
    object.set("shape", "box");
    object.setSubDict("box").set("size", vectorText(pose.size));
    object.set("density", number(s.pad.density));
    object.set("centre", vectorText(pose.centre));
    object.set("orientation", vectorText(pose.rotationVector));
    object.set("motion", "free");
    object.set("releaseTime", start.name);
    object.set("gravity", "(0 0 0)");
    auto& pull = object.setSubDict("pull");
    pull.set("force", vectorText(force));
    pull.set("startTime", start.name);
    pull.set("rampTime", number(s.rampTime));
    auto& contact = object.setSubDict("contact");
    contact.set("stiffness", number(s.pad.stiffness));
    contact.set("friction", number(s.pad.friction));
    contact.set("dampingRatio", "0.5");
    contact.set("maxPenetration", number(0.5 * s.pad.thickness));
    object.writeFile(file, "objectProperties");
}

// Copies system/, constant/, the bed at time 0 (0/particles: a restart builds the solver from it,
// and an expansion finger's particles grow from its radii) and the start time directory into the
// probe case and sets its dictionaries (through the dictionary writer, as setDict does).
void prepareProbe(const core::Case& theCase, const fs::path& probe, const core::TimeDirectory& start, const Eigen::Vector3d& force,
                  const ProbeSettings& s, const std::optional<PadPose>& pad)
{
    fs::create_directories(probe);
    for (const char* dir : {"system", "constant"}) fs::copy(theCase.root() / dir, probe / dir, fs::copy_options::recursive);
    const std::string zero = core::Case::timeName(0.0);
    if (start.name != zero && fs::exists(theCase.time(zero) / "particles")) {   // (a probe from time 0 copies it below)
        fs::create_directories(probe / zero);
        fs::copy_file(theCase.time(zero) / "particles", probe / zero / "particles");
    }
    fs::copy(theCase.time(start.name), probe / start.name, fs::copy_options::recursive);

    const core::Case probeCase(probe);
    auto control = core::Dictionary::readFile(probeCase.system("controlDict"));
    control.set("startFrom", "startTime");
    control.set("startTime", start.name);
    control.set("endTime", number(start.value + s.rampTime + s.holdTime));
    control.set("writeInterval", number(s.writeInterval));
    if (!s.quasiStatic.empty()) {
        auto& q = control.setSubDict("quasiStatic");
        for (const auto& [keyword, value] : s.quasiStatic) q.set(keyword, value);
    }
    control.writeFile(probeCase.system("controlDict"), "controlDict");

    auto actuation = core::Dictionary::readFile(probeCase.constant("actuationProperties"));
    if (actuation.remove("tipLoad")) std::printf("Note: the case's tipLoad is %s in the probe case\n", pad ? "removed" : "replaced by the probe's");
    if (pad) {
        writePadObject(probeCase.constant("objectProperties"), *pad, force, start, s);
    } else {
        auto& tip = actuation.setSubDict("tipLoad");
        tip.set("force", vectorText(force));
        tip.set("startTime", start.name);
        tip.set("rampTime", number(s.rampTime));
    }
    actuation.writeFile(probeCase.constant("actuationProperties"), "actuationProperties");
    if (actuation.found("actuationTime") && actuation.get<double>("actuationTime") > start.value * (1 + 1e-9))
        std::printf("Note: time %s is before the end of the actuation (actuationTime %g s): the actuation goes on during the probe\n",
                    start.name.c_str(), actuation.get<double>("actuationTime"));
}

// The solver: -solver PATH, else demFemSolver next to this executable, else on PATH.
std::string solverExecutable(const core::ArgList& args)
{
    if (args.found("solver")) return args.get("solver");
    std::error_code ec;
    const auto self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto sibling = self.parent_path() / "demFemSolver";
        if (fs::exists(sibling)) return sibling.string();
    }
    return "demFemSolver";
}

// Runs `solver -case probe` with stdout and stderr into probe/log.demFemSolver; returns its exit
// status (127 when it could not be started).
class SpawnActions {
public:
    SpawnActions() { posix_spawn_file_actions_init(&actions_); }
    ~SpawnActions() { posix_spawn_file_actions_destroy(&actions_); }
    SpawnActions(const SpawnActions&) = delete;
    SpawnActions& operator=(const SpawnActions&) = delete;
    posix_spawn_file_actions_t* get() { return &actions_; }

private:
    posix_spawn_file_actions_t actions_;
};

int runSolver(const std::string& solver, const fs::path& probe, const fs::path& log)
{
    SpawnActions actions;
    posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
    std::string program = solver, caseOption = "-case", caseDir = probe.string();
    std::array<char*, 4> argv{program.data(), caseOption.data(), caseDir.data(), nullptr};
    pid_t pid = 0;
    if (posix_spawnp(&pid, program.c_str(), actions.get(), nullptr, argv.data(), environ) != 0) return 127;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return 127;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The contact's force on the finger along the load at the probe's last record
// (postProcessing/demFemSolver/<t>/objectForce.dat: the membrane's force on the object, so minus it).
// Returns the pad centre's z there.
double padContact(const fs::path& probe, const core::TimeDirectory& start, const Eigen::Vector3d& direction, double load)
{
    const fs::path file = probe / "postProcessing" / "demFemSolver" / start.name / "objectForce.dat";
    const ParsedTable table = readTable(file);
    if (table.rows.empty()) throw std::runtime_error(file.string() + ": no record to read the pad's contact from");
    const auto& last = table.rows.back();
    const auto at = [&](const char* name) { return last[table.column(name, file)]; };
    const double along = -Eigen::Vector3d(at("force_x"), at("force_y"), at("force_z")).dot(direction);
    std::printf("Pad contact at t = %.6g s: %.0f nodes (%.0f sticking), force along the load %.9g N (N' = %.9g N, %+.3g %%), centre (%.6g %.6g %.6g) m\n",
                at("time"), at("contacts"), at("sticking"), along, load, 100 * (along / load - 1), at("centre_x"), at("centre_y"), at("centre_z"));
    if (std::abs(along / load - 1) > 0.02)
        std::printf("Warning: the pad's contact carries %.3g %% of N': the probe is not at rest, or the pad slid off the tip; S_a uses N'\n",
                    100 * along / load);
    return at("centre_z");
}

} // namespace

int main(int argc, char* argv[])
{
    const core::AppInfo info{"bendingStiffness",
                             "Bending stiffness S_a = N' z' / (phi_max - phi') (Eq. 6): runs a probe (a tip load, or a pad pressed on the tip) through demFemSolver from an actuated time.",
                             {{"load", "N", "tip load magnitude N' (overrides bendingStiffnessDict's load)"},
                              {"direction", "(x y z)", "tip load direction (overrides bendingStiffnessDict; default: oppose the bending)"},
                              {"solver", "PATH", "demFemSolver executable (default: next to this one, else on PATH)"},
                              {"overwrite", "", "replace an existing postProcessing/bendingStiffness/<startTime>/ result and probe"}},
                             true};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const auto mesh = readCaseMesh(theCase, {"tip", "fixed"});
        const ProbeSettings settings = readSettings(theCase, args);

        // 1. The actuated start time (one time; default the latest).
        std::vector<core::TimeDirectory> selected;
        if (args.found("time")) selected = args.selectTimes(theCase);
        else if (const auto latest = theCase.latestTime()) selected = {*latest};
        else throw core::InputError({theCase.root().string(), 0}, "", "no time directory: run demFemSolver (the actuation) first");
        if (selected.size() != 1)
            throw core::InputError({"command line", 0}, "-time", "select exactly one actuated time directory (" + std::to_string(selected.size()) + " selected)");
        const core::TimeDirectory start = selected.front();
        if (!fs::exists(theCase.time(start.name) / "membrane"))
            throw core::InputError({(theCase.time(start.name) / "membrane").string(), 0}, "", "missing: the probe starts from an actuated state written by demFemSolver");

        // 2. The load's direction and the bending sense it opposes.
        const auto startState = readMembraneAt(theCase, start, mesh);
        const BendingState plusX = BendingMeasurement(mesh, 1.0).measure(startState.position);
        Eigen::Vector3d direction;
        if (settings.direction) direction = *settings.direction;
        else {
            const double length = plusX.tipHeight + plusX.displacement.z();
            if (std::abs(plusX.phiTip) < 1e-6 && std::abs(plusX.displacement.x()) < 1e-9 * length)
                throw core::InputError({theCase.system("bendingStiffnessDict").string(), 0}, "direction",
                                       "the finger is straight at time " + start.name + ": give the load's direction, e.g. (1 0 0)");
            direction = Eigen::Vector3d(plusX.phiTip > 0 ? -1.0 : 1.0, 0, 0);
        }
        if (std::abs(direction.x()) < 1e-12)
            throw core::InputError({theCase.system("bendingStiffnessDict").string(), 0}, "direction",
                                   "the load has no x component: it does not bend the finger in its bending plane x-z");
        const double sense = direction.x() > 0 ? -1.0 : 1.0;   // the bending sense the load turns back
        const Eigen::Vector3d force = settings.load * direction;
        const BendingMeasurement bending(mesh, sense);

        // 3. Result folder and probe case.
        const std::array<std::string, 2> files{"bendingStiffness.dat", "probe"};
        const bool overwrite = args.found("overwrite");
        const auto directory = resultDirectory(theCase, "bendingStiffness", start.name, files, overwrite);
        const fs::path probe = directory / "probe";
        // Prepared under a hidden name and renamed into place: a probe folder that exists is complete.
        const fs::path preparing = directory / ".probe.preparing";
        fs::remove_all(preparing);
        std::optional<PadPose> pad;
        if (settings.byObject) pad = placePad(mesh, startState.position, direction, settings.pad, theCase.system("bendingStiffnessDict"));
        try {
            prepareProbe(theCase, preparing, start, force, settings, pad);
        } catch (...) {
            fs::remove_all(preparing);
            throw;
        }
        if (overwrite) fs::remove_all(probe);
        fs::rename(preparing, probe);
        const fs::path log = probe / "log.demFemSolver";
        const std::string solver = solverExecutable(args);
        std::printf("Probe case %s: %s (%g %g %g) N from t = %s s over %g s, held %g s\n", probe.string().c_str(),
                    pad ? "a pad pressed against the tip's side by" : "tip load", force.x(), force.y(), force.z(), start.name.c_str(), settings.rampTime,
                    settings.holdTime);
        if (pad)
            std::printf("Pad: box %g x %g x %g m centred at (%g %g %g) m, %g m above the tip face, turned with the end board\n", pad->size.x(),
                        pad->size.y(), pad->size.z(), pad->centre.x(), pad->centre.y(), pad->centre.z(), pad->heightAboveTip);
        std::printf("Running %s -case %s (log: %s)\n", solver.c_str(), probe.string().c_str(), log.string().c_str());
        std::fflush(stdout);
        const int status = runSolver(solver, probe, log);
        if (status != 0)
            throw std::runtime_error("demFemSolver exited with status " + std::to_string(status) + " on the probe case; see " + log.string());

        // 4. The load-deflection curve at every probe time.
        const core::Case probeCase(probe);
        std::vector<core::TimeDirectory> probeTimes;
        for (const auto& t : probeCase.times())
            if (t.value >= start.value - 1e-12 && fs::exists(probeCase.time(t.name) / "membrane")) probeTimes.push_back(t);
        if (probeTimes.size() < 2) throw std::runtime_error("the probe wrote no time directory after " + start.name + "; see " + log.string());
        ResultTable table({"bendingStiffness: load-deflection curve of the " + std::string(pad ? "pad" : "tip-load") + " probe from time " + start.name + " (docs/postProcessing.md)",
                           "load = N' clamp((t - t0)/rampTime, 0, 1), force direction " + vectorText(direction),
                           "delta = tip face centre displacement from constant/membrane.msh; phi_max unsigned as tipDisplacement",
                           "phi = signed tip-segment angle, positive in the bending sense the load turns back; z' = z_fixed - z_tip"},
                          {{"time", "s"}, {"load", "N"}, {"delta_x", "m"}, {"delta_z", "m"}, {"phi_max", "deg"}, {"phi", "deg"}, {"zPrime", "m"}});
        BendingState before, last, previous;
        for (std::size_t i = 0; i < probeTimes.size(); ++i) {
            const auto& t = probeTimes[i];
            const auto state = bending.measure(readMembraneAt(probeCase, t, mesh).position);
            if (i == 0) before = state;
            previous = last;
            last = state;
            const double load = settings.load * rampFactor(t.value, start.value, settings.rampTime);
            const std::array<double, 7> row{t.value, load, state.displacement.x(), state.displacement.z(), state.phiMax, state.phiTip, state.tipHeight};
            table.addRow(row);
            std::printf("Time = %s  load = %.6g N  delta = (%.6g %.6g) m  phi = %.6g deg\n", t.name.c_str(), load, row[2], row[3], row[5]);
        }
        const double endTime = probeTimes.back().value;
        if (endTime < start.value + settings.rampTime + settings.holdTime - 1e-9 * (settings.rampTime + settings.holdTime))
            throw std::runtime_error("the probe stopped at t = " + probeTimes.back().name + " s, before the end of the hold; see " + log.string());
        // The curve is kept also when Eq. 6 has no answer (a load that did not turn the tip back).
        table.write(directory / files[0]);
        // z' is the load's moment arm about the fixed end: the tip's height for the tip load; for the
        // pad, the height of its centre, through which its contact's resultant passes at rest.
        const double padCentreZ = pad ? padContact(probe, start, direction, settings.load) : 0.0;
        const double arm = pad ? bending.fixedEndZ() - padCentreZ : last.tipHeight;
        const double stiffness = bendingStiffness(settings.load, arm, before.phiTip * kDegree, last.phiTip * kDegree);
        const double turn = before.phiTip - last.phiTip, lastChange = previous.phiTip - last.phiTip;

        std::printf("\nBefore the load (time %s): phi = %.9g deg, phi_max = %.9g deg\n", start.name.c_str(), before.phiTip, before.phiMax);
        std::printf("After the load (time %s): phi' = %.9g deg, tip height %.9g m, delta_x = %.9g m\n", probeTimes.back().name.c_str(), last.phiTip,
                    last.tipHeight, last.displacement.x());
        std::printf("Convergence: the tip angle changed by %.3g%% of the turn over the last write interval\n", 100 * std::abs(lastChange) / turn);
        std::printf("N' = %.9g N\nz' = %.9g m (%s)\nphi_max - phi' = %.9g deg\nS_a = %.9g N m/rad\nS_a = %.9g N m/deg\n", settings.load, arm,
                    pad ? "the pad centre's height below the fixed end" : "the tip's height below the fixed end", turn, stiffness, stiffness * kDegree);
        std::printf("\nWrote %s\n", (directory / files[0]).string().c_str());
        return 0;
    });
}
