// taskframe: validate task and robot files, run tasks, print dynamics.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "report.hpp"
#include "sweep.hpp"
#include "taskframe/version.hpp"

int main(int argc, char** argv) {
  using namespace taskframe::app;
  CLI::App app{"taskframe: hybrid force/motion tasks in the task frame formalism"};
  app.set_version_flag("--version", std::string("taskframe ") + taskframe::kVersion);
  app.require_subcommand(1);

  std::string file;
  auto* check =
      app.add_subcommand("check", "validate a task or robot file and print what it derives");
  check->add_option("FILE", file, "task or robot file (YAML, or a robot's .urdf)")->required();
  std::string base_link, tool_link;
  check->add_option("--base", base_link, "with a .urdf: the base link (default: the root)");
  check->add_option("--tool", tool_link, "with a .urdf: the tool link (default: the single leaf)");

  RunOptions run_options;
  std::string out_dir;
  auto* run = app.add_subcommand("run", "run a task (any kind); writes log.csv and summary.json");
  run->add_option("FILE", file, "task YAML file")->required();
  run->add_option("--out", out_dir, "output folder (default out/<name>/)");
  run->add_flag("--json", run_options.json, "print the summary as JSON on stdout, nothing else");
  run->add_flag("--quiet", run_options.quiet, "print nothing but errors");
  run->add_flag("--no-report", run_options.no_report, "do not write DIR/report.html");

  std::string report_dir;
  auto* report = app.add_subcommand("report", "rebuild DIR/report.html from a run folder");
  report->add_option("DIR", report_dir, "run folder (holds log.csv, summary.json, replay.json)")
      ->required();

  std::string schema_kind, schema_out;
  auto* schema = app.add_subcommand("schema", "print the JSON Schema of the task and robot files");
  schema->add_option("KIND", schema_kind, "one file kind (hybrid, robot, ...); default: all");
  schema->add_option("--out", schema_out,
                     "write taskframe.schema.json and <kind>.schema.json here");

  std::string q, qd, parameters = "numeric";
  bool json = false, symbolic = false, latex = false;
  auto* dynamics = app.add_subcommand("dynamics", "M(q), c(q, qd), g(q) of a robot");
  dynamics->add_option("ROBOT", file, "robot file (YAML or .urdf)")->required();
  dynamics->add_option("--base", base_link, "with a .urdf: the base link (default: the root)");
  dynamics->add_option("--tool", tool_link,
                       "with a .urdf: the tool link (default: the single leaf)");
  auto* q_option = dynamics->add_option("--q", q, "joint positions, comma-separated");
  auto* qd_option =
      dynamics->add_option("--qd", qd, "joint velocities, comma-separated (default 0)");
  auto* json_flag = dynamics->add_flag("--json", json, "print JSON with keys M (rows), c, g");
  auto* symbolic_flag =
      dynamics->add_flag("--symbolic", symbolic, "closed forms in q, dq instead of numbers at --q");
  symbolic_flag->excludes(q_option)->excludes(qd_option);
  dynamics->add_flag("--latex", latex, "with --symbolic: print LaTeX")
      ->needs(symbolic_flag)
      ->excludes(json_flag);
  dynamics
      ->add_option("--parameters", parameters,
                   "with --symbolic: numeric (the file's, default) or symbolic (and Y a)")
      ->check(CLI::IsMember({"numeric", "symbolic"}))
      ->needs(symbolic_flag);
  dynamics->parse_complete_callback([&] {
    if (!symbolic && q.empty()) throw CLI::RequiredError("--q (or --symbolic)");
  });

  SweepOptions sweep_options;
  auto* sweep = app.add_subcommand(
      "sweep",
      "run a campaign's samples (kind: campaign) in parallel, on a Slurm cluster, or a shard");
  sweep->add_option("FILE", sweep_options.file, "campaign YAML file");
  sweep->add_option("--jobs", sweep_options.jobs,
                    "samples at once (default: the cores); with --slurm: the array's elements");
  sweep->add_option("--out", sweep_options.out_dir, "campaign folder (default out/<name>/)");
  sweep->add_option("--shard", sweep_options.shard, "run only part I of K (I/K, 1 <= I <= K)");
  sweep->add_option("--sample", sweep_options.sample, "run only sample K, with the run's output");
  sweep->add_flag(
      "--keep-logs", sweep_options.keep_logs,
      "keep every sample's log.csv and replay.json (default: the failed samples' only)");
  sweep->add_flag("--slurm", sweep_options.slurm,
                  "write DIR/job.sbatch (a job array) and submit it");
  sweep->add_option("--partition", sweep_options.partition, "Slurm partition (with --slurm)");
  sweep->add_option("--time", sweep_options.time_limit,
                    "Slurm time limit per element (with --slurm)");
  sweep->add_flag("--dry-run", sweep_options.dry_run,
                  "with --slurm: write and print, do not submit");
  std::string collect_dir;
  auto* collect =
      sweep->add_subcommand("collect", "merge a campaign folder's samples into its results");
  collect->add_option("DIR", collect_dir, "campaign folder")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  return exitCodeOf([&] {
    if (*check) return checkCommand(file, {base_link, tool_link});
    if (*run) {
      run_options.file = file;
      run_options.out_dir = out_dir;
      return runCommand(run_options);
    }
    if (*dynamics && symbolic) {
      const auto format =
          json ? SymbolicFormat::kJson : (latex ? SymbolicFormat::kLatex : SymbolicFormat::kText);
      return symbolicDynamicsCommand(file, {base_link, tool_link}, format,
                                     parameters == "symbolic");
    }
    if (*dynamics) return dynamicsCommand(file, {base_link, tool_link}, q, qd, json);
    if (*schema) return schemaCommand(schema_kind, schema_out);
    if (*report) return reportCommand(report_dir);
    if (*collect) return collectCommand(collect_dir);
    if (*sweep) return sweepCommand(sweep_options);
    return static_cast<int>(kExitBadInput);
  });
}
