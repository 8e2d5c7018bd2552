// readHybridTask: YAML → validated HybridTask (docs/design.md "Task files", issue 3). Every rule of
// the task frame formalism that can be checked before anything moves is checked here, each
// with an error at the node that breaks it.
#include "taskframe/task/hybrid_task_reader.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "base_support.hpp"
#include "coupling_reader.hpp"
#include "fault_reader.hpp"
#include "hybrid_settings_reader.hpp"
#include "number_text.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::task {
namespace {

using yaml::Reader;

std::string vecStr(const Eigen::Vector3d& v) {
  return "[" + str(v.x()) + ", " + str(v.y()) + ", " + str(v.z()) + "]";
}

std::string name(AxisQuantity q) { return std::string(quantityName(q.quantity, q.axis)); }
std::string name(Quantity q, int i) { return std::string(quantityName(q, axisAt(i))); }
std::string axis(int i) { return std::string(axisName(axisAt(i))); }

/// The text as written (a scalar), or a short tag for maps and lists, for messages.
std::string written(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsMap() && n.size() == 1) return "{" + n.begin()->first.Scalar() + ": …}";
  return n.IsSequence() ? "[…]" : "{…}";
}

// --- contact
// --------------------------------------------------------------------------------------
ContactModel readContact(const Reader& r, const YAML::Node& node, const SceneSettings& scene,
                         bool scene_friction_written) {
  r.expectKeys(node, "contact", {"type", "friction"});
  ContactModel c;
  const YAML::Node type = r.require(node, "type", "contact");
  const std::string t =
      r.choice(type, "contact type",
               {"face-on-plane", "point-on-plane", "peg-in-hole", "revolute-crank", "free"});
  c.type = *parseContactType(t);
  c.friction = scene.plane.friction;
  if (auto f = r.optional(node, "friction")) {
    c.friction = r.nonNegative(*f, "contact friction");
    if (isPlaneContact(c.type) && scene_friction_written && c.friction != scene.plane.friction) {
      r.fail(*f, "contact friction " + str(c.friction) + " differs from scene.plane.friction " +
                     str(scene.plane.friction));
    }
  }
  return c;
}

// --- path
// -----------------------------------------------------------------------------------------
std::vector<Eigen::Vector2d> readPoints(const Reader& r, const YAML::Node& node, size_t min_count) {
  const auto pts = r.points(node, "path points", 2);
  if (pts.size() < min_count) {
    r.fail(node, "path points must have at least " + std::to_string(min_count) + " points, not " +
                     std::to_string(pts.size()));
  }
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < pts.size(); ++i) {
    out.emplace_back(pts[i](0), pts[i](1));
    if (i > 0 && (out[i] - out[i - 1]).norm() < 1e-9) {
      r.fail(node[i], "path points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                          " coincide: the path would have a zero-length segment");
    }
  }
  return out;
}

Path readPath(const Reader& r, const YAML::Node& node, SpeedProfile& speed) {
  if (!node.IsMap()) r.fail(node, "path must be a map");
  const YAML::Node type_node = r.require(node, "type", "path");
  const std::string type =
      r.choice(type_node, "path type", {"line", "polyline", "circle", "arc", "spline"});
  std::vector<std::string> keys = {"type", "speed", "accel"};
  if (type == "line" || type == "polyline" || type == "spline") keys.push_back("points");
  if (type == "polyline") keys.push_back("blend");
  if (type == "circle" || type == "arc") {
    for (const char* k : {"center", "radius", "start"}) keys.push_back(k);
  }
  if (type == "circle") keys.push_back("direction");
  if (type == "arc") keys.push_back("sweep");
  r.expectKeys(node, "path (type " + type + ")", keys);

  Path path;
  try {
    if (type == "line") {
      const YAML::Node pts = r.require(node, "points", "path");
      const auto p = readPoints(r, pts, 2);
      if (p.size() != 2)
        r.fail(pts, "a line path has exactly 2 points, not " + std::to_string(p.size()));
      path = Path::line(p[0], p[1]);
    } else if (type == "polyline") {
      const YAML::Node pts = r.require(node, "points", "path");
      const auto p = readPoints(r, pts, 2);
      double blend = 0;
      if (auto b = r.optional(node, "blend")) blend = r.nonNegative(*b, "path blend");
      try {
        path = Path::polyline(p, blend);
      } catch (const std::invalid_argument& e) {
        r.fail(r.optional(node, "blend") ? *r.optional(node, "blend") : pts,
               std::string("path: ") + e.what());
      }
    } else if (type == "spline") {
      path = Path::spline(readPoints(r, r.require(node, "points", "path"), 2));
    } else {
      const Eigen::VectorXd c = r.vector(r.require(node, "center", "path"), "path center", 2);
      const double radius = r.positive(r.require(node, "radius", "path"), "path radius");
      double start = 0;
      if (auto s = r.optional(node, "start")) start = r.number(*s, "path start angle");
      double sweep = 2 * std::numbers::pi;
      if (type == "circle") {
        if (auto d = r.optional(node, "direction")) {
          if (r.choice(*d, "path direction", {"ccw", "cw"}) == "cw") sweep = -sweep;
        }
      } else {
        const YAML::Node sw = r.require(node, "sweep", "path");
        sweep = r.number(sw, "path sweep");
        if (sweep == 0) r.fail(sw, "path sweep must not be zero: the path would have zero length");
        if (std::abs(sweep) > 2 * std::numbers::pi + 1e-12) {
          r.fail(sw, "path sweep " + str(sweep) + " rad is more than a full turn (2π)");
        }
      }
      path = Path::arc({c(0), c(1)}, radius, start, sweep);
    }
  } catch (const std::invalid_argument& e) {
    r.fail(node, std::string("path: ") + e.what());
  }
  const double v = r.positive(r.require(node, "speed", "path"), "path speed");
  double a = 0;
  if (auto n = r.optional(node, "accel")) a = r.positive(*n, "path accel");
  speed = SpeedProfile(v, a, path);
  return path;
}

