// `taskframe check` for `kind: hybrid` (issue 3): the constraint table (axis | natural |
// artificial | controlled as), S_f and S_v, the phases with their conditions, the path length
// and the nominal duration.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "taskframe/sim/hybrid_run.hpp"
#include "taskframe/task/describe.hpp"
#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"

namespace taskframe::app {
namespace {

using task::formatNumber;

std::string pad(const std::string& s, size_t width) {
  // Pads by code points so that "→" and "≥" count as one column.
  size_t cols = 0;
  for (unsigned char c : s) cols += (c & 0xC0) != 0x80;
  return cols >= width ? s + " " : s + std::string(width - cols, ' ');
}

std::string unit(task::Quantity q, task::Axis a) {
  if (q == task::Quantity::kTwist) return task::isLinear(a) ? "m/s" : "rad/s";
  return task::isLinear(a) ? "N" : "N·m";
}

std::string diag(const task::Matrix6d& m) {
  std::string out = "diag(";
  for (int i = 0; i < 6; ++i) out += (i ? ", " : "") + formatNumber(m(i, i));
  return out + ")";
}

void printMatrix(const std::string& label, const task::Matrix6d& m) {
  std::cout << label << "\n";
  for (int r = 0; r < 6; ++r) {
    std::cout << "  [";
    for (int c = 0; c < 6; ++c) {
      double v = m(r, c);
      if (std::abs(v) < 1e-12) v = 0;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%7.4f", c ? " " : "", v);
      std::cout << buf;
    }
    std::cout << " ]\n";
  }
}

std::string vector3(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << '[' << formatNumber(v.x()) << ", " << formatNumber(v.y()) << ", " << formatNumber(v.z())
     << ']';
  return os.str();
}

std::string originName(const task::TaskFrameSpec& f) {
  using O = task::TaskFrameSpec::Origin;
  switch (f.origin) {
    case O::kPayloadBaseCenter:
      return "payload-base-center";
    case O::kTool:
      return "tool";
    case O::kWorldPoint:
      return std::string("world point ") + vector3(f.origin_world);
  }
  return "?";
}

std::string axisSource(const task::TaskFrameSpec& f, int i) {
  using S = task::TaskFrameSpec::AxisSource;
  const Eigen::Vector3d v = f.R_world_task.col(i);
  const std::string vec = vector3(v);
  switch (f.axis_source[i]) {
    case S::kPlaneNormal:
      return std::string("plane-normal ") + vec;
    case S::kPathTangent:
      return std::string("path-tangent (at s = 0: ") + vec + ")";
    case S::kVector:
      return vec;
    case S::kDerived:
      return std::string("derived ") + vec;
  }
  return "?";
}

std::string pathType(task::Path::Type t) {
  switch (t) {
    case task::Path::Type::kLine:
      return "line";
    case task::Path::Type::kPolyline:
      return "polyline";
    case task::Path::Type::kCircle:
      return "circle";
    case task::Path::Type::kArc:
      return "arc";
    case task::Path::Type::kSpline:
      return "spline";
  }
  return "?";
}

void printConstraintTable(const task::HybridTask& t,
                          const std::array<task::ArtificialConstraint, task::kAxisCount>& art,
                          bool in_contact) {
  std::cout << "  " << pad("axis", 6) << "| " << pad("natural", 22) << "| " << pad("artificial", 36)
            << "| controlled\n";
  std::cout << "  " << std::string(6, '-') << "+-" << std::string(22, '-') << "+-"
            << std::string(36, '-') << "+-----------\n";
  for (int i = 0; i < task::kAxisCount; ++i) {
    const task::Axis a = task::axisAt(i);
    const auto& n = t.natural[i];
    std::string nat = std::string(task::quantityName(n.quantity, a)) + " = " +
                      formatNumber(n.value) + (n.from_contact ? " (contact)" : "");
    if (!in_contact) nat = "- (no contact)";
    const auto& r = art[i];
    const std::string arti = std::string(task::quantityName(r.quantity, a)) + " = " +
                             task::describe(r.reference) + " " + unit(r.quantity, a);
    std::cout << "  " << pad(std::string(task::axisName(a)), 6) << "| " << pad(nat, 22) << "| "
              << pad(arti, 36) << "| "
              << (r.quantity == task::Quantity::kWrench ? "force" : "motion") << "\n";
  }
}

}  // namespace

int checkHybrid(const yaml::Reader& reader) {
  const task::HybridTask t = task::readHybridTask(reader);
  // What `run` refuses before simulating, `check` refuses too.
  if (auto refusal = sim::planHybridStart(t).refusal) throw *refusal;
  std::cout << reader.path().string() << ": hybrid task '" << t.name << "', robot '" << t.robot.name
            << "' (" << t.robot.dof() << " joints): ok\n\n";

  const auto& f = t.task_frame;
  std::cout << "task frame: origin " << originName(f)
            << (f.moves_with_path ? ", moves with the path" : ", fixed in the world") << "\n";
  const char* names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) std::cout << "  " << names[i] << ": " << axisSource(f, i) << "\n";
  std::cout << "contact: "
            << (t.contact.type == task::ContactType::kNone
                    ? std::string("none (natural constraints written by hand)")
                    : std::string(task::contactName(t.contact.type)) + ", friction " +
                          formatNumber(t.contact.friction))
            << "\n\nconstraints (task frame):\n";
  printConstraintTable(t, t.artificial, true);

