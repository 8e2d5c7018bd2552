// `taskframe run` for `kind: hybrid` (issue 4): the cylinder slid along a path on a frictionless
// plane under the hybrid controller in Bullet. Prints the constraint table with what the physics
// did, writes DIR/log.csv and DIR/summary.json (contract keys of issue 4).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "taskframe/sim/hybrid_coupling.hpp"
#include "taskframe/sim/hybrid_evaluation.hpp"
#include "taskframe/sim/hybrid_run.hpp"
#include "taskframe/sim/replay_recorder.hpp"
#include "taskframe/task/hybrid_task.hpp"
#include "taskframe/task/hybrid_task_reader.hpp"

namespace taskframe::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* unitOf(const std::string& q) {
  if (q[0] == 'v') return "m/s";
  if (q[0] == 'w') return "rad/s";
  if (q[0] == 'f') return "N";
  return "N·m";
}

std::string referenceText(const task::ArtificialConstraint& a) {
  if (a.reference.isPathSpeed()) return "path-speed";
  if (a.reference.pieces.size() == 1 &&
      a.reference.pieces[0].type == task::TimeFunction::Type::kConstant) {
    std::ostringstream o;
    o << a.reference.pieces[0].value;
    return o.str();
  }
  return "f(t)";
}

Json statJson(const sim::AxisStat& s, bool with_reference) {
  Json j = Json::object();
  if (with_reference) j["reference"] = s.reference;
  j["rms_error"] = s.rms_error;
  j["max_error"] = s.max_error;
  return j;
}

Json couplingJson(const task::HybridTask& task, const sim::CouplingMatrix& m) {
  Json j = Json::object();
  j["phase"] = task.coupling->phase;
  j["step_time"] = m.step_time;
  j["observe"] = task.coupling->observe;
  j["solver_iterations"] = task.settings.scene.solver_iterations;
  Json quantities = Json(Json::Array{}), steps = Json(Json::Array{});
  Json response = Json(Json::Array{}), normalized = Json(Json::Array{});
  for (std::size_t i = 0; i < m.quantities.size(); ++i) {
    quantities.push(m.quantities[i]);
    steps.push(m.steps[i]);
    Json row = Json(Json::Array{}), row_n = Json(Json::Array{});
    for (Eigen::Index k = 0; k < m.response.cols(); ++k) {
      row.push(m.response(static_cast<Eigen::Index>(i), k));
      row_n.push(m.normalized(static_cast<Eigen::Index>(i), k));
    }
    response.push(row);
    normalized.push(row_n);
  }
  j["quantities"] = quantities;
  j["steps"] = steps;
  j["response"] = response;
  j["normalized"] = normalized;
  j["max_off_diagonal"] = m.max_off_diagonal;
  if (m.worst_row >= 0) {
    j["worst"] = m.quantities[m.worst_row] + " after the step on " + m.quantities[m.worst_column];
  }
  j["max"] = task.coupling->max;
  j["contact_lost"] = m.contact_lost;
  j["met"] = m.met;
  return j;
}

void printCoupling(const task::HybridTask& task, const sim::CouplingMatrix& m) {
  std::printf(
      "\ncoupling matrix (phase %s, steps at t = %.3f s, observed %.2f s, Bullet solver %d "
      "iterations)\n  response of | step on",
      task.coupling->phase.c_str(), m.step_time, task.coupling->observe,
      task.settings.scene.solver_iterations);
  for (const auto& q : m.quantities) std::printf(" %8s", q.c_str());
  std::printf("\n  %-11s | %7s", "", "");
  for (double s : m.steps) std::printf(" %8.3g", s);
  std::printf("\n");
  for (std::size_t i = 0; i < m.quantities.size(); ++i) {
    std::printf("  %-11s | %7s", m.quantities[i].c_str(), "");
    for (Eigen::Index k = 0; k < m.normalized.cols(); ++k) {
      std::printf(" %7.2f%%", 100 * m.normalized(static_cast<Eigen::Index>(i), k));
    }
    std::printf("\n");
  }
  std::printf("max off-diagonal %.2f %%", 100 * m.max_off_diagonal);
  if (m.worst_row >= 0) {
    std::printf(" (%s after the step on %s)", m.quantities[m.worst_row].c_str(),
                m.quantities[m.worst_column].c_str());
  }
  std::printf(" (<= %.3g %%)%s  %s\n", 100 * task.coupling->max,
              m.contact_lost ? ", contact lost in a stepped run" : "", m.met ? "ok" : "FAILED");
}