// --- task frame
// -------------------------------------------------------------------------------------
struct WrittenAxis {
  TaskFrameSpec::AxisSource source = TaskFrameSpec::AxisSource::kDerived;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  YAML::Node node;
};

WrittenAxis readAxis(const Reader& r, const YAML::Node& node, const std::string& which,
                     const Eigen::Vector3d& plane_normal) {
  using S = TaskFrameSpec::AxisSource;
  WrittenAxis a;
  a.node = node;
  if (node.IsSequence()) {
    a.source = S::kVector;
    a.v = r.vector3(node, "task_frame " + which);
    if (std::abs(a.v.norm() - 1) > 1e-6) {
      r.fail(node, "task_frame " + which + " " + vecStr(a.v) + " is not a unit vector (norm " +
                       str(a.v.norm()) + "): the task frame must be orthonormal");
    }
    return a;
  }
  const std::string s = r.choice(node, "task_frame " + which,
                                 {"plane-normal", "path-tangent", "world-x", "world-y", "world-z",
                                  "-world-x", "-world-y", "-world-z"});
  if (s == "plane-normal") {
    a.source = S::kPlaneNormal;
    a.v = plane_normal;
  } else if (s == "path-tangent") {
    a.source = S::kPathTangent;
  } else {
    a.source = S::kVector;
    const bool neg = s[0] == '-';
    const char c = s.back();
    a.v = Eigen::Vector3d::Unit(c - 'x') * (neg ? -1.0 : 1.0);
  }
  return a;
}

TaskFrameSpec readTaskFrame(const Reader& r, const YAML::Node& node,
                            const std::optional<Path>& path, const ContactModel& contact,
                            const Eigen::Isometry3d& T_world_plane) {
  using S = TaskFrameSpec::AxisSource;
  r.expectKeys(node, "task_frame", {"origin", "x", "y", "z", "rpy"});
  TaskFrameSpec f;
  f.T_world_plane = T_world_plane;
  const Eigen::Vector3d n = T_world_plane.linear().col(2);
  const YAML::Node origin = r.require(node, "origin", "task_frame");
  if (origin.IsSequence()) {
    f.origin = TaskFrameSpec::Origin::kWorldPoint;
    f.origin_world = r.vector3(origin, "task_frame origin");
  } else {
    f.origin = r.choice(origin, "task_frame origin", {"payload-base-center", "tool"}) == "tool"
                   ? TaskFrameSpec::Origin::kTool
                   : TaskFrameSpec::Origin::kPayloadBaseCenter;
  }
  const char* names[] = {"x", "y", "z"};
  std::array<WrittenAxis, 3> ax;
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    if (auto n = r.optional(node, names[i])) {
      ax[i] = readAxis(r, *n, names[i], f.T_world_plane.linear().col(2));
      ++count;
    }
  }
  if (auto rpy = r.optional(node, "rpy")) {
    if (count > 0) {
      r.fail(r.keyNode(node, "rpy"), "task_frame gives both rpy and axes: use one of them");
    }
    f.R_world_task = yaml::rotationFromRpy(r.vector3(*rpy, "task_frame rpy"));
    for (int i = 0; i < 3; ++i) {
      f.axis_source[i] = S::kVector;
      f.axis_world[i] = f.R_world_task.col(i);
    }
  } else {
    if (count < 2) {
      r.fail(node, std::string("task_frame needs two of its axes x, y, z (the third completes a "
                               "right-handed frame) or rpy; it gives ") +
                       (count == 0 ? "none" : "only one"));
    }
    for (int i = 0; i < 3; ++i) {
      if (ax[i].source != S::kPathTangent) continue;
      if (i != 0) r.fail(ax[i].node, "path-tangent can only be the task frame's x axis");
      if (!path) r.fail(ax[i].node, "task_frame x: path-tangent needs a path: section");
      if (ax[2].source == S::kDerived || !(ax[2].v - n).isZero(1e-9) ||
          ax[1].source != S::kDerived) {
        r.fail(ax[i].node,
               "with x: path-tangent give z: plane-normal and leave y out (y = z × x): the frame "
               "turns about the plane normal");
      }
      f.moves_with_path = true;
      const Eigen::Vector2d t0 = path->at(0).tangent;
      ax[0].v = T_world_plane.linear().col(0) * t0.x() + T_world_plane.linear().col(1) * t0.y();
    }
    // Orthogonality of the written pairs, handedness when all three are written.
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        if (ax[i].source == S::kDerived || ax[j].source == S::kDerived) continue;
        const double d = ax[i].v.dot(ax[j].v);
        if (std::abs(d) > 1e-6) {
          r.fail(ax[j].node, std::string("task_frame ") + names[i] + " and " + names[j] +
                                 " are not orthogonal (" + names[i] + "·" + names[j] + " = " +
                                 str(d) + "): the task frame must be orthonormal");
        }
      }
    }
    if (count == 3) {
      if (ax[0].v.cross(ax[1].v).dot(ax[2].v) < 0) {
        r.fail(ax[2].node,
               "task_frame x, y, z are left-handed (x × y = −z): the task frame must "
               "be right-handed");
      }
    } else {
      const int k = ax[0].source == S::kDerived ? 0 : ax[1].source == S::kDerived ? 1 : 2;
      const int i = (k + 1) % 3, j = (k + 2) % 3;  // e_k = e_i × e_j, cyclically
      ax[k].v = ax[i].v.cross(ax[j].v);
    }
    for (int i = 0; i < 3; ++i) {
      f.axis_source[i] = ax[i].source;
      f.axis_world[i] = ax[i].v;
      f.R_world_task.col(i) = ax[i].v;
    }
  }
  if (isPlaneContact(contact.type) && !(f.R_world_task.col(2) - n).isZero(1e-9)) {
    r.fail(node, "contact '" + std::string(contactName(contact.type)) +
                     "' needs the task frame's z axis on the plane normal (z: plane-normal); "
                     "this frame has z = " +
                     vecStr(f.R_world_task.col(2)));
  }
  return f;
}

