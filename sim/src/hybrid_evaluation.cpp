#include "taskframe/sim/hybrid_evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace taskframe::sim {
namespace {

struct Window {
  double t0, t1;
};

/// Windows of the phases in contact (after `settle`), or of the named phase.
std::vector<Window> windows(const task::HybridTask& task, const HybridRunResult& run,
                            const std::string& phase, double settle) {
  std::vector<Window> out;
  for (const control::PhaseRecord& r : run.phases) {
    bool use = false;
    if (!phase.empty()) {
      use = r.name == phase;
    } else {
      for (const task::Phase& p : task.phases) use = use || (p.name == r.name && p.in_contact);
    }
    if (use && r.end > r.start + settle) out.push_back({r.start + settle, r.end});
  }
  return out;
}

bool inWindows(const std::vector<Window>& w, double t) {
  for (const Window& x : w)
    if (t > x.t0 && t <= x.t1) return true;
  return false;
}

struct Accumulator {
  double sum2 = 0, max = 0, sum = 0, ref_sum = 0;
  std::size_t n = 0;
  void add(double error, double value, double ref) {
    sum2 += error * error;
    max = std::max(max, std::abs(error));
    sum += value;
    ref_sum += ref;
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum2 / n) : 0; }
};

}  // namespace

void windowStats(const HybridLog& log, int column, int reference, double t0, double t1, double& rms,
                 double& max, std::size_t& samples) {
  Accumulator a;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const double t = log.at(r, 0);
    if (t <= t0 || t > t1) continue;
    const double v = log.at(r, column);
    const double ref = reference >= 0 ? log.at(r, reference) : 0.0;
    if (!std::isfinite(v) || !std::isfinite(ref)) continue;
    a.add(v - ref, v, ref);
  }
  rms = a.rms();
  max = a.max;
  samples = a.n;
}

HybridEvaluation evaluateHybrid(const task::HybridTask& task, const HybridRunResult& run,
                                double settle) {
  HybridEvaluation ev;
  ev.settle = settle;
  const HybridLog& log = run.log;
  const HybridLogColumns& cols = run.columns;
  const std::vector<Window> contact = windows(task, run, "", settle);
  if (!contact.empty()) {
    ev.window_start = contact.front().t0;
    ev.window_end = contact.front().t1;
  }
  // The first contact phase's selection decides which axes are artificial.
  const task::Phase* slide = nullptr;
  for (const task::Phase& p : task.phases)
    if (p.in_contact && !slide) slide = &p;
  const task::Selection& sel = slide ? slide->selection : task.selection;
  for (int i = 0; i < 6; ++i) {
    const bool force = sel.isForce(task::axisAt(i));
    const task::Quantity art = force ? task::Quantity::kWrench : task::Quantity::kTwist;
    for (int pass = 0; pass < 2; ++pass) {
      const std::string q(
          task::quantityName(pass == 0 ? art : task::complement(art), task::axisAt(i)));
      const int col = cols.of(q, true);
      const int ref = pass == 0 ? cols.referenceOf(q) : -1;
      Accumulator a;
      for (std::size_t r = 0; r < log.rows(); ++r) {
        if (!inWindows(contact, log.at(r, cols.t))) continue;
        const double v = log.at(r, col);
        const double rv = ref >= 0 ? log.at(r, ref) : 0.0;
        if (!std::isfinite(v) || !std::isfinite(rv)) continue;
        a.add(v - rv, v, rv);
      }
      AxisStat s;
      s.quantity = q;
      s.artificial = pass == 0;
      s.samples = a.n;
      s.rms_error = a.rms();
      s.max_error = a.max;
      s.mean = a.n ? a.sum / a.n : 0;
      s.reference = a.n ? a.ref_sum / a.n : 0;
      (pass == 0 ? ev.artificial : ev.natural).push_back(s);
    }
  }
  // Path, contact quality.
  Accumulator path, moment, vx;
  ev.points_min = 1 << 30;
  ev.cop_margin_min = 1e9;
  const double dt = task.settings.sim.dt;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (!inWindows(contact, log.at(r, cols.t))) continue;
    ++ev.samples;
    path.add(log.at(r, cols.path_error), 0, 0);
    const int points = static_cast<int>(log.at(r, cols.contact_points));
    ev.points_min = std::min(ev.points_min, points);
    if (points == 0) {
      ev.contact_lost_time += dt;
      ev.cop_margin_min = std::min(ev.cop_margin_min, -1.0);
    } else {
      ev.cop_margin_min = std::min(ev.cop_margin_min, log.at(r, cols.cop_margin));
      moment.add(log.at(r, cols.contact_moment), 0, 0);
    }
    ev.tilt_max = std::max(ev.tilt_max, log.at(r, cols.tilt));
    const double v_x_ref = log.at(r, cols.twist_ref[0]);
    if (log.at(r, cols.curvature) == 0.0 && std::isfinite(v_x_ref)) {
      vx.add(log.at(r, cols.twist[0]) - v_x_ref, 0, 0);
    }
  }
  if (ev.samples == 0) {
    ev.points_min = 0;
    ev.cop_margin_min = 0;
  }
  ev.path_error_max = path.max;
  ev.path_error_rms = path.rms();
  ev.contact_moment_rms = moment.rms();
  ev.v_x_relative_rms_straight = task.path_speed.speed() > 0 ? vx.rms() / task.path_speed.speed() : 0;

  // The task's own expectations.
  for (const task::Expectation& e : task.expect) {
    ExpectationResult res;
    res.expectation = e;
    const std::vector<Window> w = windows(task, run, e.phase, e.settle);
    std::vector<Window> whole;
    if (e.phase.empty()) whole.push_back({e.settle, 1e300});
    const std::vector<Window>& use = e.phase.empty() ? whole : w;
    // (the reader accepts only quantities the log has)
    const int col = cols.of(e.quantity, true), ref = cols.referenceOf(e.quantity);
    const bool absolute = e.quantity == "path_error";  // signed in the log
    Accumulator a;
    for (std::size_t r = 0; r < log.rows(); ++r) {
      if (!inWindows(use, log.at(r, cols.t))) continue;
      double v = log.at(r, col);
      if (absolute) v = std::abs(v);
      double rv = 0;
      if (ref >= 0) {
        rv = log.at(r, ref);
        if (!std::isfinite(rv)) rv = 0;  // natural on this row: judged against 0
      }
      if (!std::isfinite(v)) continue;
      a.add(v - rv, v, rv);
      res.reference_scale = std::max(res.reference_scale, std::abs(rv));
    }
    res.samples = a.n;
    res.rms = a.rms();
    res.max = a.max;
    if (e.rms) res.rms_bound = e.rms->resolve(res.reference_scale);
    if (e.max) res.max_bound = e.max->resolve(res.reference_scale);
    res.ok = a.n > 0 && (!res.rms_bound || res.rms <= *res.rms_bound) &&
             (!res.max_bound || res.max <= *res.max_bound);
    ev.expectations_ok = ev.expectations_ok && res.ok;
    ev.expectations.push_back(res);
  }
  return ev;
}

}  // namespace taskframe::sim
