#pragma once
// Eigen numbers → exact GiNaC matrices (symbolic::exactNumber entry by entry), and names.
#include <ginac/ginac.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <string_view>

#include "taskframe/symbolic/variables.hpp"

namespace taskframe::symbolic {

inline GiNaC::matrix exactMatrix(const Eigen::Matrix3d& m) {
  GiNaC::matrix out(3, 3);
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) out(a, b) = exactNumber(m(a, b));
  }
  return out;
}

inline GiNaC::matrix exactVector(const Eigen::Vector3d& v) {
  GiNaC::matrix out(3, 1);
  for (int a = 0; a < 3; ++a) out(a, 0) = exactNumber(v[a]);
  return out;
}

/// The pieces one after the other (with append: GCC 12 warns falsely about a chain of
/// std::string operator+, -Wrestrict).
inline std::string joined(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (std::string_view p : pieces) out.append(p);
  return out;
}

}  // namespace taskframe::symbolic
