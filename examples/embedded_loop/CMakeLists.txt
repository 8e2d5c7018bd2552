# The hybrid controller of a task file inside your own 1 kHz loop, without the simulator: the
# shape of a real robot driver (control::HybridLoop, installed taskframe::core).
#   cmake -S examples/embedded_loop -B build-loop -DCMAKE_PREFIX_PATH=<taskframe's install prefix>
#   cmake --build build-loop && build-loop/hybrid_driver tasks/cylinder_slide.yaml
cmake_minimum_required(VERSION 3.25)
project(taskframe_embedded_loop_example LANGUAGES CXX)

find_package(taskframe 0.1 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_executable(hybrid_driver main.cpp)
target_compile_features(hybrid_driver PRIVATE cxx_std_20)
target_link_libraries(hybrid_driver PRIVATE taskframe::core Threads::Threads)