// --- references
// -------------------------------------------------------------------------------------
TimeFunction readTimeFunction(const Reader& r, const YAML::Node& node, AxisQuantity q,
                              bool has_path);

Reference readReference(const Reader& r, const YAML::Node& node, AxisQuantity q, bool has_path) {
  Reference ref;
  if (node.IsMap() && node.size() == 1 && node.begin()->first.Scalar() == "piecewise") {
    const YAML::Node list = node.begin()->second;
    if (!list.IsSequence() || list.size() == 0) {
      r.fail(list, "piecewise reference of " + name(q) +
                       " must be a non-empty list of "
                       "{at: t, value: …}");
    }
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node piece = list[i];
      r.expectKeys(piece, "piecewise reference piece", {"at", "value"});
      const YAML::Node at = r.require(piece, "at", "piecewise reference piece");
      const double t = r.nonNegative(at, "piece time");
      if (i == 0 && t != 0) r.fail(at, "the first piece of a piecewise reference starts at 0");
      if (i > 0 && t <= ref.piece_start.back()) {
        r.fail(at, "piecewise reference times must increase (" + str(t) + " after " +
                       str(ref.piece_start.back()) + ")");
      }
      ref.piece_start.push_back(t);
      ref.pieces.push_back(
          readTimeFunction(r, r.require(piece, "value", "piecewise reference piece"), q, has_path));
    }
    return ref;
  }
  ref.pieces.push_back(readTimeFunction(r, node, q, has_path));
  ref.piece_start.push_back(0);
  return ref;
}

TimeFunction readTimeFunction(const Reader& r, const YAML::Node& node, AxisQuantity q,
                              bool has_path) {
  using T = TimeFunction::Type;
  const std::string qn = name(q);
  TimeFunction f;
  if (node.IsScalar() && node.Scalar() == "path-speed") {
    if (q.quantity != Quantity::kTwist || q.axis != Axis::kX) {
      r.fail(node,
             "path-speed is the speed along the path (m/s), the reference of v_x (the task "
             "frame's x is the path tangent), not of " +
                 qn);
    }
    if (!has_path) r.fail(node, "path-speed needs a path: section");
    f.type = T::kPathSpeed;
    return f;
  }
  if (node.IsScalar()) {
    f.type = T::kConstant;
    f.value = r.number(node, "reference of " + qn);
    return f;
  }
  if (!node.IsMap() || node.size() != 1) {
    r.fail(node, "reference of " + qn +
                     " must be a number, path-speed, or one of {ramp: …}, "
                     "{trapezoid: …}, {sinusoid: …}, {piecewise: […]}");
  }
  const std::string kind = node.begin()->first.Scalar();
  const YAML::Node body = node.begin()->second;
  auto start = [&] {
    auto s = r.optional(body, "start");
    return s ? r.nonNegative(*s, kind + " start") : 0.0;
  };
  if (kind == "ramp") {
    r.expectKeys(body, "ramp reference", {"from", "to", "duration", "start"});
    f.type = T::kRamp;
    f.from = r.number(r.require(body, "from", "ramp reference"), "ramp from");
    f.to = r.number(r.require(body, "to", "ramp reference"), "ramp to");
    f.duration = r.positive(r.require(body, "duration", "ramp reference"), "ramp duration");
    f.start = start();
  } else if (kind == "trapezoid") {
    r.expectKeys(body, "trapezoid reference", {"to", "accel", "start", "duration"});
    f.type = T::kTrapezoid;
    f.to = r.number(r.require(body, "to", "trapezoid reference"), "trapezoid to");
    f.accel = r.positive(r.require(body, "accel", "trapezoid reference"), "trapezoid accel");
    f.start = start();
    if (auto d = r.optional(body, "duration")) {
      f.duration = r.positive(*d, "trapezoid duration");
      const double needed = 2 * std::abs(f.to) / f.accel;
      if (f.duration < needed) {
        r.fail(*d, "trapezoid duration " + str(f.duration) + " s is too short to reach " +
                       str(f.to) + " and come back with accel " + str(f.accel) + " (needs " +
                       str(needed) + " s)");
      }
    }
  } else if (kind == "sinusoid") {
    r.expectKeys(body, "sinusoid reference",
                 {"offset", "amplitude", "frequency", "phase", "start"});
    f.type = T::kSinusoid;
    f.amplitude =
        r.number(r.require(body, "amplitude", "sinusoid reference"), "sinusoid amplitude");
    f.frequency =
        r.positive(r.require(body, "frequency", "sinusoid reference"), "sinusoid frequency");
    if (auto v = r.optional(body, "offset")) f.offset = r.number(*v, "sinusoid offset");
    if (auto v = r.optional(body, "phase")) f.phase = r.number(*v, "sinusoid phase");
    f.start = start();
  } else if (kind == "piecewise") {
    r.fail(node.begin()->first, "a piece of a piecewise reference cannot itself be piecewise");
  } else {
    r.fail(node.begin()->first, "unknown reference type '" + kind +
                                    "' (expected ramp, trapezoid, sinusoid or piecewise)");
  }
  return f;
}

// --- constraints
// ------------------------------------------------------------------------------------
AxisQuantity readQuantityKey(const Reader& r, const YAML::Node& key, const std::string& where) {
  const std::string k = key.Scalar();
  auto q = parseAxisQuantity(k);
  if (!q) {
    r.fail(key, "unknown quantity '" + k + "' in " + where +
                    " (expected v_x v_y v_z w_x w_y w_z or f_x f_y f_z m_x m_y m_z)");
  }
  return *q;
}

