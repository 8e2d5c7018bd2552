#pragma once
/// @file The `taskframe` subcommands (docs/design.md, "Command line"). Each lives in its own file.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "json.hpp"
#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/urdf_reader.hpp"
#include "taskframe/yaml/reader.hpp"

namespace taskframe::app {

/// Exit codes of the command line (a contract).
enum ExitCode : int {
  kExitOk = 0,                 ///< every expectation held
  kExitExpectationFailed = 1,  ///< the run finished but an expectation failed
  kExitBadInput = 2,           ///< FILE:LINE:COL: error: …
  kExitRunFailed = 3,          ///< the run itself failed (diverged, NaN)
};

struct RunOptions {
  std::filesystem::path file;
  std::filesystem::path out_dir;  ///< empty: out/<name>/
  bool json = false;              ///< print the summary on stdout, nothing else
  bool quiet = false;
  bool no_report = false;  ///< skip DIR/report.html (report.hpp)
};

/// Where a run writes: the --out folder, or out/<name>/; created.
std::filesystem::path outputDir(const RunOptions& options, const std::string& name);
/// Writes DIR/summary.json and, with --json, prints it on stdout (runWithReport's, for every
/// kind).
void writeSummary(const RunOptions& options, const std::filesystem::path& dir, const Json& summary);

/// How a run of any task kind ended, as its runner returns it: the one record that
/// `taskframe run` writes, prints and reports from (runWithReport, apps/report.hpp).
struct RunRecord {
  std::filesystem::path dir;    ///< the folder the run wrote its files to; empty: none
  std::optional<Json> summary;  ///< written as DIR/summary.json, printed with --json
  ExitCode code = kExitOk;
  /// Why `code` is not kExitOk, one or more lines printed on stderr as they are, whatever
  /// --quiet or --json say ("run failed: …", "run finished, but …"); empty when it is.
  std::string reason;
};

/// A task kind's runner: reads the task from `reader` (its root has `kind:`), runs it, writes
/// its log and prints its tables (not with --quiet or --json), and returns the record.
using Runner = RunRecord (*)(const yaml::Reader& reader, const RunOptions& options);
/// A task kind's checker for `taskframe check`: validates and prints what it derived.
using Checker = int (*)(const yaml::Reader& reader);
/// A task kind's reader alone: throws yaml::SpecError where the file is invalid, prints nothing.
using Validator = void (*)(const yaml::Reader& reader);

/// One task kind of `taskframe run` and `taskframe check` (apps/task_kinds.cpp).
struct TaskKind {
  const char* name;
  Runner run;
  Checker check;
  Validator validate;
};
/// The kind named by the root's `kind:` key; a SpecError at it when there is no such kind.
const TaskKind& findKind(const yaml::Reader& reader);

/// Runs `body` as the command line runs a command: a yaml::SpecError is printed and gives
/// kExitBadInput, any other exception `taskframe: error: …` and kExitRunFailed.
int exitCodeOf(const std::function<int()>& body);

int runCommand(const RunOptions& options);
/// Reads the command line's ROBOT: a YAML robot, or a URDF with the chain from --base to --tool
/// (which a YAML robot refuses: a SpecError naming the option).
model::RobotModel readRobotArgument(const std::filesystem::path& robot,
                                    const model::UrdfChain& chain);
int checkCommand(const std::filesystem::path& file, const model::UrdfChain& chain);
int dynamicsCommand(const std::filesystem::path& robot, const model::UrdfChain& chain,
                    const std::string& q, const std::string& qd, bool json);
/// How `taskframe dynamics --symbolic` prints: readable text, JSON (infix strings) or LaTeX.
enum class SymbolicFormat { kText, kJson, kLatex };
/// `taskframe dynamics ROBOT --symbolic [--json | --latex] [--parameters symbolic]`
/// (apps/dynamics_symbolic.cpp).
int symbolicDynamicsCommand(const std::filesystem::path& robot, const model::UrdfChain& chain,
                            SymbolicFormat format, bool symbolic_parameters);
/// `taskframe schema [KIND] [--out DIR]` (apps/schema_command.cpp).
int schemaCommand(const std::string& kind, const std::filesystem::path& out_dir);

}  // namespace taskframe::app
