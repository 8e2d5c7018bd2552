// The campaign folder's files: campaign.json and the samples' record.json written by the sweep,
// and `taskframe sweep collect DIR`, which merges them into results.csv, summary.json and
// report.html (docs/campaigns.md, "Results").
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "json.hpp"
#include "report.hpp"
#include "sweep.hpp"

namespace taskframe::app {
namespace {

/// Writes `text` to `file` through a temporary file and a rename, so that a reader (a resumed
/// sweep, another shard) never sees half a file.
void writeAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

double unixSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// A JSON file read back (JSON is YAML: yaml-cpp keeps every number's text as written).
std::optional<YAML::Node> loadJson(const std::filesystem::path& file) {
  try {
    if (!std::filesystem::exists(file)) return std::nullopt;
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

bool isNumber(const std::string& text) {
  double x = 0;
  return YAML::convert<double>::decode(YAML::Node(text), x);
}

/// The scalars of a summary, flattened to dotted keys (numbers, true/false and null; lists and
/// text are left out: they are not metrics).
void flatten(const YAML::Node& node, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      flatten(entry.second, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (node.IsNull()) {
    out.emplace_back(prefix, "");
  } else if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    if (node.Tag() == "!" || !(isNumber(text) || text == "true" || text == "false")) return;
    out.emplace_back(prefix, text);
  }
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// A failure's reason with its numbers taken out, so that the same cause groups together.
std::string reasonGroup(const std::string& reason) {
  static const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  return std::regex_replace(reason, number, "#");
}

struct Row {
  std::size_t sample = 0;
  std::vector<std::string> values;
  std::optional<int> exit;
  std::string reason;
  double wall_s = 0, started = 0, ended = 0;
  std::map<std::string, std::string> metrics;
};

struct Stats {
  std::vector<double> values;
  Json json() {
    Json j = Json::object();
    std::sort(values.begin(), values.end());
    j["count"] = static_cast<double>(values.size());
    if (values.empty()) return j;
    j["min"] = values.front();
    j["median"] = values[values.size() / 2];
    j["max"] = values.back();
    return j;
  }
};

}  // namespace

void writeManifest(const PreparedCampaign& prepared, const std::filesystem::path& dir) {
  const campaign::Campaign& c = prepared.campaign;
  const char* designs[] = {"grid", "random", "latin-hypercube"};
  Json m = Json::object();
  m["kind"] = "campaign";
  m["name"] = c.name;
  m["file"] = std::filesystem::absolute(c.file).lexically_normal().string();
  m["base"] = std::filesystem::absolute(c.base).lexically_normal().string();
  m["base_kind"] = prepared.kind->name;
  m["design"] = designs[static_cast<int>(c.design)];
  m["seed"] = static_cast<double>(c.seed);
  m["samples"] = static_cast<double>(prepared.samples.size());
  Json parameters{Json::Array{}};
  for (const campaign::Parameter& p : c.parameters) parameters.push(p.key_path);
  m["parameters"] = parameters;
  Json values{Json::Array{}};
  for (const campaign::Sample& s : prepared.samples) {
    Json row{Json::Array{}};
    for (const campaign::Value& v : s) row.push(v.text);
    values.push(row);
  }
  m["values"] = values;
  writeAtomically(dir / "campaign.json", m.dump(1) + "\n");
}

void writeRecord(const std::filesystem::path& sample_dir, std::size_t number,
                 const PreparedCampaign& prepared, const campaign::Sample& sample, int exit_code,
                 const std::string& reason, double wall_s) {
  Json r = Json::object();
  r["sample"] = static_cast<double>(number);
  Json values = Json::object();
  for (std::size_t i = 0; i < sample.size(); ++i) {
    values[prepared.campaign.parameters[i].key_path] = sample[i].text;
  }
  r["values"] = values;
  r["exit"] = exit_code;
  r["ok"] = exit_code == kExitOk;
  r["reason"] = reason;
  r["wall_s"] = wall_s;
  const double now = unixSeconds();
  r["started"] = now - wall_s;
  r["ended"] = now;
  writeAtomically(sample_dir / "record.json", r.dump() + "\n");
}

std::optional<int> recordedExit(const std::filesystem::path& sample_dir,
                                const PreparedCampaign& prepared, const campaign::Sample& sample) {
  const std::optional<YAML::Node> r = loadJson(sample_dir / "record.json");
  if (!r || !(*r)["values"] || !(*r)["exit"]) return std::nullopt;
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const YAML::Node v = (*r)["values"][prepared.campaign.parameters[i].key_path];
    if (!v || v.as<std::string>() != sample[i].text) return std::nullopt;
  }
  return (*r)["exit"].as<int>();
}

int collectCommand(const std::filesystem::path& dir) {
  const std::optional<YAML::Node> manifest = loadJson(dir / "campaign.json");
  if (!manifest) {
    std::cerr << (dir / "campaign.json").string()
              << ": error: not a campaign folder (no campaign.json)\n";
    return kExitBadInput;
  }
  const YAML::Node& m = *manifest;
  std::vector<std::string> parameters;
  for (const YAML::Node& p : m["parameters"]) parameters.push_back(p.as<std::string>());
  const std::size_t total = m["samples"].as<std::size_t>();

  std::vector<Row> rows;
  std::vector<std::string> metric_names;
  for (std::size_t n = 1; n <= total; ++n) {
    Row row;
    row.sample = n;
    for (const YAML::Node& v : m["values"][n - 1]) row.values.push_back(v.as<std::string>());
    const std::filesystem::path sdir = sampleDir(dir, n);
    if (const std::optional<YAML::Node> r = loadJson(sdir / "record.json")) {
      row.exit = (*r)["exit"].as<int>();
      row.reason = (*r)["reason"].as<std::string>();
      row.wall_s = (*r)["wall_s"].as<double>();
      row.started = (*r)["started"].as<double>();
      row.ended = (*r)["ended"].as<double>();
    } else {
      row.reason = "not run";
    }
    if (const std::optional<YAML::Node> s = loadJson(sdir / "summary.json"); s && row.exit) {
      std::vector<std::pair<std::string, std::string>> flat;
      flatten(*s, "", flat);
      for (auto& [key, value] : flat) {
        // The run's own `ok` is its exit code's (the ok column); a metric never shadows a column.
        if (key == "ok" || key == "exit" || key == "reason" || key == "sample" ||
            std::find(parameters.begin(), parameters.end(), key) != parameters.end()) {
          continue;
        }
        if (std::find(metric_names.begin(), metric_names.end(), key) == metric_names.end()) {
          metric_names.push_back(key);
        }
        row.metrics[key] = value;
      }
    }
    rows.push_back(std::move(row));
  }

  // results.csv: one row per sample.
  std::ostringstream csv;
  csv << "sample";
  for (const std::string& p : parameters) csv << "," << csvField(p);
  csv << ",exit,ok,reason";
  for (const std::string& k : metric_names) csv << "," << csvField(k);
  csv << "\n";
  for (const Row& row : rows) {
    csv << row.sample;
    for (const std::string& v : row.values) csv << "," << csvField(v);
    csv << "," << (row.exit ? std::to_string(*row.exit) : "") << ","
        << (row.exit && *row.exit == kExitOk ? "true" : "false") << "," << csvField(row.reason);
    for (const std::string& k : metric_names) {
      const auto it = row.metrics.find(k);
      csv << "," << (it == row.metrics.end() ? "" : csvField(it->second));
    }
    csv << "\n";
  }
  writeAtomically(dir / "results.csv", csv.str());

  // summary.json: counts, failures by reason, time, each metric's range.
  std::size_t ok = 0, done = 0;
  std::map<int, std::size_t> by_exit;
  std::vector<std::pair<std::string, std::vector<std::size_t>>> reasons;
  double first = 0, last = 0, busy = 0;
  std::map<std::string, Stats> stats;
  for (const Row& row : rows) {
    if (!row.exit) continue;  // not run: counted as samples − done
    {
      ++done;
      ++by_exit[*row.exit];
      busy += row.wall_s;
      first = done == 1 ? row.started : std::min(first, row.started);
      last = std::max(last, row.ended);
      for (const auto& [k, v] : row.metrics) {
        if (isNumber(v)) stats[k].values.push_back(std::stod(v));
      }
    }
    if (row.exit && *row.exit == kExitOk) {
      ++ok;
      continue;
    }
    const std::string group = reasonGroup(row.reason);
    auto it = std::find_if(reasons.begin(), reasons.end(),
                           [&](const auto& r) { return r.first == group; });
    if (it == reasons.end()) {
      reasons.emplace_back(group, std::vector<std::size_t>{});
      it = reasons.end() - 1;
    }
    it->second.push_back(row.sample);
  }
  std::sort(reasons.begin(), reasons.end(),
            [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });

  Json summary = Json::object();
  summary["kind"] = "campaign";
  summary["name"] = m["name"].as<std::string>();
  summary["base"] = m["base"].as<std::string>();
  summary["base_kind"] = m["base_kind"].as<std::string>();
  summary["design"] = m["design"].as<std::string>();
  Json params{Json::Array{}};
  for (const std::string& p : parameters) params.push(p);
  summary["parameters"] = params;
  summary["samples"] = static_cast<double>(total);
  summary["done"] = static_cast<double>(done);
  summary["ok"] = static_cast<double>(ok);
  summary["failed"] = static_cast<double>(done - ok);
  summary["not_run"] = static_cast<double>(total - done);
  Json exits = Json::object();
  for (const auto& [code, count] : by_exit)
    exits[std::to_string(code)] = static_cast<double>(count);
  summary["exit_codes"] = exits;
  Json failures{Json::Array{}};
  for (const auto& [reason, samples] : reasons) {
    Json f = Json::object();
    f["reason"] = reason;
    f["count"] = static_cast<double>(samples.size());
    Json some{Json::Array{}};
    for (std::size_t i = 0; i < std::min<std::size_t>(samples.size(), 10); ++i) {
      some.push(static_cast<double>(samples[i]));
    }
    f["samples"] = some;
    failures.push(f);
  }
  summary["failures_by_reason"] = failures;
  summary["wall_time_s"] = done ? last - first : 0.0;
  summary["sample_time_s"] = busy;
  Json metrics = Json::object();
  for (const std::string& k : metric_names) metrics[k] = stats[k].json();
  summary["metrics"] = metrics;
  writeAtomically(dir / "summary.json", summary.dump() + "\n");

  // The run reports of the failed samples that kept their logs, for the page's links.
  std::size_t reported = 0;
  for (const Row& row : rows) {
    if (!row.exit || *row.exit == kExitOk || reported >= 25) continue;
    const std::filesystem::path sdir = sampleDir(dir, row.sample);
    if (!std::filesystem::exists(sdir / "summary.json") &&
        !std::filesystem::exists(sdir / "log.csv"))
      continue;
    try {
      writeReport(sdir, *row.exit);
      ++reported;
    } catch (const std::exception& e) {
      std::cerr << "taskframe: warning: no report for sample " << row.sample << ": " << e.what()
                << "\n";
    }
  }
  const std::filesystem::path page = writeReport(dir);

  std::cout << m["name"].as<std::string>() << ": " << ok << " of " << total << " samples ok";
  if (done < total) std::cout << ", " << total - done << " not run";
  if (done > ok) std::cout << ", " << done - ok << " failed";
  std::cout << "\n";
  for (const auto& [reason, samples] : reasons) {
    std::cout << "  " << samples.size() << " × " << reason << "\n";
  }
  std::cout << "results: " << (dir / "results.csv").string() << "\nreport: " << page.string()
            << "\n";
  return ok == total ? kExitOk : kExitExpectationFailed;
}

}  // namespace taskframe::app
