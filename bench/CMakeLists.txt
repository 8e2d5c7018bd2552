find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)  # the peer the dynamics benchmarks are measured against

# One benchmark program per source file in bench/.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE taskframe_sim yaml-cpp benchmark::benchmark ${orocos_kdl_LIBRARIES})
  target_include_directories(${name} PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_compile_definitions(${name} PRIVATE TASKFRAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TASKFRAME_BINARY="$<TARGET_FILE:taskframe>")
  add_dependencies(${name} taskframe)
  if(name STREQUAL "urdf_bench")  # against kdl_parser + KDL and DART, as tests/dynamics does
    find_library(TASKFRAME_KDL_PARSER kdl_parser REQUIRED)  # not by pkg-config: tests/CMakeLists.txt
    find_path(TASKFRAME_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp REQUIRED)
    find_package(DART 6.12 REQUIRED CONFIG COMPONENTS utils-urdf)
    target_include_directories(${name} PRIVATE ${TASKFRAME_KDL_PARSER_INCLUDE})
    target_link_libraries(${name} PRIVATE ${TASKFRAME_KDL_PARSER} dart dart-utils-urdf)
  endif()
  if(name STREQUAL "symbolic_bench")
    target_link_libraries(${name} PRIVATE taskframe_symbolic)  # GiNaC
  endif()
endforeach()
