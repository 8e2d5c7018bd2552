// `taskframe sweep FILE`: reads and checks a campaign, then runs its samples (or one shard of
// them) N at once, each in a child process of its own, and collects the results.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "report.hpp"
#include "sweep.hpp"
#include "taskframe/campaign/campaign_reader.hpp"
#include "taskframe/task/describe.hpp"

namespace taskframe::app {

int runSlurm(const PreparedCampaign& prepared, const SweepOptions& options,
             const std::filesystem::path& dir);  // sweep_slurm.cpp
/// Writes DIR/campaign.json, what collect needs (sweep_collect.cpp).
void writeManifest(const PreparedCampaign& prepared, const std::filesystem::path& dir);
/// Writes a sample's record.json (sweep_collect.cpp).
void writeRecord(const std::filesystem::path& sample_dir, std::size_t number,
                 const PreparedCampaign& prepared, const campaign::Sample& sample, int exit_code,
                 const std::string& reason, double wall_s);
/// The recorded exit code when `sample_dir` holds a record of exactly these values
/// (sweep_collect.cpp).
std::optional<int> recordedExit(const std::filesystem::path& sample_dir,
                                const PreparedCampaign& prepared, const campaign::Sample& sample);

namespace {

using campaign::Campaign;
using campaign::Parameter;
using campaign::Sample;
using campaign::Value;

// --- substitution -------------------------------------------------------------------------

bool isIndex(const std::string& segment) {
  return !segment.empty() && segment.find_first_not_of("0123456789") == std::string::npos;
}

/// Sets `text` at `path` below `node`; throws std::invalid_argument saying where it cannot.
void setAt(YAML::Node node, const std::vector<std::string>& path, const std::string& text) {
  std::string walked;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string& key = path[i];
    const bool last = i + 1 == path.size();
    YAML::Node next;
    if (node.IsSequence()) {
      if (!isIndex(key) || std::stoul(key) >= node.size()) {
        throw std::invalid_argument("'" + walked + "' is a list of " + std::to_string(node.size()) +
                                    " in the base file, so '" + key +
                                    "' is not one of its indices");
      }
      const auto index = std::stoul(key);
      if (last) {
        node[index] = YAML::Node(text);
        return;
      }
      next.reset(node[index]);
    } else {
      if (!node.IsMap() && !node.IsNull()) {
        throw std::invalid_argument("'" + walked + "' is not a map in the base file");
      }
      if (last) {
        node[key] = YAML::Node(text);
        return;
      }
      const YAML::Node& constant = node;
      if (!constant[key]) node[key] = YAML::Node(YAML::NodeType::Map);
      next.reset(node[key]);
    }
    walked += (walked.empty() ? "" : ".") + key;
    node.reset(next);
  }
}

std::string emitted(const YAML::Node& root) {
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

/// Sample text with `parameter` at `value` and every other key as in the base file.
std::string withOneValue(const PreparedCampaign& prepared, const Parameter& parameter,
                         const Value& value) {
  YAML::Node root = YAML::Clone(prepared.base.root());
  try {
    setAt(root, campaign::splitKeyPath(parameter.key_path), value.text);
  } catch (const std::invalid_argument& e) {
    throw yaml::SpecError(parameter.key_mark, e.what());
  }
  return emitted(root);
}

// --- checks before any sample runs ----------------------------------------------------------

/// The values a law is probed at: its ends (a normal's infinite ends at 4 sd), every value of a
/// discrete law.
std::vector<std::pair<Value, std::string>> probeValues(const campaign::Distribution& law) {
  using Kind = campaign::Distribution::Kind;
  std::vector<std::pair<Value, std::string>> out;
  if (law.isDiscrete()) {
    for (const Value& v : law.discreteValues()) out.push_back({v, ""});
    return out;
  }
  const auto number = [](double x) { return Value{campaign::exactText(x), x}; };
  if (law.kind == Kind::kNormal) {
    out.push_back({number(std::isfinite(law.lo) ? law.lo : law.mean - 4 * law.sd),
                   std::isfinite(law.lo) ? " (the law's min)" : " (the law's mean - 4 sd)"});
    out.push_back({number(std::isfinite(law.hi) ? law.hi : law.mean + 4 * law.sd),
                   std::isfinite(law.hi) ? " (the law's max)" : " (the law's mean + 4 sd)"});
    return out;
  }
  out.push_back({number(law.lo), " (the law's low end)"});
  out.push_back({number(law.hi), " (the law's high end)"});
  return out;
}

void validateText(const PreparedCampaign& prepared, const std::string& text) {
  const yaml::Reader reader = yaml::Reader::fromString(text, prepared.base.path().string(),
                                                       prepared.base.path().parent_path());
  prepared.kind->validate(reader);
}

void probe(const PreparedCampaign& prepared, const Parameter& p) {
  for (const auto& [value, note] : probeValues(p.law)) {
    const std::string text = withOneValue(prepared, p, value);  // a SpecError at the key path
    try {
      validateText(prepared, text);
    } catch (const yaml::SpecError& e) {
      throw yaml::SpecError(p.law_mark, "with " + p.key_path + " = " + value.text + note +
                                            " the task is invalid: " + e.message());
    }
  }
}

std::pair<std::size_t, std::size_t> parseShard(const std::string& text) {
  unsigned long i = 0, k = 0;
  char slash = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> i >> slash >> k) || slash != '/' || (in >> rest) || k < 1 || i < 1 || i > k) {
    throw yaml::SpecError({"--shard", 0, 0},
                          "--shard takes I/K with 1 <= I <= K (got '" + text + "')");
  }
  return {i, k};
}