  std::cout << "\nselection (task frame, axes x y z rx ry rz; 1 = force-controlled):\n"
            << "  S_f = " << diag(t.selection.S_f) << "\n"
            << "  S_v = I - S_f = " << diag(t.selection.S_v) << "\n";
  const Eigen::Matrix3d R0 =
      f.moves_with_path && t.path ? f.rotationAt(t.path->at(0)) : f.R_world_task;
  if (!R0.isIdentity(1e-12)) {
    std::cout << "selection in world coordinates" << (f.moves_with_path ? " at s = 0" : "")
              << " (A S A^T, A = blockdiag(R_world_task, R_world_task)):\n";
    printMatrix("  S_f (world) =", t.selection.forceWorld(R0));
    printMatrix("  S_v (world) =", t.selection.motionWorld(R0));
  }

  if (t.path) {
    const task::Path& p = *t.path;
    const task::SpeedProfile& sp = t.path_speed;
    std::cout << "\npath: " << pathType(p.type()) << ", " << p.segments().size()
              << " segment(s), length " << formatNumber(p.length()) << " m, speed "
              << formatNumber(sp.speed()) << " m/s"
              << (sp.accel() > 0 ? ", accel " + formatNumber(sp.accel()) + " m/s²"
                                 : std::string(", speed step"));
    // Where a curve holds the speed under the cruise speed (ṡ² |κ| ≤ accel), say so.
    if (sp.curveSpeed() < sp.speed()) {
      std::cout << " (slowest curve " << formatNumber(sp.curveSpeed()) << " m/s: v² |κ| <= accel)";
    }
    std::cout << ", traversed in " << formatNumber(sp.duration()) << " s\n";
  }

  std::cout << "\nphases:\n";
  bool all_known = true;
  double known = 0;
  for (size_t k = 0; k < t.phases.size(); ++k) {
    const task::Phase& ph = t.phases[k];
    std::cout << "  " << k + 1 << ". " << pad(ph.name, 12)
              << pad(ph.in_contact ? "in contact" : "free space", 12) << "until "
              << pad(task::describe(ph.until), 26) << "nominal "
              << (ph.nominal_duration > 0 ? formatNumber(ph.nominal_duration) + " s"
                                          : std::string("(on measurement)"))
              << "   S_f = " << diag(ph.selection.S_f) << "\n";
    bool overrides = false;
    for (bool b : ph.overridden) overrides = overrides || b;
    if (overrides) {
      std::cout << "     sets:";
      for (int i = 0; i < task::kAxisCount; ++i) {
        if (!ph.overridden[i]) continue;
        const task::Axis a = task::axisAt(i);
        std::cout << " " << task::quantityName(ph.artificial[i].quantity, a) << " = "
                  << task::describe(ph.artificial[i].reference) << ";";
      }
      std::cout << "\n";
    }
    if (ph.nominal_duration > 0) {
      known += ph.nominal_duration;
    } else {
      all_known = false;
    }
  }
  std::cout << "  phases start from the measured state: references and integrators are "
               "initialized at each switch.\n";
  std::cout << "nominal duration: "
            << (all_known ? formatNumber(known) + " s"
                          : "at least " + formatNumber(known) +
                                " s plus the phases that end on a measurement")
            << " (sim duration " << formatNumber(t.settings.sim.duration) << " s, dt "
            << formatNumber(t.settings.sim.dt) << " s)\n";

  if (!t.expect.empty()) {
    std::cout << "\nexpect:\n";
    for (const task::Expectation& e : t.expect) {
      std::cout << "  " << pad(e.quantity, 12);
      if (e.rms) std::cout << "rms ≤ " << task::describe(*e.rms) << "  ";
      if (e.max) std::cout << "max ≤ " << task::describe(*e.max) << "  ";
      std::cout << "in " << (e.phase.empty() ? std::string("the whole run") : "phase " + e.phase);
      if (e.settle > 0) std::cout << " after " << formatNumber(e.settle) << " s";
      std::cout << "\n";
    }
  }
  return kExitOk;
}

}  // namespace taskframe::app
