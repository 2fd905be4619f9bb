#pragma once
// The object a gripper grasps, from constant/objectProperties (docs/formats.md, "objectProperties"):
//
//   shape       sphere;                 // box | cylinder | sphere, its size in the sub-dictionary
//   sphere      { radius 0.015; }       // cylinder { radius 0.01; length 0.06; }  box { size (a b c); }
//   density     1200;                   // kg/m^3; or mass (kg), one of the two
//   centre      (0 0 -0.14);            // m
//   orientation (0 0 0);                // rotation vector (axis times angle, rad); optional
//   motion      free;                   // free | prescribed
//   releaseTime 0.3;                    // s, motion free: held at rest until then; optional (0)
//   gravity     (0 0 -9.81);            // m/s^2, motion free: its weight from the release;
//                                       // optional (controlDict's gravity)
//   pull        { force (0 0 -2); startTime 0.35; rampTime 0.2; }   // N, motion free: a load
//                                       // ramped on the released object; optional
//   prescribed                          // motion prescribed: at rest until startTime, then the
//   {                                   // velocity, reached linearly over rampTime
//       velocity  (0 0 -0.01);          // m/s
//       startTime 0.3;                  // s, optional (0)
//       rampTime  0.01;                 // s, optional (0: at once)
//   }
//   contact
//   {
//       stiffness      1e10;            // Pa/m: contact pressure per unit penetration
//       friction       0.5;             // Coulomb, between the membrane and the object
//       dampingRatio   0.5;             // of a membrane node's contact oscillation
//       maxPenetration 0.001;           // m: a node deeper has passed through the surface
//   }
//
// Every name is checked (file, line, keyword, the valid choices), every size must be positive.
#include "core/Dictionary.hpp"
#include "core/Messages.hpp"
#include "fem/ObjectContact.hpp"
#include "fem/RigidObject.hpp"

namespace softgrain::coupling {

struct ObjectSettings {
    fem::RigidObject object;
    fem::ObjectContactLaw contact;
};

// gravity: controlDict's, the object's weight unless the file gives its own.
ObjectSettings readObject(const core::Dictionary& dict, const Eigen::Vector3d& gravity, const core::Messages& out);

} // namespace softgrain::coupling
