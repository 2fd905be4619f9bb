#include "coupling/ParticleInputs.hpp"

#include <map>
#include <stdexcept>

#include "core/Suggest.hpp"

namespace softgrain::coupling {
namespace {

using core::Dictionary;

using core::namesOf;

// Coefficients each sub-model reads, from the sub-dictionary named after it.
const std::map<std::string, std::vector<std::string>>& modelCoefficients()
{
    static const std::map<std::string, std::vector<std::string>> keys{
        {"restitution", {"restitution"}},
        {"viscousReducedMass", {"normalDampingRate", "tangentialDampingRate"}},
        {"mindlin", {"friction"}},
        {"constantTorque", {"rollingFriction"}},
    };
    return keys;
}

} // namespace

dem::MaterialTable readParticleMaterials(const Dictionary& d)
{
    dem::MaterialTable table;
    for (const auto& name : d.keywords()) {
        if (!d.isDict(name)) throw d.error(name, "expected a particle material sub-dictionary { density ...; youngsModulus ...; poissonRatio ...; }");
        const Dictionary& m = d.subDict(name);
        table.push_back({name, m.getPositive("density"), m.getPositive("youngsModulus"), m.getInRange("poissonRatio", -1.0, 0.5, true, true)});
    }
    if (table.empty()) throw d.error("", "expected at least one particle material");
    return table;
}

ContactSettings readContactSettings(const Dictionary& d, const core::Messages& messages)
{
    dem::ModelCoefficients coefficients;
    const auto slot = [&](const char* keyword, const char* role, const std::vector<std::string>& names, const std::string& fallback) {
        const std::string name = d.getChoiceOrDefault(keyword, names, fallback);
        messages.info("Selecting %s %s\n", role, name.c_str());
        for (const auto& other : names)
            if (other != name) d.allowUnread(other);
        const auto known = modelCoefficients().find(name);
        if (known != modelCoefficients().end()) {
            const Dictionary& sub = d.subDict(name);
            for (const auto& key : known->second) {
                const double v = sub.get<double>(key);
                if (key == "restitution" && !(v > 0 && v <= 1)) throw sub.error(key, "expected a coefficient of restitution in (0, 1], found " + std::to_string(v));
                if (v < 0) throw sub.error(key, "expected a value >= 0");
                coefficients.set(key, v);
            }
        }
        return name;
    };
    ContactSettings s;
    s.selection.normal = slot("normalModel", "normal contact model", namesOf(dem::normalModels()), "hertz");
    s.selection.damping = slot("dampingModel", "contact damping model", namesOf(dem::dampingModels()), "restitution");
    s.selection.tangential = slot("tangentialModel", "tangential contact model", namesOf(dem::tangentialModels()), "mindlin");
    s.selection.rolling = slot("rollingModel", "rolling resistance model", namesOf(dem::rollingModels()), "none");
    try {
        s.model = dem::makeContactModel(s.selection, coefficients);
    } catch (const std::invalid_argument& e) {
        throw d.error("", e.what());   // a coefficient the model refuses, located at the file
    }
    return s;
}

} // namespace softgrain::coupling
