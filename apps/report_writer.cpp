// Writes DIR/report.html: the template of report/ with the run's files inlined as data blocks
// (docs/report.md, "What the page holds").
#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "json.hpp"
#include "report.hpp"
#include "taskframe/yaml/reader.hpp"
#include "taskframe/yaml/spec_error.hpp"

namespace taskframe::app {
namespace {

constexpr std::string_view kPlaceholder = "<!--TASKFRAME_DATA-->";
/// About 4000 rows per log keep the page small (a few MB for a 60-column 1 kHz log) while
/// plots of a few seconds stay smooth at any zoom the eye resolves.
constexpr std::size_t kMaxLogRows = 4000;
/// Other CSV files of the run folder shown (each in its own plot section).
constexpr std::size_t kMaxOtherCsvFiles = 8;

std::optional<std::string> readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `</` would end the <script> block early; `<\/` means the same in JSON strings and is undone
/// by the page for the CSV.
std::string escapeForScript(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\";
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string escapeHtml(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string block(const std::string& id, const char* type, std::string_view text,
                  const std::string& attributes = "") {
  return "<script id=\"" + id + "\" type=\"" + type + "\"" + attributes + ">" +
         escapeForScript(text) + "</script>\n";
}

/// The run's CSV files other than log.csv (e.g. a time-optimal profile), sorted by name.
std::vector<std::filesystem::path> otherCsvFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::filesystem::path& p = entry.path();
    if (entry.is_regular_file(error) && p.extension() == ".csv" && p.filename() != "log.csv") {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  if (files.size() > kMaxOtherCsvFiles) files.resize(kMaxOtherCsvFiles);
  return files;
}

/// The numbers of a campaign folder's samples that have a report.html.
std::vector<std::size_t> campaignSampleReports(const std::filesystem::path& dir) {
  std::vector<std::size_t> numbers;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "samples", error)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") == std::string::npos &&
        std::filesystem::exists(entry.path() / "report.html")) {
      numbers.push_back(std::stoul(name));
    }
  }
  std::sort(numbers.begin(), numbers.end());
  return numbers;
}

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

/// The page without the template (a build without Node.js): the summary as text.
std::string plainPage(const std::optional<std::string>& summary, const Json& meta) {
  return "<!doctype html><html><head><meta charset=\"utf-8\"><title>taskframe run report</title>"
         "</head><body><h1>taskframe run report</h1><p>This taskframe was built without Node.js, "
         "so the report has no plots or replay (see README, \"The run report\").</p><h2>Summary"
         "</h2><pre>" +
         escapeHtml(summary ? *summary : "no summary.json") + "</pre><h2>Run</h2><pre>" +
         escapeHtml(meta.dump()) + "</pre></body></html>\n";
}

}  // namespace

std::filesystem::path writeReport(const std::filesystem::path& dir, std::optional<int> exit_code) {
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error(dir.string() + ": not a run folder");
  }
  const std::optional<std::string> summary = readFile(dir / "summary.json");
  const bool campaign = std::filesystem::exists(dir / "campaign.json");
  const std::optional<std::string> log = campaign ? std::nullopt : readFile(dir / "log.csv");
  const std::optional<std::string> replay = campaign ? std::nullopt : readFile(dir / "replay.json");

  Json meta = Json::object();
  meta["dir"] =
      dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
  meta["generated"] = utcNow();
  if (exit_code) meta["exit_code"] = *exit_code;
  std::string data;
  if (campaign) {
    // A campaign folder (taskframe sweep): its results and the samples that have a run report.
    meta["campaign"] = true;
    Json reports{Json::Array{}};
    for (std::size_t n : campaignSampleReports(dir)) reports.push(static_cast<double>(n));
    meta["reports"] = reports;
    if (const std::optional<std::string> results = readFile(dir / "results.csv")) {
      data += block("tf-results", "text/csv", *results);
    }
  }
  Json missing{Json::Array{}};
  if (!summary) missing.push("summary.json");
  if (!campaign && !log) missing.push("log.csv");
  if (!campaign && !replay) missing.push("replay.json");
  meta["missing"] = missing;

  if (log) {
    const DecimatedLog decimated = decimateLog(*log, kMaxLogRows);
    meta["log_rows"] = static_cast<double>(decimated.rows);
    meta["log_rows_kept"] = static_cast<double>(decimated.kept);
    data += block("tf-log", "text/csv", decimated.csv);
  }
  int csv_index = 0;
  for (const std::filesystem::path& file :
       campaign ? std::vector<std::filesystem::path>{} : otherCsvFiles(dir)) {
    const std::optional<std::string> csv = readFile(file);
    if (!csv) continue;
    const std::string name = file.filename().string();
    data += block("tf-csv-" + std::to_string(++csv_index), "text/csv",
                  decimateLog(*csv, kMaxLogRows).csv, " data-name=\"" + escapeHtml(name) + "\"");
  }
  if (summary) data += block("tf-summary", "application/json", *summary);
  if (replay) data += block("tf-replay", "application/json", *replay);
  data = block("tf-meta", "application/json", meta.dump(0)) + data;

  const std::string_view page_template = reportTemplate();
  std::string page;
  const std::size_t at = page_template.find(kPlaceholder);
  if (at == std::string_view::npos) {
    page = plainPage(summary, meta);
  } else {
    page.reserve(page_template.size() + data.size());
    page.append(page_template.substr(0, at));
    page.append(data);
    page.append(page_template.substr(at + kPlaceholder.size()));
  }

  const std::filesystem::path file = dir / "report.html";
  std::ofstream out(file, std::ios::binary);
  out << page;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file;
}

int reportCommand(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    std::cerr << dir.string() << ": error: not a run folder\n";
    return kExitBadInput;
  }
  std::cout << "report: " << writeReport(dir).string() << "\n";
  return kExitOk;
}

int runWithReport(const yaml::Reader& reader, const RunOptions& options, Runner run) {
  // A yaml::SpecError (bad input: nothing ran) or another exception propagates to exitCodeOf.
  const RunRecord record = run(reader, options);
  if (record.summary) writeSummary(options, record.dir, *record.summary);
  if (!record.reason.empty()) {
    std::cerr << record.reason << (record.reason.back() == '\n' ? "" : "\n");
  }
  if (options.no_report || record.dir.empty()) return record.code;
  try {
    const std::filesystem::path file = writeReport(record.dir, record.code);
    if (!options.json && !options.quiet) std::cout << "report: " << file.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "taskframe: warning: no report: " << e.what() << "\n";
  }
  return record.code;
}

}  // namespace taskframe::app
