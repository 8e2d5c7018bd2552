#include "json.hpp"

#include <cmath>
#include <cstdio>

namespace taskframe::app {

Json::Json(const Eigen::VectorXd& v) : value_(Array{}) {
  auto& a = std::get<Array>(value_);
  for (int i = 0; i < v.size(); ++i) a.emplace_back(v[i]);
}

Json Json::rows(const Eigen::MatrixXd& m) {
  Array out;
  for (int i = 0; i < m.rows(); ++i) out.emplace_back(Eigen::VectorXd(m.row(i).transpose()));
  return Json(std::move(out));
}

Json& Json::operator[](const std::string& key) {
  if (!std::holds_alternative<Object>(value_)) value_ = Object{};
  auto& o = std::get<Object>(value_);
  for (auto& [k, v] : o) {
    if (k == key) return v;
  }
  o.emplace_back(key, Json());
  return o.back().second;
}

void Json::push(Json value) {
  if (!std::holds_alternative<Array>(value_)) value_ = Array{};
  std::get<Array>(value_).push_back(std::move(value));
}

std::string Json::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  return out;
}

namespace {

void writeString(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace

void Json::write(std::string& out, int indent, int depth) const {
  // (built with append: GCC 12 warns falsely about operator+ here, -Wrestrict)
  std::string pad, end_pad;
  if (indent > 0) {
    pad.append(1, '\n').append(static_cast<size_t>((depth + 1) * indent), ' ');
    end_pad.append(1, '\n').append(static_cast<size_t>(depth * indent), ' ');
  }
  if (std::holds_alternative<std::nullptr_t>(value_)) {
    out += "null";
  } else if (const bool* b = std::get_if<bool>(&value_)) {
    out += *b ? "true" : "false";
  } else if (const double* d = std::get_if<double>(&value_)) {
    if (!std::isfinite(*d)) {
      out += "null";
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", *d);
      out += buf;
    }
  } else if (const std::string* s = std::get_if<std::string>(&value_)) {
    writeString(out, *s);
  } else if (const Array* a = std::get_if<Array>(&value_)) {
    // Arrays of numbers stay on one line.
    bool flat = true;
    for (const Json& v : *a) flat = flat && std::holds_alternative<double>(v.value_);
    out += '[';
    for (size_t i = 0; i < a->size(); ++i) {
      if (i) out += flat ? ", " : ",";
      if (!flat) out += pad;
      (*a)[i].write(out, indent, depth + 1);
    }
    if (!flat && !a->empty()) out += end_pad;
    out += ']';
  } else {
    const Object& o = std::get<Object>(value_);
    out += '{';
    for (size_t i = 0; i < o.size(); ++i) {
      if (i) out += ',';
      out += pad;
      writeString(out, o[i].first);
      out += indent > 0 ? ": " : ":";
      o[i].second.write(out, indent, depth + 1);
    }
    if (!o.empty()) out += end_pad;
    out += '}';
  }
}

}  // namespace taskframe::app
