#pragma once
/// @file The one error type every reader throws: a message with the file, line and column it is
/// about, printed as `FILE:LINE:COL: error: message` (the command line exits 2 with it).

#include <stdexcept>
#include <string>

namespace taskframe::yaml {

/// A position in a text file; line and column are 1-based, 0 when unknown.
struct Mark {
  std::string file;
  int line = 0;
  int column = 0;
};

class SpecError : public std::runtime_error {
 public:
  SpecError(Mark mark, std::string message);

  const Mark& mark() const { return mark_; }
  /// The message alone, without the position.
  const std::string& message() const { return message_; }

 private:
  Mark mark_;
  std::string message_;
};

}  // namespace taskframe::yaml
