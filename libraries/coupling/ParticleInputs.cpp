#include "coupling/ParticleInputs.hpp"

#include <stdexcept>

#include "core/Selection.hpp"

namespace softgrain::coupling {
using core::Dictionary;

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
    // Each slot's model by name, and the coefficients it declares from its sub-dictionary.
    const auto slot = [&](const char* keyword, const char* role, const auto& table, const std::string& fallback) {
        const auto& entry = core::selectByName(d, keyword, role, table, messages, fallback);
        if (!entry.coefficients.empty()) {
            const Dictionary& sub = d.subDict(entry.name);
            for (const auto& key : entry.coefficients) {
                const double v = sub.get<double>(key);
                if (key == "restitution" && !(v > 0 && v <= 1)) throw sub.error(key, "expected a coefficient of restitution in (0, 1], found " + std::to_string(v));
                if (v < 0) throw sub.error(key, "expected a value >= 0");
                coefficients.set(key, v);
            }
        }
        return entry.name;
    };
    ContactSettings s;
    s.selection.normal = slot("normalModel", "normal contact model", dem::normalModels(), "hertz");
    s.selection.damping = slot("dampingModel", "contact damping model", dem::dampingModels(), "restitution");
    s.selection.tangential = slot("tangentialModel", "tangential contact model", dem::tangentialModels(), "mindlin");
    s.selection.rolling = slot("rollingModel", "rolling resistance model", dem::rollingModels(), "none");
    try {
        s.model = dem::makeContactModel(s.selection, coefficients);
    } catch (const std::invalid_argument& e) {
        throw d.error("", e.what());   // a coefficient the model refuses, located at the file
    }
    return s;
}

} // namespace softgrain::coupling