std::array<NaturalConstraint, kAxisCount> readNatural(const Reader& r,
                                                      const YAML::Node& constraints,
                                                      const ContactModel& contact) {
  const auto implied = naturalConstraintsOf(contact);
  std::array<std::optional<NaturalConstraint>, kAxisCount> out;
  for (int i = 0; i < kAxisCount; ++i) {
    if (implied[i]) out[i] = NaturalConstraint{*implied[i], 0.0, true};
  }
  const std::string cname(contactName(contact.type));
  std::optional<YAML::Node> natural = r.optional(constraints, "natural");
  if (natural) {
    if (!natural->IsMap()) r.fail(*natural, "constraints.natural must be a map");
    std::array<std::string, kAxisCount> seen;
    for (const auto& entry : *natural) {
      const AxisQuantity q = readQuantityKey(r, entry.first, "constraints.natural");
      const int i = index(q.axis);
      const std::string qn = name(q);
      if (!seen[i].empty()) {
        if (seen[i] == qn) r.fail(entry.first, "duplicate key '" + qn + "' in constraints.natural");
        r.fail(entry.first, "axis " + axis(i) + " has two natural constraints (" + seen[i] +
                                " and " + qn + "): each axis has exactly one");
      }
      seen[i] = qn;
      const double v = r.number(entry.second, "natural constraint " + qn);
      if (implied[i]) {
        const std::string implied_name = name(*implied[i], i);
        if (*implied[i] != q.quantity) {
          r.fail(entry.first, "axis " + axis(i) + ": natural constraint '" + qn + ": " +
                                  written(entry.second) + "' contradicts contact '" + cname +
                                  "', which implies " + implied_name + " = 0");
        }
        if (v != 0) {
          r.fail(entry.second, "axis " + axis(i) + ": natural constraint '" + qn + ": " +
                                   written(entry.second) + "' contradicts contact '" + cname +
                                   "', which implies " + qn + " = 0");
        }
      } else if (contact.type != ContactType::kNone && v != 0) {
        r.fail(entry.second, "natural constraint '" + qn + ": " + written(entry.second) +
                                 "': a natural constraint holds a quantity at 0");
      }
      out[i] = NaturalConstraint{q.quantity, v, implied[i].has_value()};
    }
  }
  std::array<NaturalConstraint, kAxisCount> result;
  for (int i = 0; i < kAxisCount; ++i) {
    if (!out[i]) {
      std::string why = contact.type == ContactType::kNone
                            ? " or give a contact model (contact: {type: …})"
                            : " (contact '" + cname + "' with friction " + str(contact.friction) +
                                  " implies none on this axis)";
      r.fail(natural ? *natural : constraints,
             "axis " + axis(i) + " has no natural constraint: write " + name(Quantity::kTwist, i) +
                 " or " + name(Quantity::kWrench, i) + " under constraints.natural" + why);
    }
    result[i] = *out[i];
  }
  return result;
}

struct ArtificialContext {
  std::string where;  ///< "constraints.artificial" or "phase 'slide'"
  bool in_contact = true;
  bool plane_contact = false;
  bool has_path = false;
  double horizon = 0;  ///< s, for range checks of references
  double path_speed_max = 0;
  /// m, radius of the flat face on the plane (face-on-plane: the payload's base); 0: no check.
  double support_radius = 0;
};

/// The moment references must stay inside the base's support (base_support.hpp).
void checkMomentsSupported(const Reader& r, const YAML::Node& at,
                           const std::array<ArtificialConstraint, kAxisCount>& a,
                           const ArtificialContext& ctx) {
  if (ctx.support_radius <= 0 || !ctx.in_contact) return;
  const std::optional<SupportExcess> e = momentSupportExcess(a, ctx.support_radius, ctx.horizon);
  if (!e) return;
  std::ostringstream o;
  o << std::setprecision(4) << "in " << ctx.where
    << " the moment references reach |m| = " << e->moment << " N·m at t = " << e->t
    << " s, more than the base can hold with f_z = " << e->normal_force
    << " N (|m| ≤ r |f_z| = " << e->limit << " N·m for the base radius r = " << ctx.support_radius
    << " m): the payload would tip";
  r.fail(at, o.str());
}