/// `faults`: [{type, at, detected_at (null: not detected), response}] (issue 16).
Json faultsJson(const std::vector<sim::FaultRecord>& records) {
  Json list = Json(Json::Array{});
  for (const sim::FaultRecord& r : records) {
    Json j = Json::object();
    j["type"] = r.type;
    j["at"] = r.at;
    j["detected_at"] = r.detected_at >= 0 ? Json(r.detected_at) : Json();
    j["response"] = r.response;
    list.push(j);
  }
  return list;
}

/// The velocity interface's parameters as used and its limits' counts (summary.json
/// `velocity_interface`; docs/hybrid-control.md, "Limits").
Json velocityJson(const sim::VelocityInterfaceReport& v) {
  const char* axes[6] = {"x", "y", "z", "rx", "ry", "rz"};
  auto perAxis = [&](const Eigen::VectorXd& values) {
    Json j = Json::object();
    for (int i = 0; i < 6 && i < values.size(); ++i) j[axes[i]] = values[i];
    return j;
  };
  auto counts = [](const std::vector<long>& values) {
    Json j = Json(Json::Array{});
    for (long c : values) j.push(static_cast<double>(c));
    return j;
  };
  Json j = Json::object();
  j["period_s"] = v.period;
  j["servo_delay_periods"] = v.servo_delay;
  j["loop_gain"] = v.loop_gain;
  j["critical_loop_gain"] = v.critical_gain;
  j["contact_stiffness"] = perAxis(v.stiffness);
  j["kf"] = perAxis(v.kf);
  j["kfi"] = perAxis(v.kfi);
  j["motion_kp"] = perAxis(v.motion_kp);
  Json bound = Json::object();
  for (int i = 0; i < 6 && i < static_cast<int>(v.bound.size()); ++i) bound[axes[i]] = v.bound[i];
  j["kf_bound"] = bound;
  j["qd_max"] = Json(v.qd_max);
  j["max_acceleration"] = perAxis(v.max_acceleration);
  j["control_periods"] = static_cast<double>(v.periods);
  Json speed = Json::object();
  speed["periods"] = static_cast<double>(v.speed_limited_periods);
  speed["per_joint"] = counts(v.speed_limited_per_joint);
  speed["peak_ratio"] = v.peak_speed_ratio;
  speed["measured_peak_ratio"] = v.measured_speed_ratio;
  j["speed_limited"] = speed;
  j["acceleration_limited_periods"] = static_cast<double>(v.acceleration_limited_periods);
  Json motor = Json::object();
  motor["steps"] = static_cast<double>(v.motor_bound_steps);
  motor["per_joint"] = counts(v.motor_bound_per_joint);
  j["motor_impulse_at_bound"] = motor;
  return j;
}

