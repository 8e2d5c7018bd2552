#pragma once
/// @file Runs the built `taskframe` command line from a test and captures what it printed.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace taskframe::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs the taskframe binary with `arguments` (already shell-quoted), no standard input.
inline CliResult runTaskframe(const std::string& arguments) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("taskframe-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string command = std::string("'") + TASKFRAME_BINARY + "' " + arguments + " > '" +
                              (dir / "out").string() + "' 2> '" + (dir / "err").string() +
                              "' < /dev/null";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace taskframe::testing