/// Reads one artificial map. `base` (for phases) supplies the axes the map does not write.
std::array<ArtificialConstraint, kAxisCount> readArtificial(
    const Reader& r, const YAML::Node& map,
    const std::array<NaturalConstraint, kAxisCount>& natural, const ArtificialContext& ctx,
    const std::array<ArtificialConstraint, kAxisCount>* base,
    std::array<bool, kAxisCount>& written_axes) {
  if (!map.IsMap()) r.fail(map, ctx.where + " artificial constraints must be a map");
  std::array<ArtificialConstraint, kAxisCount> out{};
  std::array<std::string, kAxisCount> seen;
  written_axes = {};
  for (const auto& entry : map) {
    const AxisQuantity q = readQuantityKey(r, entry.first, ctx.where + " artificial constraints");
    const int i = index(q.axis);
    const std::string qn = name(q);
    if (!seen[i].empty()) {
      if (seen[i] == qn) r.fail(entry.first, "duplicate key '" + qn + "' in " + ctx.where);
      r.fail(entry.first, "axis " + axis(i) + " has two artificial constraints (" + seen[i] +
                              " and " + qn + "): each axis has exactly one");
    }
    seen[i] = qn;
    if (ctx.in_contact && natural[i].quantity == q.quantity) {
      const std::string other = name(complement(q.quantity), i);
      const std::string nat = qn + " = " + str(natural[i].value);
      // Is the written reference the same constant as the natural value (redundant) or not?
      bool same_value = entry.second.IsScalar() && entry.second.Scalar() != "path-speed";
      if (same_value) {
        try {
          same_value = entry.second.as<double>() == natural[i].value;
        } catch (const YAML::Exception&) {
          same_value = false;
        }
      }
      if (same_value) {
        r.fail(entry.first, "both constraints of axis " + axis(i) + " are on " + qn + " (natural " +
                                nat + ", artificial " + qn + ": " + written(entry.second) +
                                "): the artificial constraint must be on " + other);
      }
      const std::string what =
          q.quantity == Quantity::kWrench ? "force reference" : "motion reference";
      r.fail(entry.first, what + " '" + qn + ": " + written(entry.second) +
                              "' contradicts the natural constraint " + nat + " of axis " +
                              axis(i) + ": the artificial constraint of axis " + axis(i) +
                              " must be on " + other);
    }
    if (!ctx.in_contact && q.quantity == Quantity::kWrench) {
      r.fail(entry.first, "force reference '" + qn + ": " + written(entry.second) + "' in " +
                              ctx.where +
                              ", which has no contact (in_contact: false): a phase "
                              "in free space gives motion references only (" +
                              name(Quantity::kTwist, i) + ")");
    }
    ArtificialConstraint a;
    a.quantity = q.quantity;
    a.reference = readReference(r, entry.second, q, ctx.has_path);
    a.mark = r.mark(entry.second);
    if (ctx.in_contact && ctx.plane_contact && q.quantity == Quantity::kWrench &&
        q.axis == Axis::kZ) {
      double lo = 0, hi = 0;
      a.reference.range(ctx.horizon, 0, ctx.path_speed_max, lo, hi);
      if (hi > 0) {
        r.fail(entry.second, "f_z reference '" + written(entry.second) + "' reaches " + str(hi) +
                                 " N > 0, which would pull on the plane: a plane contact can "
                                 "only push (f_z ≤ 0; f_z < 0 presses along −z onto the plane)");
      }
    }
    out[i] = std::move(a);
    written_axes[i] = true;
  }
  for (int i = 0; i < kAxisCount; ++i) {
    if (written_axes[i]) continue;
    if (!base) {
      const Quantity want = complement(natural[i].quantity);
      r.fail(map, "axis " + axis(i) + " has no artificial constraint in " + ctx.where + ": write " +
                      name(want, i) + " (its natural constraint is " +
                      name(natural[i].quantity, i) + " = " + str(natural[i].value) + ")");
    }
    out[i] = (*base)[i];
    if (!ctx.in_contact && out[i].quantity == Quantity::kWrench) {
      r.fail(map, ctx.where + " has no contact (in_contact: false), but axis " + axis(i) +
                      " keeps the task's force reference " + name(Quantity::kWrench, i) +
                      ": write a motion reference " + name(Quantity::kTwist, i) + " for it");
    }
  }
  checkMomentsSupported(r, map, out, ctx);
  return out;
}

// --- phases
// -----------------------------------------------------------------------------------------
Condition readCondition(const Reader& r, const YAML::Node& node, bool has_path) {
  Condition c;
  if (!node.IsMap() || node.size() != 1) {
    r.fail(node,
           "a completion condition is a map with one key: time, path, any, all, or a "
           "quantity (v_x … m_z); combine several with any: or all:");
  }
  const YAML::Node key = node.begin()->first;
  const YAML::Node value = node.begin()->second;
  const std::string k = key.Scalar();
  if (k == "time") {
    c.type = Condition::Type::kTime;
    c.threshold = r.positive(value, "until time");
  } else if (k == "path") {
    r.choice(value, "until path", {"end"});
    if (!has_path) r.fail(key, "until {path: end} needs a path: section");
    c.type = Condition::Type::kPathEnd;
  } else if (k == "any" || k == "all") {
    c.type = k == "any" ? Condition::Type::kAny : Condition::Type::kAll;
    if (!value.IsSequence() || value.size() == 0) {
      r.fail(value, "until " + k + " must be a non-empty list of conditions");
    }
    for (const auto& child : value) c.children.push_back(readCondition(r, child, has_path));
  } else if (auto q = parseAxisQuantity(k)) {
    c.quantity = *q;
    if (!value.IsMap() || value.size() != 1) {
      r.fail(value, "until " + k + " must be {below: x} or {above: x}");
    }
    const std::string cmp = value.begin()->first.Scalar();
    if (cmp != "below" && cmp != "above") {
      r.fail(value.begin()->first,
             "unknown comparison '" + cmp + "' in until " + k + " (expected below or above)");
    }
    c.type = cmp == "below" ? Condition::Type::kBelow : Condition::Type::kAbove;
    c.threshold = r.number(value.begin()->second, "until " + k + " " + cmp);
  } else {
    r.fail(key, "unknown completion condition '" + k +
                    "' (expected time, path, any, all, or a quantity v_x … m_z)");
  }
  return c;
}

double nominalDuration(const Condition& c, double path_duration) {
  switch (c.type) {
    case Condition::Type::kTime:
      return c.threshold;
    case Condition::Type::kPathEnd:
      return path_duration;
    case Condition::Type::kAny: {
      double best = 0;
      for (const auto& k : c.children) {
        const double d = nominalDuration(k, path_duration);
        if (d > 0 && (best == 0 || d < best)) best = d;
      }
      return best;
    }
    case Condition::Type::kAll: {
      double worst = 0;
      for (const auto& k : c.children) {
        const double d = nominalDuration(k, path_duration);
        if (d == 0) return 0;
        worst = std::max(worst, d);
      }
      return worst;
    }
    default:
      return 0;
  }
}

bool usesPathEnd(const Condition& c) {
  if (c.type == Condition::Type::kPathEnd) return true;
  for (const auto& k : c.children) {
    if (usesPathEnd(k)) return true;
  }
  return false;
}

void finishPhase(Phase& p, double path_duration) {
  p.selection = selectionOf(p.artificial);
  p.follows_path = usesPathEnd(p.until);
  for (const auto& a : p.artificial) p.follows_path = p.follows_path || a.reference.isPathSpeed();
  p.nominal_duration = nominalDuration(p.until, path_duration);
}

