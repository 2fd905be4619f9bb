#include "dem/ContactModel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace softgrain::dem {

RestitutionDamping RestitutionDamping::fromRestitution(double e)
{
    if (!(e > 0.0 && e <= 1.0))
        throw std::invalid_argument("coefficient of restitution must lie in (0, 1], got " + std::to_string(e));
    const double logE = std::log(e);
    return {e, logE / std::sqrt(logE * logE + std::numbers::pi * std::numbers::pi)};
}

namespace {

double nonNegative(const ModelCoefficients& c, std::string_view key)
{
    const double value = c.get(key);
    if (!(value >= 0.0))
        throw std::invalid_argument("contact coefficient '" + std::string(key) + "' must be >= 0, got " +
                                    std::to_string(value));
    return value;
}

template <class SubModel>
SubModel select(const std::vector<SubModelEntry<SubModel>>& table, const std::string& name, std::string_view slot,
                const ModelCoefficients& coefficients)
{
    for (const auto& entry : table)
        if (entry.name == name)
            return entry.make(coefficients);
    std::vector<std::string> names;
    for (const auto& entry : table)
        names.push_back(entry.name);
    std::sort(names.begin(), names.end());
    std::string valid;
    for (const auto& n : names)
        valid += (valid.empty() ? "" : " ") + n;
    throw std::invalid_argument("unknown " + std::string(slot) + " contact model '" + name + "'; valid names: " + valid);
}

} // namespace

std::vector<SubModelEntry<NormalModel>> normalModels()
{
    return {{"hertz", {}, [](const ModelCoefficients&) { return NormalModel{HertzNormal{}}; }}};
}

std::vector<SubModelEntry<DampingModel>> dampingModels()
{
    return {
        {"restitution", {"restitution"},
         [](const ModelCoefficients& c) { return DampingModel{RestitutionDamping::fromRestitution(c.get("restitution"))}; }},
        {"viscousReducedMass", {"normalDampingRate", "tangentialDampingRate"},
         [](const ModelCoefficients& c) {
             return DampingModel{ViscousReducedMassDamping{nonNegative(c, "normalDampingRate"),
                                                           nonNegative(c, "tangentialDampingRate")}};
         }},
    };
}

std::vector<SubModelEntry<TangentialModel>> tangentialModels()
{
    return {
        {"mindlin", {"friction"}, [](const ModelCoefficients& c) { return TangentialModel{MindlinTangential{nonNegative(c, "friction")}}; }},
        {"none", {}, [](const ModelCoefficients&) { return TangentialModel{NoTangential{}}; }},
    };
}

std::vector<SubModelEntry<RollingModel>> rollingModels()
{
    return {
        {"none", {}, [](const ModelCoefficients&) { return RollingModel{NoRolling{}}; }},
        {"constantTorque", {"rollingFriction"},
         [](const ModelCoefficients& c) { return RollingModel{ConstantTorqueRolling{nonNegative(c, "rollingFriction")}}; }},
    };
}

ContactModel makeContactModel(const ContactModelSelection& selection, const ModelCoefficients& coefficients)
{
    return {select(normalModels(), selection.normal, "normal", coefficients),
            select(dampingModels(), selection.damping, "damping", coefficients),
            select(tangentialModels(), selection.tangential, "tangential", coefficients),
            select(rollingModels(), selection.rolling, "rolling", coefficients)};
}

std::string describe(const ContactModelSelection& s)
{
    return "normal " + s.normal + ", damping " + s.damping + ", tangential " + s.tangential + ", rolling " + s.rolling;
}

} // namespace softgrain::dem
