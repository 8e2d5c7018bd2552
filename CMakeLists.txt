cmake_minimum_required(VERSION 3.25)
project(taskframe VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TASKFRAME_WERROR "Treat warnings as errors" OFF)
option(TASKFRAME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TASKFRAME_BENCH "Build the benchmarks in bench/" ON)
option(TASKFRAME_FUZZ "Also build the fuzz targets in fuzz/ (clang, libFuzzer; implies the sanitizers)" OFF)

add_compile_options(-Wall -Wextra)
if(TASKFRAME_WERROR)
  add_compile_options(-Werror)
endif()
if(TASKFRAME_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TASKFRAME_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  # The sanitizers make a memory or arithmetic error a finding; the same build runs the suite.
  set(TASKFRAME_SANITIZE ON)
endif()
if(TASKFRAME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 reports false "maybe uninitialized" warnings in libstdc++'s <regex> (pulled in by
  # Catch2) when ASan instruments it; the Release build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  # -O1 -g1 (after the build type's flags, so they win): ASan's usual level, with line tables for
  # its reports; it compiles in 60 % of the time of -O2 -g (measured on the six largest files).
  add_compile_options(-O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# All dependencies are Debian packages (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's normal quantile (campaign designs)
find_package(PkgConfig REQUIRED)
# Debian's bullet-float64 module links the double-precision libraries and defines
# BT_USE_DOUBLE_PRECISION (a plain find_package(Bullet) would give single precision).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# URDF robots: Debian's urdfdom (liburdfdom-dev), its XML parser TinyXML (for line numbers) and
# console_bridge (urdfdom's error messages), all through pkg-config.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml console_bridge)

# The libraries are shared and versioned (the installed package, cmake/install.cmake). Calls
# inside a library bind locally (-fno-semantic-interposition), as they would in a static one.
option(BUILD_SHARED_LIBS "Build taskframe_core and taskframe_sim as shared libraries" ON)
include(GNUInstallDirs)
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/taskframe/version.hpp @ONLY)

# The library: no Bullet, no I/O beyond the YAML readers. yaml-cpp is private: no public
# header includes it except taskframe/yaml/reader.hpp, which is not installed.
file(GLOB_RECURSE taskframe_sources CONFIGURE_DEPENDS src/*.cpp)
list(FILTER taskframe_sources EXCLUDE REGEX "/src/symbolic/")
add_library(taskframe_core ${taskframe_sources})
add_library(taskframe::core ALIAS taskframe_core)
target_include_directories(taskframe_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_link_libraries(taskframe_core PUBLIC Eigen3::Eigen
                                     PRIVATE yaml-cpp Boost::headers PkgConfig::URDFDOM)
if(TASKFRAME_FUZZ)
  # Coverage for libFuzzer in the library the targets read with; the tests that link it run the
  # counters too (the sanitizer runtime defines their callbacks).
  target_compile_options(taskframe_core PRIVATE -fsanitize=fuzzer-no-link)
  add_subdirectory(fuzz)
endif()

# Symbolic dynamics (closed forms with GiNaC), apart so that the core does not need GiNaC.
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
file(GLOB_RECURSE taskframe_symbolic_sources CONFIGURE_DEPENDS src/symbolic/*.cpp)
# Static: a part of the command line, not of the installed package (its headers need GiNaC).
add_library(taskframe_symbolic STATIC ${taskframe_symbolic_sources})
target_include_directories(taskframe_symbolic PRIVATE src/symbolic)
target_link_libraries(taskframe_symbolic PUBLIC taskframe_core PkgConfig::GINAC)

# The Bullet backend: the plant.
file(GLOB_RECURSE taskframe_sim_sources CONFIGURE_DEPENDS sim/*.cpp)
add_library(taskframe_sim ${taskframe_sim_sources})
add_library(taskframe::sim ALIAS taskframe_sim)
target_include_directories(taskframe_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/sim/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(taskframe_sim PUBLIC taskframe_core PkgConfig::BULLET)

foreach(lib taskframe_core taskframe_sim)
  string(REPLACE "taskframe_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} EXPORT_NAME ${export_name}
    INSTALL_RPATH "$ORIGIN")
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

# The command line (reads YAML itself to dispatch on `kind:`).
file(GLOB_RECURSE taskframe_app_sources CONFIGURE_DEPENDS apps/*.cpp)
add_executable(taskframe ${taskframe_app_sources})
target_link_libraries(taskframe PRIVATE taskframe_sim taskframe_symbolic CLI11::CLI11 yaml-cpp)
file(RELATIVE_PATH bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(taskframe PROPERTIES INSTALL_RPATH "$ORIGIN/${bin_to_lib}")
include(cmake/embed_schemas.cmake)  # schema/*.schema.json for `taskframe schema`
include(cmake/report_template.cmake)  # the run report page, embedded (docs/report.md)

include(cmake/install.cmake)  # `cmake --install`: libraries, headers, CMake package, pkg-config

# The Python package (python/). Not in the sanitizer build: an instrumented extension would need
# the ASan runtime preloaded into an uninstrumented python3; the C++ it wraps is tested there.
option(TASKFRAME_PYTHON "Build the Python package taskframe (pybind11)" ON)
if(TASKFRAME_PYTHON AND NOT TASKFRAME_SANITIZE)
  # pybind11, NumPy, pytest and matplotlib are Debian's packages (scripts/setup.sh): Debian's
  # python3 then, not one that comes first on PATH, unless -DPython3_EXECUTABLE says otherwise.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(python)
endif()

enable_testing()
add_subdirectory(tests)
if(TASKFRAME_BENCH)
  add_subdirectory(bench)
endif()