std::vector<Phase> readPhases(const Reader& r, const YAML::Node& node, const HybridTask& task,
                              ArtificialContext ctx) {
  if (!node.IsSequence() || node.size() == 0) r.fail(node, "phases must be a non-empty list");
  std::vector<Phase> phases;
  std::set<std::string> names;
  for (const auto& pn : node) {
    r.expectKeys(pn, "a phase", {"name", "in_contact", "artificial", "until"});
    Phase p;
    const YAML::Node name_node = r.require(pn, "name", "a phase");
    p.name = r.string(name_node, "phase name");
    if (!names.insert(p.name).second) r.fail(name_node, "duplicate phase name '" + p.name + "'");
    if (auto c = r.optional(pn, "in_contact")) p.in_contact = r.boolean(*c, "in_contact");
    ctx.where = "phase '" + p.name + "'";
    ctx.in_contact = p.in_contact;
    if (auto a = r.optional(pn, "artificial")) {
      p.artificial = readArtificial(r, *a, task.natural, ctx, &task.artificial, p.overridden);
    } else {
      p.artificial = task.artificial;
      if (!p.in_contact) {
        for (int i = 0; i < kAxisCount; ++i) {
          if (p.artificial[i].quantity == Quantity::kWrench) {
            r.fail(pn, ctx.where + " has no contact (in_contact: false), but axis " + axis(i) +
                           " keeps the task's force reference " + name(Quantity::kWrench, i) +
                           ": give the phase motion references (artificial: {" +
                           name(Quantity::kTwist, i) + ": …})");
          }
        }
      }
    }
    auto until = r.optional(pn, "until");
    if (!until) {
      r.fail(name_node, "phase '" + p.name +
                            "' has no completion condition (until: {time: …}, "
                            "{path: end}, {f_z: {below: …}}, any/all)");
    }
    p.until = readCondition(r, *until, task.path.has_value());
    finishPhase(p, task.path_speed.duration());
    phases.push_back(std::move(p));
  }
  return phases;
}

// --- expectations
// -----------------------------------------------------------------------------------
/// `rms:` or `max:` of an expectation: a number (> 0), or `{relative, at_least}` — a fraction of
/// the largest |reference| (> 0), never under `at_least` (≥ 0, default 0). Only the axis
/// quantities have a reference.
ErrorBound readBound(const Reader& r, const YAML::Node& node, const std::string& q,
                     const char* which, bool has_reference) {
  const std::string what = "expect " + q + " " + which;
  ErrorBound b;
  if (!node.IsMap()) {
    b.at_least = r.positive(node, what);
    return b;
  }
  r.expectKeys(node, what, {"relative", "at_least"});
  const YAML::Node rel = r.require(node, "relative", what);
  if (!has_reference) {
    r.fail(rel, what + ": " + q +
                    " has no reference, so a bound relative to it means nothing (give a number)");
  }
  b.relative = r.positive(rel, what + " relative");
  if (auto v = r.optional(node, "at_least")) b.at_least = r.nonNegative(*v, what + " at_least");
  return b;
}

