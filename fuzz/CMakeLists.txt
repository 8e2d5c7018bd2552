# Fuzz targets (TASKFRAME_FUZZ=ON, clang with libFuzzer: Debian's clang-14 and libfuzzer-14-dev;
# docs/reliability.md): one program per reader, in the sanitizer build (AddressSanitizer and
# UBSan), the core library and the entry instrumented for coverage. scripts/fuzz.sh builds and
# runs them; CI builds them with its sanitizer suite.
set(fuzz_targets robot hybrid kinematic time-scaling regulation campaign csv urdf)
# The entry (every reader behind one function) compiled once; each program adds its target's name.
add_library(fuzz_entry OBJECT fuzz_entry.cpp)
target_compile_definitions(fuzz_entry PRIVATE TASKFRAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(fuzz_entry PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(fuzz_entry PUBLIC taskframe_core yaml-cpp)  # the entry reads YAML
foreach(target ${fuzz_targets})
  string(REPLACE "-" "_" name ${target})
  add_executable(fuzz_${name} fuzz_target.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE TASKFRAME_FUZZ_TARGET="${target}")
  target_link_libraries(fuzz_${name} PRIVATE fuzz_entry)  # its object and usage requirements
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
