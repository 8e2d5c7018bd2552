// One libFuzzer program per reader: TASKFRAME_FUZZ_TARGET names the target (fuzz/CMakeLists.txt).
#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const taskframe::fuzz::Target target = [] {
    taskframe::fuzz::Target t{};
    taskframe::fuzz::targetNamed(TASKFRAME_FUZZ_TARGET, t);
    return t;
  }();
  taskframe::fuzz::feed(target, data, size);
  return 0;
}
