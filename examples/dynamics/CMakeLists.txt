# A program of your own that uses the installed taskframe library: the dynamics of a robot file.
#   cmake -S examples/dynamics -B build-example -DCMAKE_PREFIX_PATH=<taskframe's install prefix>
#   cmake --build build-example && build-example/robot_dynamics tasks/robots/ur5e.yaml 0 -1.57 1.57 0 0 0
cmake_minimum_required(VERSION 3.25)
project(taskframe_dynamics_example LANGUAGES CXX)

find_package(taskframe 0.1 CONFIG REQUIRED)

add_executable(robot_dynamics main.cpp)
target_compile_features(robot_dynamics PRIVATE cxx_std_20)
target_link_libraries(robot_dynamics PRIVATE taskframe::core)
