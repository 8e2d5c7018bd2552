#pragma once
// Synthetic run folders for the report tests (no runner involved): a simulated contact run with
// a replay recorded by sim::ReplayRecorder from the library's own forward kinematics, the same
// run with a failed expectation, and a kinematic-style run without replay.

#include <filesystem>

namespace taskframe::test {

/// A UR5e tracing a straight line on a plane with a cylinder: log.csv (phases, f_z with
/// reference and tolerance band, v_x, v_y, path error, q, τ), summary.json (expectations; all
/// met when `fail` is false, the f_z rms expectation broken when true) and replay.json.
void writeContactRun(const std::filesystem::path& dir, bool fail);

/// A kinematic-style run: singular values and task errors, singular instants in the summary,
/// a second CSV file (analysis.csv), no replay.json.
void writeKinematicRun(const std::filesystem::path& dir);

}  // namespace taskframe::test
