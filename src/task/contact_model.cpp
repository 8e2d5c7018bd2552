// Natural constraints of the contact models (Mason 1981, "Compliance and force control for
// computer controlled manipulators"; Bruyninckx–De Schutter 1996, table of contact
// situations). Each model blocks some twist components; the complementary wrench components are
// the ones the ideal (frictionless) contact cannot transmit.
#include "taskframe/task/contact_model.hpp"

namespace taskframe::task {

bool isPlaneContact(ContactType type) {
  return type == ContactType::kFaceOnPlane || type == ContactType::kPointOnPlane;
}

std::string_view contactName(ContactType type) {
  switch (type) {
    case ContactType::kNone:
      return "none";
    case ContactType::kFaceOnPlane:
      return "face-on-plane";
    case ContactType::kPointOnPlane:
      return "point-on-plane";
    case ContactType::kPegInHole:
      return "peg-in-hole";
    case ContactType::kRevoluteCrank:
      return "revolute-crank";
    case ContactType::kFree:
      return "free";
  }
  return "none";
}

std::optional<ContactType> parseContactType(std::string_view name) {
  for (ContactType t : {ContactType::kFaceOnPlane, ContactType::kPointOnPlane,
                        ContactType::kPegInHole, ContactType::kRevoluteCrank, ContactType::kFree}) {
    if (name == contactName(t)) return t;
  }
  return std::nullopt;
}

std::array<std::optional<Quantity>, kAxisCount> naturalConstraintsOf(const ContactModel& contact) {
  std::array<std::optional<Quantity>, kAxisCount> out{};
  // blocked[i]: the contact forbids twist component i (natural v/w = 0); otherwise it cannot
  // transmit wrench component i (natural f/m = 0), unless friction makes it able to.
  std::array<bool, kAxisCount> blocked{};
  bool frictional_plane = false;
  switch (contact.type) {
    case ContactType::kNone:
      return out;
    case ContactType::kFaceOnPlane:  // v_z = w_x = w_y = 0; f_x = f_y = m_z = 0
      blocked = {false, false, true, true, true, false};
      frictional_plane = contact.friction > 0;
      break;
    case ContactType::kPointOnPlane:  // v_z = 0; f_x = f_y = 0, m = 0
      blocked = {false, false, true, false, false, false};
      frictional_plane = contact.friction > 0;
      break;
    case ContactType::kPegInHole:  // v_x = v_y = w_x = w_y = 0; f_z = m_z = 0
      blocked = {true, true, false, true, true, false};
      break;
    case ContactType::kRevoluteCrank:  // only w_z free; m_z = 0
      blocked = {true, true, true, true, true, false};
      break;
    case ContactType::kFree:
      break;
  }
  for (int i = 0; i < kAxisCount; ++i) out[i] = blocked[i] ? Quantity::kTwist : Quantity::kWrench;
  if (frictional_plane) {
    // Friction transmits tangential force (and, for a face, a moment about the normal): the
    // contact no longer implies f_x = f_y = 0 (m_z = 0).
    out[0].reset();
    out[1].reset();
    if (contact.type == ContactType::kFaceOnPlane) out[5].reset();
  }
  return out;
}

}  // namespace taskframe::task
