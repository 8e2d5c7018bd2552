find_package(Catch2 2 REQUIRED)
find_package(orocos_kdl REQUIRED)  # oracle for the dynamics tests
include(Catch)

add_library(taskframe_test_main OBJECT test_main.cpp)
target_link_libraries(taskframe_test_main PUBLIC Catch2::Catch2)
# tests/support/: helpers every test program links (the allocation counter).
add_library(taskframe_test_support OBJECT support/allocation_counter.cpp)
target_include_directories(taskframe_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# One test program per folder of tests/, mirroring the source tree; every Catch2 test case is
# registered with CTest on its own.
set(TASKFRAME_SOURCE_DIR ${PROJECT_SOURCE_DIR})
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND NOT name STREQUAL "support")
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(test_${name} ${sources} $<TARGET_OBJECTS:taskframe_test_main>
                                     $<TARGET_OBJECTS:taskframe_test_support>)
      target_link_libraries(test_${name} PRIVATE taskframe_sim yaml-cpp Catch2::Catch2 ${orocos_kdl_LIBRARIES})
      target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
      target_compile_definitions(test_${name} PRIVATE
        TASKFRAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        TASKFRAME_BINARY="$<TARGET_FILE:taskframe>")
      if(name STREQUAL "symbolic" OR name STREQUAL "cli")
        target_link_libraries(test_${name} PRIVATE taskframe_symbolic)  # GiNaC
      endif()
      add_dependencies(test_${name} taskframe)
      # [release-only] cases run Bullet for long (5 s and more in Release, ten times that under
      # the sanitizers, e.g. thousands of solver iterations): Release only. The code they
      # exercise runs under the sanitizers in the shorter cases.
      if(TASKFRAME_SANITIZE)
        set(test_spec TEST_SPEC "~[release-only]")
      else()
        set(test_spec "")
      endif()
      catch_discover_tests(test_${name} ${test_spec} TEST_PREFIX "${name}: "
                           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    endif()
  endif()
endforeach()

# catch_discover_tests registers each test case under its name, and CTest splits a name at ';':
# such a case would run nothing and still pass. No test case or section may have one.
add_test(NAME "tests: no semicolon in a test name"
         COMMAND sh -c "! grep -rnE '(TEST_CASE|SECTION)\\(\"[^\"]*;' ${CMAKE_CURRENT_SOURCE_DIR}")

# The URDF oracles (tests/dynamics/urdf_oracle_test.cpp): ROS's kdl_parser (a URDF as a KDL tree)
# and DART's URDF loader, Debian's libkdl-parser-dev, libdart-dev and libdart-utils-urdf-dev.
# (Debian's kdl_parser.pc requires ROS's pluginlib, which Debian does not ship: the library and
# header are found directly.)
if(TARGET test_dynamics)
  find_library(TASKFRAME_KDL_PARSER kdl_parser REQUIRED)
  find_path(TASKFRAME_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp REQUIRED)
  find_package(DART 6.12 REQUIRED CONFIG COMPONENTS utils-urdf)
  target_include_directories(test_dynamics PRIVATE ${TASKFRAME_KDL_PARSER_INCLUDE})
  target_link_libraries(test_dynamics PRIVATE ${TASKFRAME_KDL_PARSER} PkgConfig::URDFDOM dart
                                              dart-utils-urdf)
endif()
if(TARGET test_model)
  target_link_libraries(test_model PRIVATE PkgConfig::URDFDOM)  # limits read back with urdfdom
endif()

# The fuzz regression test replays saved inputs through the fuzz targets' entry (fuzz/).
if(TARGET test_fuzz)
  target_sources(test_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/fuzz_entry.cpp)
  target_include_directories(test_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
endif()

# The run report in a real browser (tests/report/browser_test.mjs): needs the report page's
# node_modules (cmake/report_template.cmake: Node.js and npm) and Debian's chromium.
find_program(TASKFRAME_CHROMIUM chromium)
if(TARGET test_report AND TASKFRAME_REPORT_NODE_MODULES AND TASKFRAME_CHROMIUM)
  add_test(NAME "report: browser"
    COMMAND ${TASKFRAME_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.mjs
            --test-program $<TARGET_FILE:test_report> --node-modules ${TASKFRAME_REPORT_NODE_MODULES}
            --chromium ${TASKFRAME_CHROMIUM} --out ${CMAKE_BINARY_DIR}/report-test)
  set_tests_properties("report: browser" PROPERTIES TIMEOUT 120)
elseif(TARGET test_report)
  message(WARNING "taskframe: no node/npm or chromium: the report's browser test is skipped")
endif()

# The one-node Slurm cluster the campaign tests run on (tests/campaign/slurm_cluster.sh): start it,
# run a job array and a job depending on it, stop, restart. A script: it needs no build. Skipped
# (reported as such) when Slurm or munge is not installed; one Slurm test at a time.
# Issue 13's envelope campaign, 20 of its 500 samples (a minute on two cores). Not under the
# sanitizers: the same runs are exercised there by the hybrid tests, 10x slower.
if(NOT TASKFRAME_SANITIZE)
  add_test(NAME "campaign: the envelope's CI subset"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign/envelope_subset_test.sh
            $<TARGET_FILE:taskframe> ${PROJECT_SOURCE_DIR})
  set_tests_properties("campaign: the envelope's CI subset" PROPERTIES TIMEOUT 600)
endif()

add_test(NAME "campaign: slurm cluster"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign/slurm_smoke_test.sh)
set_tests_properties("campaign: slurm cluster" PROPERTIES
  LABELS slurm TIMEOUT 180 RESOURCE_LOCK slurm SKIP_REGULAR_EXPRESSION "^skipped: ")

# `taskframe sweep --slurm` on that cluster: the collected results equal a local sweep's.
add_test(NAME "campaign: slurm sweep"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign/slurm_sweep_test.sh $<TARGET_FILE:taskframe>
          ${PROJECT_SOURCE_DIR})
set_tests_properties("campaign: slurm sweep" PROPERTIES
  LABELS slurm TIMEOUT 300 RESOURCE_LOCK slurm SKIP_REGULAR_EXPRESSION "^skipped: ")

# The Python package (tests/python/, pytest): in the build that has it (not the sanitizer build,
# see the top-level CMakeLists.txt).
if(TARGET taskframe_python)
  add_test(NAME "python: pytest"
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties("python: pytest" PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()

# The out-of-tree consumers in examples/, built against a staged `cmake --install` of this build
# and run (tests/examples.cmake). Not in the sanitizer build: its libraries need the sanitizer
# runtime, which a consumer's plain link does not bring.
if(NOT TASKFRAME_SANITIZE)
  add_test(NAME "examples: installed package"
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
            -DSTAGE=${PROJECT_BINARY_DIR}/examples-test -DPYTHON=${Python3_EXECUTABLE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/examples.cmake)
  set_tests_properties("examples: installed package" PROPERTIES TIMEOUT 600)
endif()

# Every key of the hybrid schema, one bad value at a time: `check` and `run` refuse it alike, at
# the key's line or an enclosing one (tests/task/schema_walk.py). A behaviour test of the CLI,
# run in the plain build only (it starts some 600 processes).
if(NOT TASKFRAME_SANITIZE)
  add_test(NAME "task: check and run agree on every key of the hybrid schema"
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/task/schema_walk.py $<TARGET_FILE:taskframe>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties("task: check and run agree on every key of the hybrid schema"
    PROPERTIES TIMEOUT 300)
endif()
