#pragma once
/// @file What a hybrid run achieved, from its log (ground truth only): per-axis natural and
/// artificial constraint errors in the contact phases after settling, path error, contact
/// quality, and the task's `expect:` bounds (issue 4, "Targets").
///
/// The normal force is judged on its 10 ms moving average (issue 4); every other quantity on its
/// per-step value.

#include <optional>
#include <string>
#include <vector>

#include "taskframe/sim/hybrid_run.hpp"
#include "taskframe/task/hybrid_task.hpp"

namespace taskframe::sim {

struct AxisStat {
  std::string quantity;  ///< v_x … m_z
  bool artificial = false;
  double reference = 0;  ///< mean reference over the window (0 for natural constraints)
  double rms_error = 0;
  double max_error = 0;
  double mean = 0;  ///< mean measured value
  std::size_t samples = 0;
};

struct ExpectationResult {
  task::Expectation expectation;
  double rms = 0, max = 0;
  /// The bounds as judged: a relative bound resolved against `reference_scale`.
  std::optional<double> rms_bound, max_bound;
  double reference_scale = 0;  ///< largest |reference| among the judged samples (0: none)
  std::size_t samples = 0;
  bool ok = true;
};

struct HybridEvaluation {
  /// Settling time (s) ignored at the start of every contact phase (issue 4: 0.3 s).
  double settle = 0.3;
  std::vector<AxisStat> artificial;  ///< the contact phases' artificial axes
  std::vector<AxisStat> natural;
  double path_error_max = 0;  ///< m, |lateral offset| of the true base centre
  double path_error_rms = 0;
  double v_x_relative_rms_straight = 0;  ///< rms(v_x − v_x,ref) / path speed on straight parts
  double contact_lost_time = 0;          ///< s without any contact point in the window
  double tilt_max = 0;                   ///< rad
  int points_min = 0;
  double cop_margin_min = 0;                ///< m
  double contact_moment_rms = 0;            ///< N·m, |(m_x, m_y)| about the base centre
  double window_start = 0, window_end = 0;  ///< s, of the first contact phase's window
  std::size_t samples = 0;
  std::vector<ExpectationResult> expectations;
  bool expectations_ok = true;
};

HybridEvaluation evaluateHybrid(const task::HybridTask& task, const HybridRunResult& run,
                                double settle = 0.3);

/// rms and max |column − reference column| (reference < 0: the value itself) over log rows
/// whose time is in [t0, t1].
void windowStats(const HybridLog& log, int column, int reference, double t0, double t1, double& rms,
                 double& max, std::size_t& samples);

}  // namespace taskframe::sim
