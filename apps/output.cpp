#include <fstream>
#include <iostream>

#include "commands.hpp"

namespace taskframe::app {

std::filesystem::path outputDir(const RunOptions& options, const std::string& name) {
  const std::filesystem::path dir =
      options.out_dir.empty() ? std::filesystem::path("out") / name : options.out_dir;
  std::filesystem::create_directories(dir);
  return dir;
}

int exitCodeOf(const std::function<int()>& body) {
  try {
    return body();
  } catch (const yaml::SpecError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "taskframe: error: " << e.what() << "\n";
    return kExitRunFailed;
  }
}

void writeSummary(const RunOptions& options, const std::filesystem::path& dir,
                  const Json& summary) {
  const std::string text = summary.dump();
  std::ofstream(dir / "summary.json") << text << "\n";
  if (options.json) std::cout << text << "\n";
}

}  // namespace taskframe::app