Json hybridSummary(const task::HybridTask& task, const sim::HybridRunResult& run,
                   const sim::HybridEvaluation& ev,
                   const std::optional<sim::CouplingMatrix>& coupling, bool ok) {
  Json s = Json::object();
  s["ok"] = ok;
  s["task"] = task.name;
  Json phases = Json(Json::Array{});
  for (const auto& p : run.phases) {
    Json j = Json::object();
    j["name"] = p.name;
    j["start"] = p.start;
    j["end"] = p.end;
    phases.push(j);
  }
  s["phases"] = phases;
  Json art = Json::object(), nat = Json::object();
  for (const auto& a : ev.artificial) art[a.quantity] = statJson(a, true);
  for (const auto& a : ev.natural) nat[a.quantity] = statJson(a, false);
  s["artificial"] = art;
  s["natural"] = nat;
  s["path_error_max"] = ev.path_error_max;
  Json contact = Json::object();
  contact["lost_time"] = ev.contact_lost_time;
  contact["tilt_max"] = ev.tilt_max;
  contact["points_min"] = ev.points_min;
  contact["cop_margin_min"] = ev.cop_margin_min;
  contact["moment_rms"] = ev.contact_moment_rms;
  contact["loss_detected"] = run.contact_lost;
  contact["loss_detected_at"] = run.contact_lost ? Json(run.contact_lost_at) : Json();
  contact["safe_hold"] = run.contact_lost;
  s["contact"] = contact;
  // The arm's own collision with the environment (null when none): the run stopped there.
  Json collision = Json();
  if (run.collision_link >= 0) {
    collision = Json::object();
    collision["link"] = task.robot.bodies[run.collision_link].name;
    collision["at"] = run.collision_at;
  }
  s["arm_collision"] = collision;
  s["faults"] = faultsJson(run.faults);
  if (coupling) s["coupling"] = couplingJson(task, *coupling);
  s["real_time_factor"] = run.real_time_factor;
  s["controller_step_us"] = run.controller_step_us;
  Json timing = Json::object();
  timing["bullet_step_us"] = run.bullet_step_us;
  timing["controller_step_us"] = run.controller_step_us;
  timing["ground_truth_and_sensor_us"] = run.sensing_us;
  timing["logging_us"] = run.logging_us;
  timing["wall_time_s"] = run.wall_time;
  timing["cpu_time_s"] = run.cpu_time;
  timing["real_time_factor_cpu"] = run.real_time_factor_cpu;
  timing["sim_time_s"] = run.sim_time;
  s["timing"] = timing;
  Json targets = Json::object();
  targets["settle"] = ev.settle;
  targets["window_start"] = ev.window_start;
  targets["window_end"] = ev.window_end;
  targets["path_error_rms"] = ev.path_error_rms;
  targets["v_x_relative_rms_straight"] = ev.v_x_relative_rms_straight;
  s["targets"] = targets;
  Json dls = Json::object();
  dls["active_steps"] = static_cast<double>(run.dls_steps);
  s["dls"] = dls;
  if (!run.velocity) {
    Json mass = Json::object();
    mass["model"] = run.payload_mass_model;
    mass["identified"] = run.payload_mass_identified;
    s["payload_mass"] = mass;
    s["impact_hold_steps"] = static_cast<double>(run.impact_hold_steps);
  }
  Json sat = Json::object();
  sat["steps"] = static_cast<double>(run.saturated_steps);
  Json per = Json(Json::Array{});
  for (long v : run.saturated_per_joint) per.push(static_cast<double>(v));
  sat["per_joint"] = per;
  s["torque_saturation"] = sat;
  if (run.velocity) s["velocity_interface"] = velocityJson(*run.velocity);
  Json ex = Json(Json::Array{});
  for (const auto& e : ev.expectations) {
    Json j = Json::object();
    j["quantity"] = e.expectation.quantity;
    j["phase"] = e.expectation.phase;
    if (e.rms_bound) j["rms_bound"] = *e.rms_bound;
    if (e.max_bound) j["max_bound"] = *e.max_bound;
    if ((e.expectation.rms && e.expectation.rms->relative > 0) ||
        (e.expectation.max && e.expectation.max->relative > 0))
      j["reference_scale"] = e.reference_scale;
    j["rms"] = e.rms;
    j["max"] = e.max;
    j["ok"] = e.ok;
    ex.push(j);
  }
  s["expectations"] = ex;
  return s;
}

