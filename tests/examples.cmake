# Installs the build into a staging prefix and builds and runs the consumers of examples/ against
# it, as a user of the installed package would (issue 18): find_package(taskframe CONFIG) for the
# CMake projects, pkg-config for the same dynamics program compiled by hand, and the installed
# Python package. Run by ctest: cmake -DBUILD=… -DSOURCE=… -DSTAGE=… [-DPYTHON=…] -P tests/examples.cmake
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("$ ${ARGN}\n${out}${err}")
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code})")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${STAGE})
set(prefix ${STAGE}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})

# Nothing installed includes yaml-cpp (the public headers are yaml-free).
file(GLOB_RECURSE headers ${prefix}/include/taskframe/*.hpp)
foreach(h ${headers})
  file(STRINGS ${h} yaml_includes REGEX "#include [<\"](yaml-cpp/|taskframe/yaml/reader.hpp)")
  if(yaml_includes)
    message(FATAL_ERROR "${h} includes yaml-cpp: ${yaml_includes}")
  endif()
endforeach()

foreach(example dynamics embedded_loop)
  run(${CMAKE_COMMAND} -S ${SOURCE}/examples/${example} -B ${STAGE}/${example}
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
  run(${CMAKE_COMMAND} --build ${STAGE}/${example})
endforeach()

set(ur5e ${SOURCE}/tasks/robots/ur5e.yaml)
run(${STAGE}/dynamics/robot_dynamics ${ur5e} 0 -1.5708 1.5708 -1.5708 -1.5708 0)
if(NOT output MATCHES "M\\(q\\)" OR NOT output MATCHES "T_base_tool")
  message(FATAL_ERROR "robot_dynamics printed no M(q) or tool pose")
endif()
run(${STAGE}/embedded_loop/hybrid_driver ${SOURCE}/tasks/cylinder_slide.yaml 1.0)
if(NOT output MATCHES " 0 allocations")
  message(FATAL_ERROR "the embedded loop allocated")
endif()

# pkg-config: the same dynamics program, compiled by hand.
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
run(${PKG_CONFIG} --cflags --libs taskframe)
string(STRIP "${output}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
run(c++ -std=c++20 -O1 ${SOURCE}/examples/dynamics/main.cpp ${flags} -Wl,-rpath,${prefix}/lib
    -o ${STAGE}/robot_dynamics_pkgconfig)
run(${STAGE}/robot_dynamics_pkgconfig ${ur5e} 0 0 0 0 0 0)

# The installed executable and Python package.
run(${prefix}/bin/taskframe --version)
file(GLOB python_dir LIST_DIRECTORIES true ${prefix}/lib/python3*/dist-packages)
if(PYTHON AND python_dir)
  file(WRITE ${STAGE}/installed_package.py "
import taskframe
robot = taskframe.Robot('${ur5e}')
assert robot.dof == 6 and robot.mass_matrix([0.0] * 6).shape == (6, 6)
assert taskframe.executable().startswith('${prefix}/')
print(taskframe.__version__, robot.name, taskframe.check('${ur5e}').splitlines()[0])
")
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${python_dir} ${PYTHON} ${STAGE}/installed_package.py)
endif()
