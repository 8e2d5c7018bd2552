// Decimation of log.csv for the run report (docs/report.md, "What the page holds").
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "report.hpp"

namespace taskframe::app {
namespace {

/// The line starts of `text` (without the trailing empty line).
std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty()) lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

/// Splits at commas (log files have no quoted fields; a quoted field is kept whole anyway).
void splitFields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  bool quoted = false;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i < line.size() && line[i] == '"') quoted = !quoted;
    if (i == line.size() || (line[i] == ',' && !quoted)) {
      fields.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
}

/// Parses `field` as a number (empty: NaN); false when it is text.
bool parseNumber(std::string_view field, double& value) {
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
  if (field.empty()) {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const std::string s(field);
  char* end = nullptr;
  errno = 0;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

DecimatedLog decimateLog(std::string_view csv, std::size_t max_rows) {
  DecimatedLog out;
  const std::vector<std::string_view> lines = splitLines(csv);
  if (lines.empty()) return out;
  const std::size_t rows = lines.size() - 1;
  out.rows = rows;
  if (rows <= max_rows || max_rows < 2) {
    out.kept = rows;
    for (std::string_view line : lines) (out.csv += line) += '\n';
    return out;
  }

  std::vector<std::string_view> header, fields, previous;
  splitFields(lines[0], header);
  const std::size_t columns = header.size();
  std::vector<char> keep(rows, 0);
  // Per column: numeric so far, index and value of the minimum and the maximum.
  std::vector<char> numeric(columns, 1);
  std::vector<std::size_t> i_min(columns, 0), i_max(columns, 0);
  std::vector<double> v_min(columns, std::numeric_limits<double>::infinity());
  std::vector<double> v_max(columns, -std::numeric_limits<double>::infinity());
  // The extremes and text changes add rows; the stride leaves room for them.
  const std::size_t stride = (rows + max_rows - 1) / max_rows;
  for (std::size_t r = 0; r < rows; ++r) {
    splitFields(lines[r + 1], fields);
    if (r % stride == 0) keep[r] = 1;
    for (std::size_t c = 0; c < columns && c < fields.size(); ++c) {
      double v = 0;
      if (!parseNumber(fields[c], v)) {
        numeric[c] = 0;
        if (r > 0 && c < previous.size() && fields[c] != previous[c]) keep[r - 1] = keep[r] = 1;
        continue;
      }
      if (std::isfinite(v) && v < v_min[c]) v_min[c] = v, i_min[c] = r;
      if (std::isfinite(v) && v > v_max[c]) v_max[c] = v, i_max[c] = r;
    }
    previous = fields;
  }
  for (std::size_t c = 0; c < columns; ++c) {
    if (!numeric[c] || !std::isfinite(v_min[c])) continue;
    keep[i_min[c]] = keep[i_max[c]] = 1;
  }
  keep.front() = keep.back() = 1;

  (out.csv += lines[0]) += '\n';
  for (std::size_t r = 0; r < rows; ++r) {
    if (!keep[r]) continue;
    (out.csv += lines[r + 1]) += '\n';
    ++out.kept;
  }
  return out;
}

}  // namespace taskframe::app
