#pragma once
/// @file Contact models and the natural constraints they impose in the task frame (Mason 1981;
/// Bruyninckx–De Schutter 1996; De Luca, Robotics 2, "Hybrid force/velocity control").
/// Conventions: the task frame's z axis is the contact normal (plane-normal) or the joint axis
/// (peg, crank); wrenches are what the payload applies to the environment.

#include <array>
#include <optional>
#include <string_view>

#include "taskframe/task/axes.hpp"

namespace taskframe::task {

enum class ContactType {
  kNone,           ///< no contact model written: natural constraints come from the file only
  kFaceOnPlane,    ///< a flat face in full contact with a plane, normal z: v_z = w_x = w_y = 0
  kPointOnPlane,   ///< a point (sphere tip) on a plane, normal z: v_z = 0
  kPegInHole,      ///< cylindrical pair, axis z: v_x = v_y = w_x = w_y = 0
  kRevoluteCrank,  ///< a handle on a crank: revolute pair about z of the task frame, origin on
                   ///< the crank axis: v_x = v_y = v_z = w_x = w_y = 0
  kFree,           ///< no contact: every wrench component is 0, every twist is free
};

/// Name in files: "face-on-plane", "point-on-plane", "peg-in-hole", "revolute-crank", "free".
std::string_view contactName(ContactType type);
std::optional<ContactType> parseContactType(std::string_view name);
/// A contact with a plane whose normal is the task frame's z (face-on-plane, point-on-plane): it
/// can only push, f_z ≤ 0.
bool isPlaneContact(ContactType type);

struct ContactModel {
  ContactType type = ContactType::kNone;
  double friction = 0;  ///< Coulomb coefficient; only 0 yields f_x = f_y = 0 (m_z = 0) naturally
};

/// The natural constraint of each axis implied by a contact model: the quantity that is
/// constrained to zero (a blocked twist component, or a wrench component the contact cannot
/// transmit). With friction > 0 on a plane contact, the tangential forces and m_z are not
/// naturally zero: those axes are reported as nullopt ("the contact implies nothing"), and the file
/// must say which quantity it treats as natural. kNone gives all nullopt.
std::array<std::optional<Quantity>, kAxisCount> naturalConstraintsOf(const ContactModel& contact);

}  // namespace taskframe::task
