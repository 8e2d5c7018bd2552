#pragma once
/// @file A small JSON value for the command line's summaries (ordered keys, finite numbers;
/// non-finite numbers are written as null).

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace taskframe::app {

class Json {
 public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() : value_(nullptr) {}
  Json(std::nullptr_t) : value_(nullptr) {}
  Json(bool b) : value_(b) {}
  Json(double d) : value_(d) {}
  Json(int i) : value_(static_cast<double>(i)) {}
  Json(const char* s) : value_(std::string(s)) {}
  Json(std::string s) : value_(std::move(s)) {}
  Json(Array a) : value_(std::move(a)) {}
  Json(const Eigen::VectorXd& v);
  /// A matrix as a list of rows.
  static Json rows(const Eigen::MatrixXd& m);
  static Json object() { return Json(Object{}); }

  /// Adds or replaces a key of an object (keeps insertion order).
  Json& operator[](const std::string& key);
  void push(Json value);

  std::string dump(int indent = 2) const;

 private:
  explicit Json(Object o) : value_(std::move(o)) {}
  void write(std::string& out, int indent, int depth) const;
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> value_;
};

}  // namespace taskframe::app
