// `taskframe sweep FILE --slurm`: the campaign as a Slurm job array, one shard per element, and a
// collect job that depends on it (docs/campaigns.md, "On a cluster").
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "sweep.hpp"

namespace taskframe::app {
namespace {

/// A word for a bash script, single-quoted.
std::string quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string absolutePath(const std::filesystem::path& p) {
  return std::filesystem::absolute(p).lexically_normal().string();
}

/// The lines every job of the campaign shares.
std::string header(const std::string& job_name, const std::string& output,
                   const SweepOptions& options) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "#SBATCH --job-name=" << job_name << "\n"
    << "#SBATCH --output=" << output << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time_limit.empty()) s << "#SBATCH --time=" << options.time_limit << "\n";
  return s.str();
}

/// Runs `command`, returns its standard output; empty on failure (the error is printed).
std::string capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  if (status != 0) return {};
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

int runSlurm(const PreparedCampaign& prepared, const SweepOptions& options,
             const std::filesystem::path& dir) {
  if (!options.shard.empty() || options.sample > 0) {
    std::cerr << "taskframe sweep: error: --slurm makes its own shards (no --shard or --sample)\n";
    return kExitBadInput;
  }
  const std::size_t samples = prepared.samples.size();
  const std::size_t elements =
      options.jobs > 0 ? std::min<std::size_t>(static_cast<std::size_t>(options.jobs), samples)
                       : std::min<std::size_t>(samples, 32);
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string name = "taskframe-" + prepared.campaign.name;
  const std::filesystem::path logs = dir / "slurm";
  std::filesystem::create_directories(logs);

  // Each element runs its shard with one process: the cluster gives the parallelism.
  std::ostringstream array;
  array << header(name, absolutePath(logs) + "/shard-%a.out", options) << "#SBATCH --array=1-"
        << elements << "\n"
        << "# One shard of the campaign per array element (taskframe sweep --shard I/K).\n"
        << "exec " << quoted(exe) << " sweep " << quoted(absolutePath(options.file)) << " --shard "
        << "\"${SLURM_ARRAY_TASK_ID}/" << elements << "\" --jobs 1"
        << (options.keep_logs ? " --keep-logs" : "") << " --out " << quoted(absolutePath(dir))
        << "\n";
  std::ofstream(dir / "job.sbatch") << array.str();

  std::ostringstream collect;
  collect << header(name + "-collect", absolutePath(logs) + "/collect.out", options)
          << "# Runs after every element of the array (sbatch --dependency=afterany:ID).\n"
          << "exec " << quoted(exe) << " sweep collect " << quoted(absolutePath(dir)) << "\n";
  std::ofstream(dir / "collect.sbatch") << collect.str();

  const std::string submit_array = "sbatch --parsable " + quoted(absolutePath(dir / "job.sbatch"));
  const std::string submit_collect =
      "sbatch --parsable --dependency=afterany:$ID " + quoted(absolutePath(dir / "collect.sbatch"));
  if (options.dry_run) {
    std::cout << "# " << (dir / "job.sbatch").string() << "\n"
              << array.str() << "\n# " << (dir / "collect.sbatch").string() << "\n"
              << collect.str() << "\n# submit with:\nID=$(" << submit_array << ")\n"
              << submit_collect << "\n";
    return kExitOk;
  }
  const std::string array_id = capture(submit_array);
  // `--parsable` prints "ID" or "ID;cluster".
  const std::string id = array_id.substr(0, array_id.find(';'));
  if (id.empty()) {
    std::cerr << "taskframe sweep: error: sbatch did not accept " << (dir / "job.sbatch").string()
              << "\n";
    return kExitRunFailed;
  }
  const std::string collect_id = capture("sbatch --parsable --dependency=afterany:" + id + " " +
                                         quoted(absolutePath(dir / "collect.sbatch")));
  if (collect_id.empty()) {
    std::cerr << "taskframe sweep: error: sbatch did not accept the collect job (array " << id
              << " is queued; run `taskframe sweep collect " << dir.string() << "` after it)\n";
    return kExitRunFailed;
  }
  std::cout << "submitted: array job " << id << " (" << elements << " shards of " << samples
            << " samples), collect job " << collect_id.substr(0, collect_id.find(';'))
            << "\nresults: " << (dir / "results.csv").string() << " once the collect job ends\n";
  return kExitOk;
}

}  // namespace taskframe::app
