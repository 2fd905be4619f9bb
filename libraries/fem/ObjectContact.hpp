#pragma once
// Contact between the membrane and a rigid object (RigidObject): a penalty on each boundary node
// of the membrane that has entered the object, with Coulomb friction that sticks.
//
// Each boundary node i (mesh::boundaryFaces) carries a quarter of the reference area A_i of each
// boundary face it belongs to. Inside the object, by delta_i along the object's outward normal n
// at the nearest surface point, it is pushed out by
//     f_n = k A_i delta_i - c_i v_n,   never pulling (f_n >= 0),
// k the law's normal stiffness (a pressure per unit penetration), v_n the node's velocity along n
// relative to the object's surface (< 0 approaching) and c_i = 2 zeta sqrt(k A_i m_i).
// The tangential force is an elastic spring on the node's accumulated tangential slip s (turned
// with the tangent plane, as dem's Mindlin spring), f_t = -k A_i s, capped at mu f_n: below the cap
// the node sticks (no creep under a steady tangential load), at the cap it slides and the spring
// is shortened to the cap. The object receives minus the sum of the node forces and their
// moment about its centre, so that applied for the same step to both (ExplicitSolver's
// nextStepLoads, RigidObject::advance) the total momentum is unchanged.
//
// A node deeper than maxPenetration is taken for one that passed through the object's surface
// (at the speeds of a run a node moves far less than that in a step): apply throws, naming the
// node and the depth, rather than push it out of the far side.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fem/NodalVectors.hpp"
#include "fem/RigidObject.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::fem {

struct ObjectContactLaw {
    double normalStiffness = 0;   // Pa/m: contact pressure per unit penetration
    double friction = 0.5;        // Coulomb coefficient between the membrane and the object
    double dampingRatio = 0;      // of a node's contact oscillation, normal direction
    double maxPenetration = std::numeric_limits<double>::infinity();   // m: deeper is tunnelling
};

// One part of the membrane (a finger of a gripper) against the object.
struct PartContact {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();   // on the object, from this part
    std::size_t contacts = 0;                          // its nodes in contact
    double area = 0;                                   // their tributary area, m^2
    double normalForce = 0;                            // N
};

// What the object receives from the membrane in one evaluation, and how the contact stands.
struct ObjectLoad {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();    // on the object
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();   // on the object, about its centre
    std::size_t contacts = 0;                           // nodes in contact
    std::size_t sticking = 0;                           // of them, below the Coulomb cap
    double area = 0;                                    // their tributary area, m^2
    double normalForce = 0;                             // sum of the nodes' normal forces, N
    double largestPenetration = 0;                      // m
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();   // the object's centre it was evaluated at
    std::vector<PartContact> parts;                     // by part (ObjectContact's nodePart)
};

class ObjectContact {
public:
    // nodePart: for each mesh node the part (0, 1, ...: a gripper's finger) its contact is booked
    // to; empty: one part.
    ObjectContact(const mesh::HexMesh& mesh, std::span<const double> nodalMasses, const ObjectContactLaw& law, std::span<const int> nodePart = {});

    // The contact forces of the state (x_n, v_(n-1/2)) added to nodeForces, and their reaction on
    // the object. The tangential springs advance by dt times the relative tangential velocity.
    // Throws std::runtime_error on a node deeper than the law's maxPenetration.
    ObjectLoad apply(const RigidObject& object, const NodalVectors& x, const NodalVectors& v, double dt, NodalVectors& nodeForces);

    // The longest step at which the stiffest contact a node can make stays stable against the
    // node's own mass: min over boundary nodes of (2 / omega_i)(sqrt(1 + zeta^2) - zeta),
    // omega_i^2 = k A_i / m_i (the object heavier than a node).
    [[nodiscard]] double stepLimit() const;
    [[nodiscard]] std::size_t nodeCount() const { return node_.size(); }
    [[nodiscard]] const ObjectContactLaw& law() const { return law_; }
    [[nodiscard]] std::size_t partCount() const { return partCount_; }
    // Restart: the tangential springs, one per boundary node in nodeCount() order.
    [[nodiscard]] const std::vector<Eigen::Vector3d>& springs() const { return slip_; }
    void restoreSprings(std::vector<Eigen::Vector3d> springs);

private:
    ObjectContactLaw law_;
    std::vector<std::int32_t> node_;        // boundary nodes
    std::vector<double> area_, mass_;       // per boundary node
    std::vector<Eigen::Vector3d> slip_;     // per boundary node: the tangential spring (0: no contact)
    std::vector<int> part_;                 // per boundary node
    std::size_t partCount_ = 1;
};

} // namespace softgrain::fem
