#pragma once
/// @file The run report: DIR/report.html, one self-contained page (summary, plots, 3D replay)
/// built from the HTML template of report/ with the run's files inlined (docs/report.md).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "commands.hpp"

namespace taskframe::app {

/// The page template bundled from report/ at build time (generated source; empty when the build
/// had no Node.js: writeReport then writes a plain page with the summary only).
std::string_view reportTemplate();

/// log.csv cut to at most about `max_rows` data rows for the page: every k-th row, plus the rows
/// on both sides of each change of the text columns (phases), the row of each numeric column's
/// minimum and maximum, and the first and last rows. The header is kept as is.
struct DecimatedLog {
  std::string csv;
  std::size_t rows = 0;  ///< data rows in the input
  std::size_t kept = 0;  ///< data rows in `csv`
};
DecimatedLog decimateLog(std::string_view csv, std::size_t max_rows);

/// Writes DIR/report.html from what DIR holds (summary.json, log.csv, replay.json; any may be
/// missing). `exit_code` is the run's exit code when known. Returns the page's path; throws
/// std::runtime_error when DIR is not a folder or the page cannot be written.
std::filesystem::path writeReport(const std::filesystem::path& dir,
                                  std::optional<int> exit_code = std::nullopt);

/// `taskframe report DIR`: rebuilds DIR/report.html and prints its path.
int reportCommand(const std::filesystem::path& dir);

/// For `taskframe run`: calls the kind's runner and, from the RunRecord it returns, writes
/// DIR/summary.json (printed with --json), prints the reason for a non-zero exit code on stderr,
/// and (unless --no-report) writes the report of DIR and prints `report: PATH` unless --json or
/// --quiet. A runner that throws wrote nothing the report could trust: none is written (the
/// command line prints the error, exit 3). A failure to write the report is a warning on
/// stderr, never a change of the run's exit code. Returns the record's code.
int runWithReport(const yaml::Reader& reader, const RunOptions& options, Runner run);

}  // namespace taskframe::app
