// taskframe: validate task and robot files, run tasks, print dynamics.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "report.hpp"
#include "taskframe/yaml/spec_error.hpp"

int main(int argc, char** argv) {
  using namespace taskframe::app;
  CLI::App app{"taskframe: hybrid force/motion tasks in the task frame formalism"};
  app.require_subcommand(1);

  std::string file;
  auto* check = app.add_subcommand("check", "validate a task or robot file and print what it derives");
  check->add_option("FILE", file, "task or robot YAML file")->required();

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
  schema->add_option("--out", schema_out, "write taskframe.schema.json and <kind>.schema.json here");

  std::string q, qd;
  bool json = false;
  auto* dynamics = app.add_subcommand("dynamics", "M(q), c(q, qd), g(q) of a robot");
  dynamics->add_option("ROBOT", file, "robot YAML file")->required();
  dynamics->add_option("--q", q, "joint positions, comma-separated")->required();
  dynamics->add_option("--qd", qd, "joint velocities, comma-separated (default 0)");
  dynamics->add_flag("--json", json, "print JSON with keys M (rows), c, g");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*check) return checkCommand(file);
    if (*run) {
      run_options.file = file;
      run_options.out_dir = out_dir;
      return runCommand(run_options);
    }
    if (*dynamics) return dynamicsCommand(file, q, qd, json);
    if (*schema) return schemaCommand(schema_kind, schema_out);
    if (*report) return reportCommand(report_dir);
  } catch (const taskframe::yaml::SpecError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "taskframe: error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitBadInput;
}
