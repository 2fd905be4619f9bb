#include "ContactSettings.hpp"

#include <iostream>
#include <map>

namespace softgrain::packing {

dem::MaterialTable readParticleMaterials(const core::Dictionary& d)
{
    dem::MaterialTable table;
    for (const auto& name : d.keywords()) {
        if (!d.isDict(name))
            throw d.error(name, "expected a particle material sub-dictionary { density; youngsModulus; poissonRatio; }");
        const auto& m = d.subDict(name);
        table.push_back({name, m.getPositive("density"), m.getPositive("youngsModulus"),
                         m.getInRange("poissonRatio", -1.0, 0.5, true, true)});
    }
    if (table.empty())
        throw d.error("", "expected at least one particle material");
    return table;
}

namespace {

template <class Table>
std::vector<std::string> namesOf(const Table& table)
{
    std::vector<std::string> names;
    for (const auto& entry : table)
        names.push_back(entry.name);
    return names;
}

// The coefficients each sub-model reads from the sub-dictionary of its name.
const std::map<std::string, std::vector<std::string>>& coefficientKeys()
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

ContactSettings readContactSettings(const core::Dictionary& d)
{
    dem::ModelCoefficients coefficients;
    const auto slot = [&](const char* keyword, const char* role, const std::vector<std::string>& names,
                          const std::string& fallback) {
        const std::string name = d.getChoiceOrDefault(keyword, names, fallback);
        std::cout << "Selecting " << role << ' ' << name << '\n';
        for (const auto& other : names)
            if (other != name)
                d.allowUnread(other);
        if (const auto known = coefficientKeys().find(name); known != coefficientKeys().end()) {
            const auto& sub = d.subDict(name);
            for (const auto& key : known->second)
                coefficients.set(key, sub.get<double>(key));
        }
        return name;
    };
    ContactSettings s;
    s.selection.normal = slot("normalModel", "normal contact model", namesOf(dem::normalModels()), "hertz");
    s.selection.damping = slot("dampingModel", "contact damping model", namesOf(dem::dampingModels()), "restitution");
    s.selection.tangential =
        slot("tangentialModel", "tangential contact model", namesOf(dem::tangentialModels()), "mindlin");
    s.selection.rolling = slot("rollingModel", "rolling resistance model", namesOf(dem::rollingModels()), "none");
    try {
        s.model = dem::makeContactModel(s.selection, coefficients);
    } catch (const std::invalid_argument& e) {
        throw d.error("", e.what()); // a coefficient out of range, located at the file
    }
    return s;
}

} // namespace softgrain::packing