void printHybridTable(const task::HybridTask& task, const sim::HybridRunResult& run,
                      const sim::HybridEvaluation& ev) {
  std::printf(
      "%s: %s, %zu phases, %.3f s simulated in %.3f s wall, %.3f s CPU "
      "(real-time factor %.1f wall, %.1f CPU)\n",
      task.name.c_str(), task.robot.name.c_str(), task.phases.size(), run.sim_time, run.wall_time,
      run.cpu_time, run.real_time_factor, run.real_time_factor_cpu);
  std::printf("\nphase timeline\n");
  for (const auto& p : run.phases)
    std::printf("  %-12s %7.3f -> %7.3f s\n", p.name.c_str(), p.start, p.end);
  std::printf(
      "\nconstraints in the contact phases, after %.1f s of settling (t = %.3f .. %.3f s)\n",
      ev.settle, ev.window_start, ev.window_end);
  std::printf("  %-4s | %-22s %-10s %-10s | %-20s %-10s %-10s %-10s\n", "axis", "natural", "rms",
              "max", "artificial", "reference", "rms err", "max err");
  const char* axes[6] = {"x", "y", "z", "rx", "ry", "rz"};
  const task::Phase* slide = nullptr;
  for (const auto& p : task.phases)
    if (p.in_contact && !slide) slide = &p;
  for (int i = 0; i < 6; ++i) {
    const sim::AxisStat& n = ev.natural[i];
    const sim::AxisStat& a = ev.artificial[i];
    const std::string nat = n.quantity + " = 0 " + unitOf(n.quantity);
    const std::string art = a.quantity + " = " +
                            (slide ? referenceText(slide->artificial[i]) : std::string("?")) +
                            (a.quantity == "f_z" ? " (10ms)" : "");
    std::printf("  %-4s | %-22s %-10.3g %-10.3g | %-20s %-10.4g %-10.3g %-10.3g\n", axes[i],
                nat.c_str(), n.rms_error, n.max_error, art.c_str(), a.reference, a.rms_error,
                a.max_error);
  }
  std::printf("\npath error (true base centre to path): max %.3f mm, rms %.3f mm\n",
              ev.path_error_max * 1e3, ev.path_error_rms * 1e3);
  std::printf("v_x on straight parts: rms error %.2f %% of the path speed\n",
              ev.v_x_relative_rms_straight * 100);
  std::printf(
      "contact: points min %d, lost %.3f s, tilt max %.4f deg, CoP margin min %.2f mm, "
      "moment rms %.5f N·m\n",
      ev.points_min, ev.contact_lost_time, ev.tilt_max * 180 / kPi, ev.cop_margin_min * 1e3,
      ev.contact_moment_rms);
  if (run.contact_lost)
    std::printf("contact LOST: detected at t = %.3f s, arm in safe hold\n", run.contact_lost_at);
  for (const sim::FaultRecord& f : run.faults) {
    if (f.detected_at >= 0) {
      std::printf("fault %s at t = %.3f s: detected at %.3f s, %s\n", f.type.c_str(), f.at,
                  f.detected_at, f.response.c_str());
    } else {
      std::printf("fault %s at t = %.3f s: not detected, %s\n", f.type.c_str(), f.at,
                  f.response.c_str());
    }
  }
  std::printf("damped least squares active: %ld steps; torque saturation: %ld steps\n",
              run.dls_steps, run.saturated_steps);
  if (!run.velocity) {
    std::printf("payload mass: model %.3f kg, identified %.3f kg at the end\n",
                run.payload_mass_model, run.payload_mass_identified);
    std::printf("force loop held through impacts: %ld steps\n", run.impact_hold_steps);
  }
  if (run.velocity) {
    const sim::VelocityInterfaceReport& v = *run.velocity;
    std::printf(
        "velocity interface: T = %.4f s, servo delay %d, g = %.3f (g_c = %.3f), K_f z %.3g, "
        "rx %.3g, ry %.3g; joint speed bound %ld of %ld periods (peak ratio %.2f), acceleration "
        "bound %ld periods, motor impulse at bound %ld steps\n",
        v.period, v.servo_delay, v.loop_gain, v.critical_gain, v.kf[2], v.kf[3], v.kf[4],
        v.speed_limited_periods, v.periods, v.peak_speed_ratio, v.acceleration_limited_periods,
        v.motor_bound_steps);
  }
  std::printf(
      "per step: controller %.2f us, Bullet %.2f us, ground truth + sensor %.2f us, "
      "logging %.2f us\n",
      run.controller_step_us, run.bullet_step_us, run.sensing_us, run.logging_us);
  if (!ev.expectations.empty()) {
    std::printf("\nexpectations\n");
    for (const auto& e : ev.expectations) {
      std::printf("  %-14s %-10s rms %-10.4g", e.expectation.quantity.c_str(),
                  e.expectation.phase.c_str(), e.rms);
      if (e.rms_bound) std::printf("(<= %-8.4g) ", *e.rms_bound);
      std::printf("max %-10.4g", e.max);
      if (e.max_bound) std::printf("(<= %-8.4g) ", *e.max_bound);
      std::printf(" %s\n", e.ok ? "ok" : "FAILED");
    }
  }
}

