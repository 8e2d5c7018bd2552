#pragma once
/// @file `taskframe sweep`: a campaign's samples run in parallel on this machine, as shards, or as
/// a Slurm job array, and merged into DIR/results.csv, DIR/summary.json and DIR/report.html
/// (docs/campaigns.md).
///
/// A campaign folder DIR holds `campaign.json` (what collect needs: the parameters and the
/// sample count) and one folder per sample, `samples/NNNN/`: the substituted `task.yaml`, what
/// its run wrote (summary.json, and log.csv and replay.json when kept), its `stderr.txt`, and
/// `record.json` (values, exit code, reason, wall time), written last: a sample with a record
/// is done, and a second sweep skips it.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "taskframe/campaign/design.hpp"

namespace taskframe::app {

struct SweepOptions {
  std::filesystem::path file;
  std::filesystem::path out_dir;  ///< empty: out/<name>/
  int jobs = 0;                   ///< 0: the cores (local), min(samples, 32) (Slurm)
  std::string shard;              ///< "I/K", empty: all samples
  int sample = 0;                 ///< > 0: only this sample, with the run's own output
  bool keep_logs = false;
  bool slurm = false;
  std::string partition;
  std::string time_limit;
  bool dry_run = false;
};

int sweepCommand(const SweepOptions& options);
/// `taskframe sweep collect DIR`.
int collectCommand(const std::filesystem::path& dir);

/// A campaign read and checked against its base file: everything a sweep needs.
struct PreparedCampaign {
  campaign::Campaign campaign;
  yaml::Reader base;
  const TaskKind* kind = nullptr;  ///< the base file's kind
  std::vector<campaign::Sample> samples;
};

/// Reads the campaign file and checks it against its base file's language: every key path
/// exists in the kind's schema and every value the law can take has a type and lies within
/// the bounds the schema gives; then the base file with each law's extreme values substituted
/// (one parameter at a time) must pass the kind's reader. Each mistake is a SpecError at the
/// campaign file's line and column.
PreparedCampaign prepareCampaign(const std::filesystem::path& file);

/// The base file's text with `sample`'s values substituted at their key paths (a map key
/// missing on the way is added; a sequence index must exist).
std::string substitutedTask(const PreparedCampaign& prepared, const campaign::Sample& sample);

/// The schema check of one parameter (sweep_schema.cpp): throws SpecError at the campaign file.
void checkAgainstSchema(const campaign::Parameter& parameter, std::string_view kind);

/// The folder of sample `number` (1-based) in campaign folder `dir`.
std::filesystem::path sampleDir(const std::filesystem::path& dir, std::size_t number);

}  // namespace taskframe::app