// --- the pool of child processes ---------------------------------------------------------------

volatile sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

void installInterruptHandler() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: waitpid returns on Ctrl-C
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

/// In the child: runs sample `number` into its folder and returns the run's exit code.
int runSampleHere(const PreparedCampaign& prepared, std::size_t number,
                  const std::filesystem::path& dir, bool verbose) {
  const std::filesystem::path task_file = dir / "task.yaml";
  const std::string text = substitutedTask(prepared, prepared.samples[number - 1]);
  std::ofstream(task_file) << "# sample " << number << " of campaign '" << prepared.campaign.name
                           << "' (taskframe sweep); relative paths are relative to the base file, "
                           << prepared.campaign.base.filename().string() << "\n"
                           << text;
  RunOptions run;
  run.file = task_file;
  run.out_dir = dir;
  run.quiet = !verbose;
  run.no_report = !verbose;
  return exitCodeOf([&] {
    const yaml::Reader reader =
        yaml::Reader::fromString(text, task_file.string(), prepared.base.path().parent_path());
    return runWithReport(reader, run, prepared.kind->run);
  });
}

/// The last non-empty line of a sample's stderr: the run's one-line reason.
std::string lastLine(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

std::string clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

/// Progress: a bar with ETA on a terminal, one plain line per sample otherwise.
class Progress {
 public:
  Progress(std::size_t total, std::size_t already_done)
      : total_(total),
        done_(already_done),
        tty_(isatty(STDERR_FILENO) == 1),
        start_(std::chrono::steady_clock::now()) {}

  void finished(std::size_t number, int exit_code, const std::string& reason, double wall_s) {
    ++done_;
    ++ran_;
    if (exit_code != kExitOk) ++failed_;
    const double elapsed = seconds();
    const double eta = elapsed / static_cast<double>(ran_) * static_cast<double>(total_ - done_);
    if (!tty_) {
      std::cerr << "sample " << number << " (" << done_ << "/" << total_ << "): "
                << (exit_code == kExitOk ? "ok"
                                         : "exit " + std::to_string(exit_code) + ": " + reason)
                << " (" << task::formatNumber(std::round(wall_s * 100) / 100) << " s)\n";
      return;
    }
    if (exit_code != kExitOk) {
      std::cerr << "\r\033[K"
                << "sample " << number << ": exit " << exit_code << ": " << reason << "\n";
    }
    const int width = 30;
    const int filled =
        static_cast<int>(width * static_cast<double>(done_) / static_cast<double>(total_));
    std::cerr << "\r\033[K[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done_ << "/"
              << total_ << "  failed " << failed_ << "  " << clock(elapsed) << " elapsed, ETA "
              << clock(eta) << std::flush;
  }
  void end() const {
    if (tty_ && ran_ > 0) std::cerr << "\n";
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::size_t total_, done_, ran_ = 0, failed_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

struct Child {
  pid_t pid;
  std::size_t number;
  std::chrono::steady_clock::time_point start;
};

std::string describeStatus(int status, const std::filesystem::path& stderr_file, int& exit_code) {
  if (WIFEXITED(status)) {
    exit_code = WEXITSTATUS(status);
    return exit_code == kExitOk ? "" : lastLine(stderr_file);
  }
  exit_code = kExitRunFailed;
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return "the run crashed: signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
}

/// Runs `numbers` (1-based sample numbers) N at once; returns false when interrupted.
bool runPool(const PreparedCampaign& prepared, const std::vector<std::size_t>& numbers,
             std::size_t already_done, std::size_t total, const std::filesystem::path& dir,
             int jobs, bool keep_logs) {
  installInterruptHandler();
  Progress progress(total, already_done);
  std::vector<Child> running;
  std::size_t next = 0;
  while ((next < numbers.size() && !g_interrupted) || !running.empty()) {
    while (!g_interrupted && next < numbers.size() &&
           running.size() < static_cast<std::size_t>(jobs)) {
      const std::size_t number = numbers[next++];
      const std::filesystem::path sdir = sampleDir(dir, number);
      std::filesystem::remove_all(sdir);
      std::filesystem::create_directories(sdir);
      std::cout.flush();
      std::cerr.flush();
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        const int err = open((sdir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int null = open("/dev/null", O_RDWR);
        dup2(null, STDIN_FILENO);
        dup2(null, STDOUT_FILENO);
        dup2(err, STDERR_FILENO);
        const int code = runSampleHere(prepared, number, sdir, false);
        std::cout.flush();
        std::cerr.flush();
        _exit(code);
      }
      running.push_back({pid, number, std::chrono::steady_clock::now()});
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR && g_interrupted) {
        for (const Child& c : running) kill(c.pid, SIGTERM);
      }
      if (errno == ECHILD) break;
      continue;
    }
    auto it =
        std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
    if (it == running.end()) continue;
    const Child child = *it;
    running.erase(it);
    if (g_interrupted) continue;  // an interrupted sample leaves no record: it reruns next time
    const std::filesystem::path sdir = sampleDir(dir, child.number);
    int exit_code = 0;
    const std::string reason = describeStatus(status, sdir / "stderr.txt", exit_code);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - child.start).count();
    if (exit_code == kExitOk && !keep_logs) {
      std::filesystem::remove(sdir / "log.csv");
      std::filesystem::remove(sdir / "replay.json");
    }
    writeRecord(sdir, child.number, prepared, prepared.samples[child.number - 1], exit_code, reason,
                wall);
    progress.finished(child.number, exit_code, reason, wall);
  }
  progress.end();
  return !g_interrupted;
}

int defaultJobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

}  // namespace

std::filesystem::path sampleDir(const std::filesystem::path& dir, std::size_t number) {
  char name[16];
  std::snprintf(name, sizeof name, "%04zu", number);
  return dir / "samples" / name;
}

std::string substitutedTask(const PreparedCampaign& prepared, const Sample& sample) {
  YAML::Node root = YAML::Clone(prepared.base.root());
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const Parameter& p = prepared.campaign.parameters[i];
    try {
      setAt(root, campaign::splitKeyPath(p.key_path), sample[i].text);
    } catch (const std::invalid_argument& e) {
      throw yaml::SpecError(p.key_mark, e.what());
    }
  }
  return emitted(root);
}

