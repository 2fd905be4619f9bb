#pragma once
// Contact law as four sub-models chosen by name (LAMMPS GRANULAR style): normal elasticity,
// damping, tangential friction and rolling resistance. Each sub-model is a plain value type
// with its coefficients; ContactModel holds one of each in a std::variant, and the force
// loops dispatch once per sweep (std::visit outside the loop), so the per-contact kernel is
// fully inlined. The names valid for each slot come from the tables below.
#include "dem/ModelCoefficients.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace softgrain::dem {

// Normal: Hertz, F_n = 4/3 E* sqrt(R*) delta^(3/2) (model.md).
struct HertzNormal {};

// Damping calibrated from a coefficient of restitution, as LIGGGHTS and EDEM do:
// beta = ln e / sqrt(ln^2 e + pi^2), gamma = -2 sqrt(5/6) beta sqrt(S m*), with S = S_n = 2 E* a
// in the normal direction and S = S_t = 8 G* a in the tangential one (a = sqrt(R* delta)).
struct RestitutionDamping {
    double restitution = 1.0;
    double beta = 0.0;

    static RestitutionDamping fromRestitution(double e);
    [[nodiscard]] double coefficient(double stiffness, double reducedMass) const
    {
        // beta <= 0, so the coefficient is >= 0.
        return -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(stiffness * reducedMass);
    }
    [[nodiscard]] double normalCoefficient(double normalStiffness, double reducedMass) const
    {
        return coefficient(normalStiffness, reducedMass);
    }
    // gamma grows as sqrt(S), and S_t / S_n = 4 G* / E* at every overlap, so gamma_t is gamma_n
    // times sqrt(4 G* / E*) (PairElasticity::tangentialStiffnessRatioRoot): one square root per
    // contact fewer than gamma_t from S_t.
    [[nodiscard]] double tangentialCoefficient(double normalCoefficient, double stiffnessRatioRoot, double) const
    {
        return normalCoefficient * stiffnessRatioRoot;
    }
};

// The paper's form (Chen et al. 2024, Eqs. 17-18): viscous forces proportional to the reduced
// mass and the relative velocity, F_d = -c m* v, with rates c_n and c_t in 1/s.
struct ViscousReducedMassDamping {
    double normalRate = 0.0;
    double tangentialRate = 0.0;

    [[nodiscard]] double normalCoefficient(double, double reducedMass) const { return normalRate * reducedMass; }
    [[nodiscard]] double tangentialCoefficient(double, double, double reducedMass) const
    {
        return tangentialRate * reducedMass;
    }
};

// Mindlin: spring on the accumulated tangential displacement, S_t = 8 G* sqrt(R* delta),
// Coulomb cap |F_t| <= f |F_n|.
struct MindlinTangential {
    double friction = 0.0;
};

// Frictionless contact: no tangential force.
struct NoTangential {};

struct NoRolling {};

// Constant directional torque: |M_r| = mu_r R* |F_n|, opposing the relative rotation.
struct ConstantTorqueRolling {
    double rollingFriction = 0.0;
};

using NormalModel = std::variant<HertzNormal>;
using DampingModel = std::variant<RestitutionDamping, ViscousReducedMassDamping>;
using TangentialModel = std::variant<MindlinTangential, NoTangential>;
using RollingModel = std::variant<NoRolling, ConstantTorqueRolling>;

struct ContactModel {
    NormalModel normal;
    DampingModel damping;
    TangentialModel tangential;
    RollingModel rolling;
};

// Which sub-model fills each slot, by name. The defaults are LIGGGHTS' hertz + tangential history.
struct ContactModelSelection {
    std::string normal = "hertz";
    std::string damping = "restitution";
    std::string tangential = "mindlin";
    std::string rolling = "none";
};

// One entry of a registration table: a name, the coefficients its model reads (from the
// sub-dictionary named after it, in a case) and the factory that builds it from them (missing
// coefficients throw, naming the key).
template <class SubModel>
struct SubModelEntry {
    std::string name;
    std::vector<std::string> coefficients;
    std::function<SubModel(const ModelCoefficients&)> make;
};

[[nodiscard]] std::vector<SubModelEntry<NormalModel>> normalModels();
[[nodiscard]] std::vector<SubModelEntry<DampingModel>> dampingModels();
[[nodiscard]] std::vector<SubModelEntry<TangentialModel>> tangentialModels();
[[nodiscard]] std::vector<SubModelEntry<RollingModel>> rollingModels();

// Builds each slot by name; an unknown name throws std::invalid_argument with the sorted valid
// names. The coefficients used are those the selected entries declare.
[[nodiscard]] ContactModel makeContactModel(const ContactModelSelection& selection,
                                            const ModelCoefficients& coefficients);

// A readable one-line description, e.g. for "Selecting contact model ..." log lines.
[[nodiscard]] std::string describe(const ContactModelSelection& selection);

} // namespace softgrain::dem
