#pragma once
// Numbers in the task readers' messages (private to src/task).
#include <sstream>
#include <string>

namespace taskframe::task {

/// `v` as text with up to 12 significant digits (0.4, not 0.400000000000000022).
inline std::string str(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

}  // namespace taskframe::task
