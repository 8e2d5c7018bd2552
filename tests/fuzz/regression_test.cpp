// Replays every input under tests/fuzz/inputs/<target>/ through the fuzz targets' entry
// (fuzz/fuzz_entry.cpp): the inputs that once crashed a reader, hung it or made it throw
// something other than a positioned SpecError, kept so that the normal suite (and its ASan +
// UBSan build) catches a regression without a fuzzer.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_entry.hpp"

namespace fs = std::filesystem;

TEST_CASE("Every saved fuzz input is accepted or refused with a position") {
  const fs::path inputs = fs::path(TASKFRAME_SOURCE_DIR) / "tests" / "fuzz" / "inputs";
  int replayed = 0;
  for (const auto& dir : fs::directory_iterator(inputs)) {
    if (!dir.is_directory()) continue;
    taskframe::fuzz::Target target{};
    INFO("folder " << dir.path().filename().string());
    REQUIRE(taskframe::fuzz::targetNamed(dir.path().filename().string(), target));
    for (const auto& file : fs::directory_iterator(dir.path())) {
      std::ifstream in(file.path(), std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      const std::string data = bytes.str();
      INFO("input " << file.path().string());
      CHECK_NOTHROW(taskframe::fuzz::feed(
          target, reinterpret_cast<const std::uint8_t*>(data.data()), data.size()));
      ++replayed;
    }
  }
  CHECK(replayed > 0);
}
