#include "coupling/CaseSettings.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include "core/Dictionary.hpp"
#include "core/Selection.hpp"
#include "fem/MaterialInput.hpp"
#include "coupling/ParticleInputs.hpp"
#include "fem/Eigenstrain.hpp"

namespace softgrain::coupling {
namespace {

using core::Dictionary;


ControlSettings readControl(const Dictionary& d, const core::Messages& out)
{
    ControlSettings c;
    c.endTime = d.getPositive("endTime");
    c.writeInterval = d.getPositive("writeInterval");
    c.progressInterval = d.getPositiveOrDefault("progressInterval", c.progressInterval);
    c.deterministic = d.getOrDefault<bool>("deterministic", c.deterministic);
    if (d.found("gravity")) {
        const Eigen::Vector3d g = d.get<Eigen::Vector3d>("gravity");
        c.gravity = {g.x(), g.y(), g.z()};
    }
    if (d.found("timeStep")) {
        const Dictionary& t = d.subDict("timeStep");
        static const std::vector<std::string> modes{"automatic", "fixed"};
        c.timeStep.automatic = t.getChoiceOrDefault("mode", modes, "automatic") == "automatic";
        c.timeStep.autoSubCycles = t.found("subCycles") && t.get<std::string>("subCycles") == "auto";
        if (c.timeStep.autoSubCycles && !c.timeStep.automatic)
            throw t.error("subCycles", "auto needs mode automatic (a fixed demTimeStep gives the FEM step only with a number of sub-cycles)");
        if (!c.timeStep.autoSubCycles) c.timeStep.subCycles = t.getOrDefault<int>("subCycles", c.timeStep.subCycles);
        if (c.timeStep.subCycles < 1)
            throw t.error("subCycles", "expected an integer >= 1 (1 = synchronous DEM and FEM steps) or auto (as many as the membrane's step allows)");
        if (c.timeStep.automatic) {
            c.timeStep.demSafetyFactor = t.found("demSafetyFactor") ? t.getInRange("demSafetyFactor", 0, 1, true) : c.timeStep.demSafetyFactor;
            c.timeStep.femSafetyFactor = t.found("femSafetyFactor") ? t.getInRange("femSafetyFactor", 0, 1, true) : c.timeStep.femSafetyFactor;
        } else {
            c.timeStep.fixedDemStep = t.getPositive("demTimeStep");
        }
    }
    if (d.found("quasiStatic")) {
        const Dictionary& q = d.subDict("quasiStatic");
        auto& s = c.quasiStatic;
        s.membraneMassScaling = q.getPositiveOrDefault("membraneMassScaling", 1.0);
        s.selectiveMassScaling = q.getPositiveOrDefault("selectiveMassScaling", 1.0);
        if (s.selectiveMassScaling < 1)
            throw q.error("selectiveMassScaling", "expected a step factor >= 1 (1: off; mass is only ever added to the deformation modes)");
        const std::vector<std::string> methods{"consistent", "reciprocal"};
        s.selectiveMassMethod = q.getChoiceOrDefault("selectiveMassMethod", methods, s.selectiveMassMethod);
        s.reciprocalSmoothingPasses = q.getOrDefault<int>("reciprocalSmoothingPasses", s.reciprocalSmoothingPasses);
        if (s.reciprocalSmoothingPasses < 1 || s.reciprocalSmoothingPasses > 64)
            throw q.error("reciprocalSmoothingPasses", "expected an integer from 1 to 64 (products with the smoothing operator per step)");
        const std::vector<std::string> besideConstraints{"boardMotion", "lumped", "scaled"};
        s.selectiveMassBesideConstraints = q.getChoiceOrDefault("selectiveMassBesideConstraints", besideConstraints, s.selectiveMassBesideConstraints);
        if (s.selectiveMassBesideConstraints != "lumped" && s.selectiveMassMethod != "reciprocal")
            throw q.error("selectiveMassBesideConstraints", s.selectiveMassBesideConstraints +
                                                                " needs selectiveMassMethod reciprocal (the consistent mass has no such choice)");
        if (s.selectiveMassScaling > 1) out.info("Selecting selective mass scaling %s\n", s.selectiveMassMethod.c_str());
        s.particleDensityScaling = q.getPositiveOrDefault("particleDensityScaling", 1.0);
        s.particleStiffnessScaling = q.getPositiveOrDefault("particleStiffnessScaling", 1.0);
        s.membraneDamping = q.getOrDefault<double>("membraneDamping", 0.0);
        s.particleDamping = q.getOrDefault<double>("particleDamping", 0.0);
        s.kineticDamping = q.getOrDefault<bool>("kineticDamping", false);
        s.adaptiveDamping = q.getOrDefault<bool>("adaptiveDamping", false);
        if (s.membraneMassScaling < 1) throw q.error("membraneMassScaling", "expected a factor >= 1 (mass is only ever added)");
        if (s.membraneDamping < 0) throw q.error("membraneDamping", "expected a rate >= 0 (1/s)");
        if (s.particleDamping < 0) throw q.error("particleDamping", "expected a rate >= 0 (1/s)");
    }
    if (d.found("failure")) {
        const Dictionary& f = d.subDict("failure");
        c.limits.maxOverlapFraction = f.found("maxOverlapFraction") ? f.getInRange("maxOverlapFraction", 0, 1, true) : c.limits.maxOverlapFraction;
        c.limits.energyBalanceTolerance = f.found("energyBalanceTolerance") ? f.getInRange("energyBalanceTolerance", 0, 1, true) : c.limits.energyBalanceTolerance;
        c.limits.minTimeStepFraction = f.found("minTimeStepFraction") ? f.getInRange("minTimeStepFraction", 0, 1, true) : c.limits.minTimeStepFraction;
        c.limits.minVolumeFraction = f.found("minVolumeFraction") ? f.getInRange("minVolumeFraction", 0, 1, true) : c.limits.minVolumeFraction;
        c.limits.maxHourglassFraction = f.found("maxHourglassFraction") ? f.getInRange("maxHourglassFraction", 0, 1, true) : c.limits.maxHourglassFraction;
        c.limits.maxKineticToInternal = f.getOrDefault<double>("maxKineticToInternal", c.limits.maxKineticToInternal);
        if (c.limits.maxKineticToInternal < 0) throw f.error("maxKineticToInternal", "expected a ratio >= 0 (0: not checked)");
        c.limits.minSelfContactGapFraction = f.found("minSelfContactGapFraction") ? f.getInRange("minSelfContactGapFraction", 0, 1) : c.limits.minSelfContactGapFraction;
    }
    if (d.found("equilibrium")) {
        const Dictionary& e = d.subDict("equilibrium");
        c.equilibrium.tolerance = e.getPositiveOrDefault("tolerance", c.equilibrium.tolerance);
        c.equilibrium.hold = e.getOrDefault<bool>("hold", false);
        if (c.equilibrium.hold) c.equilibrium.maxHoldTime = e.getPositive("maxHoldTime");
        else e.allowUnread("maxHoldTime");
    }
    if (c.writeInterval > c.endTime) throw d.error("writeInterval", "is longer than endTime: nothing would be written");
    return c;
}

MembraneSettings readMembrane(const Dictionary& d, const core::Messages& out)
{
    MembraneSettings m;
    m.density = d.getPositive("density");
    m.material = fem::readMaterial(d, "model", out);
    const auto moduli = fem::smallStrainModuli(m.material);
    m.formulation = core::selectByName(d, "formulation", "element formulation", fem::kFormulations, out, "onePointHourglass").formulation;
    if (d.found("hourglass")) {
        const Dictionary& h = d.subDict("hourglass");
        static const std::vector<std::string> types{"stiffness", "viscous"};
        m.hourglass.type = fem::hourglassTypeByName(h.getChoiceOrDefault("type", types, "stiffness"));
        m.hourglass.coefficient = h.getOrDefault<double>("coefficient", 1.0);
        if (m.hourglass.coefficient < 0) throw h.error("coefficient", "expected a coefficient >= 0 (0 switches hourglass control off)");
    }
    // The membrane as a DEM wall: Hertz with kContactModulusFactor times its small-strain modulus
    // unless the case says otherwise (modulusFactor, or youngsModulus outright). With its own
    // modulus (the paper's choice) a particle sinks a third of the 2 mm wall's thickness into it
    // on top of what the elements deform; 100 times it keeps that below 3 % at no cost in steps
    // (docs/model.md, "Wall contact stiffness").
    double factor = kContactModulusFactor;
    std::optional<double> given;
    m.contactPoissonRatio = moduli.poisson;
    if (d.found("contact")) {
        const Dictionary& c = d.subDict("contact");
        factor = c.getPositiveOrDefault("modulusFactor", factor);
        if (c.found("youngsModulus")) given = c.getPositive("youngsModulus");
        if (c.found("poissonRatio")) m.contactPoissonRatio = c.getInRange("poissonRatio", -1.0, 0.5, true, true);
    }
    m.contactYoungsModulus = given ? *given : factor * moduli.young;
    if (given)
        out.info("Membrane as the particles' wall: Hertz, E = %.4g Pa (given), nu = %g\n", m.contactYoungsModulus, m.contactPoissonRatio);
    else
        out.info("Membrane as the particles' wall: Hertz, E = %.4g Pa (%g times the membrane's small-strain modulus %.4g Pa), nu = %g\n",
                 m.contactYoungsModulus, factor, moduli.young, m.contactPoissonRatio);
    return m;
}

ActuationSettings readActuation(const Dictionary& d, const core::Messages& out)
{
    ActuationSettings a;
    const ActuationModeEntry& mode = core::selectByName(d, "actuation", "actuation", kActuationModes, out);
    a.modeName = std::string(mode.name);
    a.mode = mode.mode;
    a.actuationTime = d.getPositive("actuationTime");
    const Dictionary& m = d.subDict(a.modeName);
    a.law = std::string(core::selectByName(m, "law", "ramp law", fem::rampLaws(), out, "linear").name);
    if (a.mode == ActuationMode::shrinkage || a.mode == ActuationMode::expansion) {
        // The paper's law eps = coefficient (T1 - T0) tau, tau = t / actuationTime in [0, 1].
        const char* coefficientName = a.mode == ActuationMode::shrinkage ? "gamma" : "alpha";
        a.gamma = m.get<double>(coefficientName);
        const double t0 = m.getPositive("T0"), t1 = m.getPositive("T1");
        a.temperatureRise = t1 - t0;
        a.finalStrain = a.gamma * a.temperatureRise;
        if (a.finalStrain <= -1.0) throw m.error(coefficientName, "gives a final strain of " + std::to_string(a.finalStrain) + " <= -1: the material would vanish");
        if (a.mode == ActuationMode::shrinkage && a.finalStrain >= 0) throw m.error(coefficientName, "shrinkage needs gamma (T1 - T0) < 0");
        if (a.mode == ActuationMode::expansion && a.finalStrain <= 0) throw m.error(coefficientName, "expansion needs alpha (T1 - T0) > 0");
    } else {
        a.pressure = m.get<double>("pressure");
        if (a.mode == ActuationMode::pneumatic && a.pressure <= 0) throw m.error("pressure", "a pneumatic actuator needs a positive (inflating) pressure, Pa");
        if (a.mode == ActuationMode::vacuum && a.pressure >= 0) throw m.error("pressure", "a vacuum actuator needs a negative (under-)pressure, Pa");
    }
    if (a.mode != ActuationMode::shrinkage) {
        a.chamber = m.get<int>("chamber");
        if (a.chamber != 1 && a.chamber != 2) throw m.error("chamber", "expected 1 or 2");
    }
    if (d.found("tipLoad")) {
        const Dictionary& t = d.subDict("tipLoad");
        TipLoad load;
        load.force = t.get<Eigen::Vector3d>("force");
        load.startTime = t.get<double>("startTime");
        load.rampTime = t.getPositive("rampTime");
        if (load.startTime < 0) throw t.error("startTime", "expected a time >= 0");
        a.tipLoad = load;
    }
    return a;
}

} // namespace

std::string toString(ActuationMode mode)
{
    for (const auto& entry : kActuationModes)
        if (entry.mode == mode) return std::string(entry.name);
    return "?";
}

CaseSettings readCaseSettings(const core::Case& theCase, const core::Messages& messages)
{
    CaseSettings s;
    s.messages = messages;
    const auto control = Dictionary::readFile(theCase.system("controlDict"));
    s.control = readControl(control, messages);
    control.allowUnread("startFrom");
    control.allowUnread("startTime");
    control.checkAllRead();
    s.controlDict = control;

    const auto materials = Dictionary::readFile(theCase.constant("materialProperties"));
    s.membrane = readMembrane(materials.subDict("membrane"), messages);
    const Dictionary& board = materials.subDict("endBoard");
    s.endBoard.density = board.getPositive("density");
    s.endBoard.thickness = board.getPositive("thickness");
    s.particleMaterials = readParticleMaterials(materials.subDict("particles"));
    materials.checkAllRead();

    const auto contact = Dictionary::readFile(theCase.constant("contactProperties"));
    auto particleContact = readContactSettings(contact, messages);
    s.contactSelection = particleContact.selection;
    s.contact = std::move(particleContact.model);
    contact.checkAllRead();

    const auto actuation = Dictionary::readFile(theCase.constant("actuationProperties"));
    s.actuation = readActuation(actuation, messages);
    actuation.checkAllRead();

    if (const auto objectFile = theCase.constant("objectProperties"); std::filesystem::exists(objectFile)) {
        const auto object = Dictionary::readFile(objectFile);
        const Eigen::Vector3d g(s.control.gravity.x, s.control.gravity.y, s.control.gravity.z);
        s.object = readObject(object, g, messages);
        object.checkAllRead();
    }
    return s;
}

} // namespace softgrain::coupling
