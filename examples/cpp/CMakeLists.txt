# A program using the installed tpdnet library: cmake -S examples/cpp -B b -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(tpdnet_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tpdnet 0.1 REQUIRED)
add_executable(keff_of_scene keff_of_scene.cpp)
target_link_libraries(keff_of_scene PRIVATE tpdnet::tpdnet)