PreparedCampaign prepareCampaign(const std::filesystem::path& file) {
  const yaml::Reader reader = yaml::Reader::load(file);
  const TaskKind& own = findKind(reader);
  if (std::string_view(own.name) != "campaign") {
    reader.fail(reader.root()["kind"], "taskframe sweep takes a campaign file (kind: campaign)");
  }
  Campaign c = campaign::readCampaign(reader);
  PreparedCampaign prepared{c, yaml::Reader::load(c.base), nullptr, {}};
  try {
    prepared.kind = &findKind(prepared.base);
    if (std::string_view(prepared.kind->name) == "campaign") {
      prepared.base.fail(prepared.base.root()["kind"], "the base of a campaign must be a task");
    }
    prepared.kind->validate(prepared.base);
  } catch (const yaml::SpecError& e) {
    throw yaml::SpecError(c.base_mark, "the base task is invalid: " + std::string(e.what()));
  }
  for (const Parameter& p : prepared.campaign.parameters) {
    checkAgainstSchema(p, prepared.kind->name);
    probe(prepared, p);
  }
  prepared.samples = campaign::designSamples(prepared.campaign);
  return prepared;
}

// `taskframe check` and `taskframe run` of a campaign file (apps/task_kinds.cpp).
void validateCampaign(const yaml::Reader& reader) { (void)prepareCampaign(reader.path()); }

namespace {

/// A law in words, for `taskframe check`.
std::string describeLaw(const campaign::Distribution& law) {
  using Kind = campaign::Distribution::Kind;
  const auto n = [](double x) { return task::formatNumber(x); };
  switch (law.kind) {
    case Kind::kUniform:
      return "uniform on [" + n(law.lo) + ", " + n(law.hi) + "]";
    case Kind::kLogUniform:
      return "log-uniform on [" + n(law.lo) + ", " + n(law.hi) + "]";
    case Kind::kNormal:
      return "normal, mean " + n(law.mean) + ", sd " + n(law.sd) + ", on [" + n(law.lo) + ", " +
             n(law.hi) + "]";
    case Kind::kValues:
    case Kind::kRange: {
      std::string out;
      for (const Value& v : law.discreteValues()) out += (out.empty() ? "" : ", ") + v.text;
      return "one of " + out;
    }
  }
  return {};
}

}  // namespace

