#pragma once
/// @file The fuzz targets' one entry (fuzz/, docs/reliability.md): an input goes to one reader,
/// which must accept it or refuse it with a yaml::SpecError; anything else (another exception, a
/// crash, a sanitizer report, a hang) is a finding. Shared by the libFuzzer programs
/// (TASKFRAME_FUZZ=ON, clang) and by the regression test that replays tests/fuzz/inputs/.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace taskframe::fuzz {

/// The readers under fuzzing; each name is also its folder under tests/fuzz/inputs/.
enum class Target {
  kRobot,
  kHybrid,
  kKinematic,
  kTimeScaling,
  kRegulation,
  kCampaign,
  kCsv,
  kUrdf,
};

/// The target of a name (`robot`, `hybrid`, …); false when there is none.
bool targetNamed(std::string_view name, Target& target);

/// Feeds `data` to the target's reader as a file in tasks/ (so relative robot paths of the seed
/// corpus resolve). Returns normally when the reader accepted or refused it with a SpecError.
void feed(Target target, const std::uint8_t* data, std::size_t size);

}  // namespace taskframe::fuzz