/// "an expectation failed: f_z rms 0.081 > 0.05, tilt max 0.0021 > 0.0017" (the units the
/// table prints), for stderr and a campaign's `reason` column.
std::string failedExpectations(const sim::HybridEvaluation& ev) {
  std::ostringstream o;
  o << "an expectation failed:";
  const char* sep = " ";
  const auto over = [&](const std::string& q, const char* what, double value, double bound) {
    char text[160];
    std::snprintf(text, sizeof text, "%s%s %s %.4g > %.4g", sep, q.c_str(), what, value, bound);
    o << text;
    sep = ", ";
  };
  for (const auto& e : ev.expectations) {
    const std::string& q = e.expectation.quantity;
    if (e.ok) continue;
    if (e.samples == 0) {
      o << sep << q << ": no sample in its window";
      sep = ", ";
    }
    if (e.rms_bound && e.rms > *e.rms_bound) over(q, "rms", e.rms, *e.rms_bound);
    if (e.max_bound && e.max > *e.max_bound) over(q, "max", e.max, *e.max_bound);
  }
  return o.str();
}

}  // namespace

RunRecord runHybridTask(const yaml::Reader& reader, const RunOptions& options) {
  const task::HybridTask task = task::readHybridTask(reader);
  RunRecord record;
  record.dir = outputDir(options, task.name);
  sim::ReplayRecorder replay;
  sim::HybridRunResult run = sim::runHybrid(task, {}, &replay);
  if (run.refusal) throw *run.refusal;
  run.log.write((record.dir / "log.csv").string(), run.columns.phase, run.phase_names);
  replay.write(record.dir / "replay.json");
  const sim::HybridEvaluation ev = sim::evaluateHybrid(task, run);
  std::optional<sim::CouplingMatrix> coupling;
  if (task.coupling && !run.diverged) {
    try {
      coupling = sim::measureCoupling(task, *task.coupling, {}, run);
    } catch (const std::runtime_error& e) {
      record.code = kExitRunFailed;
      record.reason = std::string("run failed: ") + e.what();
      return record;
    }
  }
  const bool ok = !run.diverged && run.completed && !run.contact_lost && run.fault_stop.empty() &&
                  ev.expectations_ok && (!coupling || coupling->met);
  if (!options.json && !options.quiet) {
    printHybridTable(task, run, ev);
    if (coupling) printCoupling(task, *coupling);
  }
  record.summary = hybridSummary(task, run, ev, coupling, ok);
  if (run.diverged) {
    record.code = kExitRunFailed;
    record.reason = "run failed: " + run.failure;
  } else if (run.collision_link >= 0) {
    record.code = kExitExpectationFailed;
    record.reason = "run stopped: " + run.failure;
  } else if (!ok) {
    record.code = kExitExpectationFailed;
    record.reason =
        "run finished, but " +
        (!run.fault_stop.empty()      ? "the task could not finish: " + run.fault_stop
         : run.contact_lost           ? std::string("the contact was lost")
         : coupling && !coupling->met ? std::string("the coupling matrix is off its bound")
                                      : failedExpectations(ev));
  }
  return record;
}

}  // namespace taskframe::app