int checkCampaign(const yaml::Reader& reader) {
  const PreparedCampaign p = prepareCampaign(reader.path());
  const char* designs[] = {"grid", "random", "latin-hypercube"};
  std::cout << reader.path().string() << ": campaign '" << p.campaign.name << "' over "
            << p.campaign.base.filename().string() << " (kind " << p.kind->name
            << "): " << designs[static_cast<int>(p.campaign.design)] << ", " << p.samples.size()
            << " samples: ok\n";
  for (const Parameter& param : p.campaign.parameters) {
    std::cout << "  " << param.key_path << ": " << describeLaw(param.law) << "\n";
  }
  return kExitOk;
}

RunRecord runCampaignFile(const yaml::Reader& reader, const RunOptions&) {
  reader.fail(reader.root()["kind"], "a campaign runs with `taskframe sweep " +
                                         reader.path().string() + "`, not `taskframe run`");
}

int sweepCommand(const SweepOptions& options) {
  if (options.file.empty()) {
    std::cerr << "taskframe sweep: error: FILE is required (or: taskframe sweep collect DIR)\n";
    return kExitBadInput;
  }
  if (!options.slurm &&
      (!options.partition.empty() || !options.time_limit.empty() || options.dry_run)) {
    std::cerr << "taskframe sweep: error: --partition, --time and --dry-run go with --slurm\n";
    return kExitBadInput;
  }
  if (options.jobs < 0) {
    std::cerr << "taskframe sweep: error: --jobs must be at least 1\n";
    return kExitBadInput;
  }
  const PreparedCampaign prepared = prepareCampaign(options.file);
  const std::size_t total = prepared.samples.size();
  const std::filesystem::path dir = options.out_dir.empty()
                                        ? std::filesystem::path("out") / prepared.campaign.name
                                        : options.out_dir;
  std::filesystem::create_directories(dir);
  writeManifest(prepared, dir);

  if (options.slurm) return runSlurm(prepared, options, dir);
  if (options.sample > 0) {
    if (static_cast<std::size_t>(options.sample) > total) {
      std::cerr << "taskframe sweep: error: --sample " << options.sample << ": the campaign has "
                << total << " samples\n";
      return kExitBadInput;
    }
    const auto number = static_cast<std::size_t>(options.sample);
    const std::filesystem::path sdir = sampleDir(dir, number);
    std::filesystem::remove_all(sdir);
    std::filesystem::create_directories(sdir);
    const auto start = std::chrono::steady_clock::now();
    const int code = runSampleHere(prepared, number, sdir, true);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writeRecord(sdir, number, prepared, prepared.samples[number - 1], code, "", wall);
    return code;
  }

  auto [shard, shards] =
      options.shard.empty() ? std::pair<std::size_t, std::size_t>{1, 1} : parseShard(options.shard);
  // Shard I of K takes samples I, I + K, I + 2K, …: neighbours in a grid land in different shards.
  std::vector<std::size_t> todo;
  std::size_t mine = 0;
  for (std::size_t n = shard; n <= total; n += shards) {
    ++mine;
    if (!recordedExit(sampleDir(dir, n), prepared, prepared.samples[n - 1])) todo.push_back(n);
  }
  if (todo.size() < mine) {
    std::cerr << "resuming: " << mine - todo.size() << " of " << mine << " samples already done\n";
  }
  const int jobs = options.jobs > 0 ? options.jobs : defaultJobs();
  if (!runPool(prepared, todo, mine - todo.size(), mine, dir, jobs, options.keep_logs)) {
    std::cerr << "interrupted: run `taskframe sweep " << options.file.string()
              << (options.out_dir.empty() ? "" : " --out " + options.out_dir.string())
              << "` again to resume\n";
    return 130;
  }
  if (shards > 1) {
    // A shard's own verdict; `taskframe sweep collect DIR` merges the shards.
    for (std::size_t n = shard; n <= total; n += shards) {
      if (recordedExit(sampleDir(dir, n), prepared, prepared.samples[n - 1]) != kExitOk) {
        return kExitExpectationFailed;
      }
    }
    std::cerr << "shard " << shard << "/" << shards << " done in " << dir.string() << "\n";
    return kExitOk;
  }
  return collectCommand(dir);
}

}  // namespace taskframe::app
