#include "core/Selection.hpp"
#include "core/Suggest.hpp"
#include "PackingRequest.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace softgrain::packing {

std::string shortNumber(double value)
{
    std::ostringstream text;
    text.precision(4);
    text << value;
    return text.str();
}

double DiameterDistribution::meanVolume() const
{
    // E[pi d^3 / 6] for d uniform in [a, b]: pi/6 (b^4 - a^4) / (4 (b - a)).
    const double a = smallest, b = largest;
    if (b - a < 1e-15 * b)
        return std::numbers::pi / 6.0 * a * a * a;
    return std::numbers::pi / 6.0 * (b * b * b * b - a * a * a * a) / (4.0 * (b - a));
}

namespace {

bool isSameAs(const core::Entry& count)
{
    return !count.isDict() && !count.value.empty() && count.value.front().kind == core::Token::Kind::Word &&
           count.value.front().text == "sameAs";
}

ChamberRequest readChamber(const core::Dictionary& d, const std::string& name, const dem::MaterialTable& materials)
{
    ChamberRequest c;
    c.name = name;
    c.chamberId = std::stoi(name.substr(std::string("chamber").size()));
    std::vector<std::string> materialNames;
    for (const auto& m : materials)
        materialNames.push_back(m.name);
    const std::string material = d.getChoiceOrDefault("material", materialNames, materialNames.front());
    for (std::size_t m = 0; m < materials.size(); ++m)
        if (materials[m].name == material)
            c.material = static_cast<int>(m);

    const bool single = d.found("diameter"), distribution = d.found("diameterDistribution");
    if (single == distribution)
        throw d.error("diameter", "give exactly one of 'diameter' or 'diameterDistribution { type uniform; min; max; }'");
    if (single) {
        c.diameter.smallest = c.diameter.largest = d.getPositive("diameter");
    } else {
        const auto& dist = d.subDict("diameterDistribution");
        static const std::vector<std::string> types{"uniform"};
        (void)dist.getChoice("type", types);
        c.diameter.smallest = dist.getPositive("min");
        c.diameter.largest = dist.getPositive("max");
        if (c.diameter.largest < c.diameter.smallest)
            throw dist.error("max", "expected max >= min");
    }

    const bool byCount = d.found("count"), byFraction = d.found("solidFraction");
    if (!byCount && !byFraction) {
        // Neither given: a misspelt one is the likely cause, so point at it.
        const std::vector<std::string> wanted{"count", "solidFraction"};
        for (const auto& keyword : d.keywords())
            if (const auto near = core::nearestName(keyword, wanted); near && keyword != *near)
                throw d.error(keyword, "unknown keyword; did you mean '" + *near + "'? Give exactly one of 'count' or 'solidFraction'");
    }
    if (byCount == byFraction)
        throw d.error("count", "give exactly one of 'count' or 'solidFraction'");
    if (byCount && isSameAs(d.entry("count"))) {
        const auto& tokens = d.entry("count").value;
        if (tokens.size() != 2 || tokens[1].kind != core::Token::Kind::Word)
            throw d.error("count", name + ": expected 'count sameAs chamber<N>;' (the chamber whose count this one takes)");
        c.countSameAs = tokens[1].text;
        if (*c.countSameAs == name)
            throw d.error("count", "'" + name + "' cannot take its count from itself");
    } else if (byCount) {
        const int n = d.get<int>("count");
        if (n <= 0)
            throw d.error("count", "expected a positive particle count");
        c.count = static_cast<std::size_t>(n);
    } else {
        const double phi = d.getInRange("solidFraction", 0.0, 1.0, true, false);
        if (phi > randomClosePacking)
            throw d.error("solidFraction", "a solid fraction of " + shortNumber(phi) +
                                               " is above random close packing (" + shortNumber(randomClosePacking) +
                                               "): no random packing of spheres reaches it");
        c.solidFraction = phi;
    }
    const int seed = d.getOrDefault<int>("seed", 1);
    if (seed < 0)
        throw d.error("seed", "expected a seed >= 0");
    c.seed = static_cast<std::uint64_t>(seed);
    return c;
}

} // namespace

PackingRequest readPackingRequest(const core::Dictionary& dict, const dem::MaterialTable& materials)
{
    PackingRequest r;
    for (const auto& keyword : dict.keywords()) {
        if (keyword.rfind("chamber", 0) != 0)
            continue;
        const std::string number = keyword.substr(std::string("chamber").size());
        if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos || !dict.isDict(keyword))
            throw dict.error(keyword, "expected a sub-dictionary named chamber<N> (chamber1, chamber2, ...)");
        r.chambers.push_back(readChamber(dict.subDict(keyword), keyword, materials));
    }
    if (r.chambers.empty())
        throw dict.error("chamber1", "expected at least one chamber<N> sub-dictionary");
    // A count taken from another chamber: that chamber must exist and have a count of its own
    // (by number or by solid fraction), so that no chain or cycle needs resolving.
    for (const auto& c : r.chambers) {
        if (!c.countSameAs)
            continue;
        const auto& chamberDict = dict.subDict(c.name);
        const auto other = std::find_if(r.chambers.begin(), r.chambers.end(),
                                        [&](const ChamberRequest& o) { return o.name == *c.countSameAs; });
        if (other == r.chambers.end()) {
            std::vector<std::string> others;
            for (const auto& o : r.chambers)
                if (o.name != c.name)
                    others.push_back(o.name);
            throw chamberDict.error("count", c.name + " takes its count 'sameAs " + *c.countSameAs + "': no such chamber in this dictionary; valid: " +
                                                 (others.empty() ? "(none: there is no other chamber)" : core::joinSorted(others)));
        }
        if (other->countSameAs)
            throw chamberDict.error("count", c.name + " takes its count 'sameAs " + *c.countSameAs + "', but " + *c.countSameAs +
                                                 " takes its own from " + *other->countSameAs +
                                                 "; name a chamber with a count or solidFraction of its own");
    }

    const auto& s = dict.subDict("settling");
    struct SettlingModeEntry {
        std::string_view name;
        SettlingMode mode;
    };
    static constexpr SettlingModeEntry kSettlingModes[] = {{"compression", SettlingMode::compression}, {"gravity", SettlingMode::gravity}};
    r.settling.mode = core::selectByName(s, "mode", "settling", kSettlingModes, core::Messages::standard()).mode;
    if (r.settling.mode == SettlingMode::gravity) {
        const Eigen::Vector3d g = s.get<Eigen::Vector3d>("gravity");
        r.settling.gravity = {g.x(), g.y(), g.z()};
    } else {
        r.settling.gravity = {};
        s.allowUnread("gravity"); // kept for a switch back to mode gravity; compression has none
    }
    r.settling.insertionSolidFraction =
        s.getInRange("insertionSolidFraction", 0.0, 0.35, true, false);
    r.settling.growthTime = s.getPositive("growthTime");
    r.settling.kineticEnergyPerParticle = s.getPositive("kineticEnergyPerParticle");
    r.settling.maxTime = s.getPositive("maxTime");
    r.settling.timeStepFraction = s.getInRange("timeStepFraction", 0.0, 0.5, true, false);
    if (s.found("maxOverlap"))
        r.settling.maxOverlap = s.getInRange("maxOverlap", 0.0, 0.5, true, false);
    if (r.settling.maxTime <= r.settling.growthTime)
        throw s.error("maxTime", "expected maxTime > growthTime");
    return r;
}

} // namespace softgrain::packing
