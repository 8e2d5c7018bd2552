# `cmake --install build --prefix P`: the shared libraries (versioned), the public headers, the
# CMake package (find_package(taskframe CONFIG): taskframe::core, taskframe::sim), pkg-config
# files (taskframe, taskframe-sim) and the `taskframe` executable. taskframe/yaml/reader.hpp is
# the readers' own tool and stays out: no installed header includes yaml-cpp.
include(CMakePackageConfigHelpers)

set(TASKFRAME_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/taskframe)

install(TARGETS taskframe_core taskframe_sim EXPORT taskframe-targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS taskframe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/taskframe sim/include/taskframe
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} REGEX "/yaml/reader\\.hpp$" EXCLUDE
  REGEX "/symbolic$" EXCLUDE)  # the command line's closed forms (GiNaC), not installed
install(FILES ${PROJECT_BINARY_DIR}/include/taskframe/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/taskframe)

install(EXPORT taskframe-targets NAMESPACE taskframe:: DESTINATION ${TASKFRAME_CMAKE_DIR})
configure_package_config_file(cmake/taskframe-config.cmake.in
  ${PROJECT_BINARY_DIR}/taskframe-config.cmake INSTALL_DESTINATION ${TASKFRAME_CMAKE_DIR})
# 0.x: a new minor version may break the interface, so only the same MAJOR.MINOR is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/taskframe-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/taskframe-config.cmake
              ${PROJECT_BINARY_DIR}/taskframe-config-version.cmake
  DESTINATION ${TASKFRAME_CMAKE_DIR})

# pkg-config: the prefix is found from the .pc file's own place, so any --prefix works.
file(RELATIVE_PATH TASKFRAME_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
foreach(pc taskframe taskframe-sim)
  configure_file(cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