std::vector<Expectation> readExpect(const Reader& r, const YAML::Node& node,
                                    const std::vector<Phase>& phases) {
  if (!node.IsMap()) r.fail(node, "expect must be a map of quantity: {rms, max, phase, settle}");
  std::vector<Expectation> out;
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string q = entry.first.Scalar();
    bool known = parseAxisQuantity(q).has_value();
    std::string list;
    for (const char* k : kExpectableQuantities) {
      known = known || q == k;
      list += std::string(", ") + k;
    }
    if (!known) {
      r.fail(entry.first, "expectation on unknown quantity '" + q +
                              "' (expected v_x … w_z, f_x … m_z" + list + ")");
    }
    if (!seen.insert(q).second) r.fail(entry.first, "duplicate key '" + q + "' in expect");
    const YAML::Node body = entry.second;
    r.expectKeys(body, "expect " + q, {"rms", "max", "phase", "settle"});
    Expectation e;
    e.quantity = q;
    const bool has_reference = parseAxisQuantity(q).has_value();
    if (auto v = r.optional(body, "rms")) e.rms = readBound(r, *v, q, "rms", has_reference);
    if (auto v = r.optional(body, "max")) e.max = readBound(r, *v, q, "max", has_reference);
    if (!e.rms && !e.max) r.fail(body, "expectation on " + q + " needs rms or max");
    if (auto v = r.optional(body, "settle"))
      e.settle = r.nonNegative(*v, "expect " + q + " settle");
    if (auto v = r.optional(body, "phase")) {
      e.phase = r.string(*v, "expect " + q + " phase");
      std::string names;
      bool found = false;
      for (const auto& p : phases) {
        found = found || p.name == e.phase;
        names += (names.empty() ? "" : ", ") + p.name;
      }
      if (!found) {
        r.fail(*v, "expectation on " + q + " names unknown phase '" + e.phase +
                       "' (phases: " + names + ")");
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

/// The node of `scene.<part>` (the file has it when the settings do).
YAML::Node scenePart(const Reader& r, const YAML::Node& root, const char* part) {
  return r.require(r.require(root, "scene", "the task"), part, "scene");
}

/// The scene must hold what the contact model needs, and the task frame must sit where that
/// model's natural constraints hold (Mason 1981: they are stated in a frame at the contact).
void checkContactScene(const Reader& r, const YAML::Node& root, const HybridTask& task) {
  const SceneSettings& scene = task.settings.scene;
  const ContactType type = task.contact.type;
  const std::string cname(contactName(type));
  const YAML::Node contact_node = r.optional(root, "contact") ? *r.optional(root, "contact") : root;
  const YAML::Node frame_node = r.require(root, "task_frame", "the task");
  const Eigen::Vector3d z_task = task.task_frame.R_world_task.col(2);
  // A face needs a cylinder's base, a point contact a sphere's (the formalism's point contact
  // transmits no moment about it: only a sphere's stays a point as the payload turns).
  const bool sphere = scene.payload.shape == SceneSettings::Payload::Shape::kSphere;
  if (sphere != (type == ContactType::kPointOnPlane) && type != ContactType::kNone &&
      type != ContactType::kFree) {
    const YAML::Node payload =
        r.optional(root, "scene") && r.optional(*r.optional(root, "scene"), "payload")
            ? scenePart(r, root, "payload")
            : contact_node;
    r.fail(payload, sphere ? "a sphere payload makes a point contact; contact is '" + cname + "'"
                           : "contact '" + cname +
                                 "' needs a sphere payload (scene.payload.shape: sphere): a "
                                 "cylinder's base would touch with its face or its rim");
  }
  if (scene.hole && type != ContactType::kPegInHole)
    r.fail(scenePart(r, root, "hole"),
           "scene.hole is the peg-in-hole scene; contact is '" + cname + "'");
  if (scene.crank && type != ContactType::kRevoluteCrank)
    r.fail(scenePart(r, root, "crank"),
           "scene.crank is the revolute-crank scene; contact is '" + cname + "'");
  if (type == ContactType::kPegInHole) {
    if (!scene.hole) r.fail(contact_node, "contact 'peg-in-hole' needs a scene.hole");
    const SceneSettings::Hole& h = *scene.hole;
    const YAML::Node hole = scenePart(r, root, "hole");
    if (h.radius < scene.payload.radius)
      r.fail(hole, "hole radius " + str(h.radius) + " m is below the peg's (payload radius " +
                       str(scene.payload.radius) + " m)");
    // A fitted pair (no clearance) holds the peg on the axis from the start: nothing to catch.
    const bool fitted = h.fits(scene.payload.radius);
    if (fitted && h.misalignment.norm() > 0)
      r.fail(hole,
             "a hole of the peg's radius is a fitted pair: the peg starts on its axis, so "
             "its misalignment must be [0, 0]");
    if (fitted && h.chamfer > 0)
      r.fail(hole,
             "a hole of the peg's radius is a fitted pair: the peg is on its axis from the "
             "start, so a chamfer would catch nothing (chamfer must be 0)");
    // The tip's rim lands on the chamfer (radii radius .. radius + chamfer) or inside the hole.
    const double reach = h.radius + h.chamfer - scene.payload.radius;
    if (!fitted && h.misalignment.norm() >= reach) {
      std::ostringstream m;
      m << "the peg's misalignment " << h.misalignment.norm()
        << " m misses the mouth: its tip lands beside the chamfer unless the misalignment is "
           "below hole radius + chamfer - peg radius = "
        << reach << " m";
      r.fail(hole, m.str());
    }
    if (task.path) r.fail(*r.optional(root, "path"), "a peg-in-hole task has no path");
    if (task.task_frame.moves_with_path || std::abs(z_task.dot(h.axis)) < 1 - 1e-9)
      r.fail(frame_node, "contact 'peg-in-hole': the task frame's z must be the hole axis");
  }
  if (type == ContactType::kRevoluteCrank) {
    if (!scene.crank) r.fail(contact_node, "contact 'revolute-crank' needs a scene.crank");
    const SceneSettings::Crank& c = *scene.crank;
    if (task.path) r.fail(*r.optional(root, "path"), "a revolute-crank task has no path");
    const bool on_axle = task.task_frame.origin == TaskFrameSpec::Origin::kWorldPoint &&
                         (task.task_frame.origin_world - c.center).cross(c.axis).norm() < 1e-9;
    if (!on_axle || std::abs(z_task.dot(c.axis)) < 1 - 1e-9)
      r.fail(frame_node,
             "contact 'revolute-crank': the task frame's origin must be a point of the axle and "
             "its z the crank axis (a revolute pair blocks v and w_x, w_y there)");
  }
}

/// The arm's joints against what the hybrid laws take: 6, or 7 with the decoupled torque law
/// (redundancy resolved in the task's null space); `controller.posture` only for a redundant arm.
void checkJointCount(const Reader& r, const YAML::Node& root, const HybridTask& task) {
  const int dof = task.robot.dof();
  const std::string has = "; this robot has " + std::to_string(dof) + " joints";
  if (dof < kMinHybridJoints || dof > kMaxHybridJoints) {
    r.fail(r.require(root, "robot", "the task"),
           "a hybrid task needs an arm of " + std::to_string(kMinHybridJoints) + " to " +
               std::to_string(kMaxHybridJoints) + " joints (the task frame has six axes)" + has);
  }
  const ControllerSettings& c = task.settings.controller;
  const auto controller = r.optional(root, "controller");
  if (dof > 6 && c.interface == ControllerSettings::Interface::kVelocity) {
    r.fail(r.require(*controller, "interface", "controller"),
           "controller interface velocity takes a 6-joint arm only" + has);
  }
  if (dof > 6 && c.law != ControllerSettings::Law::kDecoupled) {
    r.fail(r.require(*controller, "law", "controller"),
           "a redundant arm needs controller law decoupled (the null-space posture task)" + has);
  }
  if (dof == 6 && controller) {
    if (auto p = r.optional(*controller, "posture"))
      r.fail(*p, "controller.posture is the null-space task of a redundant arm" + has);
  }
}

/// Whether the file writes `controller.force.<key>`.
bool writesForceGain(const Reader& r, const YAML::Node& root, const char* key) {
  if (auto controller = r.optional(root, "controller"))
    if (auto force = r.optional(*controller, "force")) return r.optional(*force, key).has_value();
  return false;
}

/// The decoupled torque law's force gains on a plane contact derived from the loop where the
/// file gives none (docs/hybrid-control.md, "Default gains"): the damping K_vf on the rotations,
/// no proportional term on a face's moments, and K_I on the normal force of a rigid plane.
void deriveForceGains(const Reader& r, const YAML::Node& root, HybridTask& task) {
  ControllerSettings& c = task.settings.controller;
  if (!c.decoupledTorque() || !isPlaneContact(task.contact.type)) return;
  const double period = task.settings.sim.dt;  // the torque interface runs every physics step
  if (!writesForceGain(r, root, "kd"))
    c.force_kd.tail<3>().setConstant(forceRotationDamping(period));
  if (!writesForceGain(r, root, "kp") && task.contact.type == ContactType::kFaceOnPlane)
    c.force_kp.segment<2>(3).setZero();
  if (task.settings.scene.plane.stiffness || writesForceGain(r, root, "ki")) return;
  if (!(c.force_kp[2] >= 0 && c.force_kp[2] < 1)) return;  // the law needs K_P < 1 (ibid.)
  c.force_ki[2] = rigidContactForceIntegral(c.force_kp[2], c.force_filter_hz, period);
}

}  // namespace

HybridTask readHybridTask(const Reader& r) {
  const YAML::Node root = r.root();
  std::vector<std::string> keys = {"kind",    "name",     "robot",       "task_frame",
                                   "contact", "path",     "constraints", "phases",
                                   "expect",  "coupling", "faults"};
  for (const char* s : kHybridSettingsSections) keys.emplace_back(s);
  r.expectKeys(root, "a hybrid task", keys);
  const YAML::Node kind = r.require(root, "kind", "the task");
  if (r.string(kind, "kind") != "hybrid")
    r.fail(kind, "not a hybrid task (kind: " + kind.Scalar() + ")");

  HybridTask task;
  task.name = r.string(r.require(root, "name", "the task"), "name");
  auto robot = model::readRobotEntry(r, r.require(root, "robot", "the task"));
  task.robot_path = robot.file;
  task.robot = std::move(robot.model);
  task.settings = readHybridSettings(r, root);
  Eigen::VectorXd& friction = task.settings.scene.joint_friction;
  if (friction.size() == 1) {
    friction = Eigen::VectorXd::Constant(task.robot.dof(), friction[0]);
  } else if (friction.size() > 0 && friction.size() != task.robot.dof()) {
    r.fail(r.require(r.require(root, "scene", "the task"), "joint_friction", "scene"),
           "joint_friction has " + std::to_string(friction.size()) + " entries; the robot has " +
               std::to_string(task.robot.dof()) + " joints");
  }

  checkJointCount(r, root, task);
  Eigen::VectorXd& mass_scale = task.settings.controller.model_link_mass_scale;
  if (mass_scale.size() == 1) {
    mass_scale = Eigen::VectorXd::Constant(task.robot.dof(), mass_scale[0]);
  } else if (mass_scale.size() > 0 && mass_scale.size() != task.robot.dof()) {
    const YAML::Node model =
        r.require(r.require(root, "controller", "the task"), "model", "controller");
    r.fail(r.require(model, "link_mass_scale", "controller.model"),
           "link_mass_scale has " + std::to_string(mass_scale.size()) + " entries; the robot has " +
               std::to_string(task.robot.dof()) + " joints");
  }

  bool scene_friction_written = false;
  if (auto scene = r.optional(root, "scene")) {
    if (auto plane = r.optional(*scene, "plane")) {
      scene_friction_written = r.optional(*plane, "friction").has_value();
    }
  }
  if (auto c = r.optional(root, "contact")) {
    task.contact = readContact(r, *c, task.settings.scene, scene_friction_written);
  }
  task.path_mark = r.mark(root);
  if (auto p = r.optional(root, "path")) {
    task.path = readPath(r, *p, task.path_speed);
    task.path_mark = r.mark(*p);
  }
  task.task_frame = readTaskFrame(r, r.require(root, "task_frame", "the task"), task.path,
                                  task.contact, task.settings.scene.plane.pose());

  checkContactScene(r, root, task);
  deriveForceGains(r, root, task);

  const YAML::Node constraints = r.require(root, "constraints", "the task");
  r.expectKeys(constraints, "constraints", {"natural", "artificial"});
  task.natural = readNatural(r, constraints, task.contact);

  ArtificialContext ctx;
  ctx.where = "constraints.artificial";
  ctx.in_contact = true;
  ctx.plane_contact = isPlaneContact(task.contact.type);
  ctx.has_path = task.path.has_value();
  ctx.horizon = task.settings.sim.duration;
  if (task.contact.type == ContactType::kFaceOnPlane)
    ctx.support_radius = task.settings.scene.payload.radius;
  ctx.path_speed_max = task.path_speed.speed();
  std::array<bool, kAxisCount> written{};
  task.artificial = readArtificial(r, r.require(constraints, "artificial", "constraints"),
                                   task.natural, ctx, nullptr, written);
  task.selection = selectionOf(task.artificial);

  if (auto phases = r.optional(root, "phases")) {
    task.phases = readPhases(r, *phases, task, ctx);
  } else {
    Phase p;
    p.name = "main";
    p.artificial = task.artificial;
    if (task.path) {
      p.until.type = Condition::Type::kPathEnd;
    } else {
      p.until.type = Condition::Type::kTime;
      p.until.threshold = task.settings.sim.duration;
    }
    finishPhase(p, task.path_speed.duration());
    task.phases.push_back(std::move(p));
  }
  for (const Phase& p : task.phases) {
    if (!p.follows_path || task.task_frame.moves_with_path) continue;
    r.fail(constraints, "phase '" + p.name +
                            "' follows the path (path-speed or {path: end}), which needs the task "
                            "frame's x on the path tangent (task_frame x: path-tangent)");
  }
  task.nominal_duration = 0;
  for (const Phase& p : task.phases) {
    if (p.nominal_duration <= 0) {
      task.nominal_duration = 0;
      break;
    }
    task.nominal_duration += p.nominal_duration;
  }
  if (task.nominal_duration > task.settings.sim.duration * (1 + 1e-9)) {
    const YAML::Node at = r.optional(root, "sim") ? *r.optional(root, "sim") : root;
    r.fail(at, "sim duration " + str(task.settings.sim.duration) +
                   " s is shorter than the phases' nominal duration " + str(task.nominal_duration) +
                   " s");
  }
  if (auto e = r.optional(root, "expect")) task.expect = readExpect(r, *e, task.phases);
  if (auto c = r.optional(root, "coupling")) task.coupling = readCouplingRequest(r, *c, task);
  task.faults = readFaults(r, root);
  return task;
}

HybridTask readHybridTask(const std::filesystem::path& file) {
  return readHybridTask(Reader::load(file));
}

}  // namespace taskframe::task
