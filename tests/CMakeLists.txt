find_package(Catch2 2 REQUIRED)
find_package(orocos_kdl REQUIRED)  # oracle for the dynamics tests
include(Catch)

add_library(taskframe_test_main OBJECT test_main.cpp)
target_link_libraries(taskframe_test_main PUBLIC Catch2::Catch2)

# One test program per folder of tests/, mirroring the source tree; every Catch2 test case is
# registered with CTest on its own.
set(TASKFRAME_SOURCE_DIR ${PROJECT_SOURCE_DIR})
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(test_${name} ${sources} $<TARGET_OBJECTS:taskframe_test_main>)
      target_link_libraries(test_${name} PRIVATE taskframe_sim Catch2::Catch2 ${orocos_kdl_LIBRARIES})
      target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
      target_compile_definitions(test_${name} PRIVATE
        TASKFRAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        TASKFRAME_BINARY="$<TARGET_FILE:taskframe>")
      add_dependencies(test_${name} taskframe)
      catch_discover_tests(test_${name} TEST_PREFIX "${name}: " WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    endif()
  endif()
endforeach()
