# A program that takes the pitch laws and nothing else of windpitch: core/ and
# control/ only, no plant, no study, no bus, no DDS. Configured and built on
# its own by law_alone_test.py, so that a law that needed the simulator would
# not link.
cmake_minimum_required(VERSION 3.20)
project(windpitch_law_alone LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(WINDPITCH_BUILD_TESTS OFF)
set(WINDPITCH_SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "the windpitch checkout")
set(WINDPITCH_SOURCE_CONFIG_DIR "${WINDPITCH_SOURCE}/config")

find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(windpitch_warnings INTERFACE)

add_subdirectory(${WINDPITCH_SOURCE}/core core)
add_subdirectory(${WINDPITCH_SOURCE}/control control)
add_executable(one_mnacc_step one_mnacc_step.cpp)
target_compile_definitions(one_mnacc_step PRIVATE WINDPITCH_CONFIG_DIR="${WINDPITCH_SOURCE_CONFIG_DIR}")
target_link_libraries(one_mnacc_step PRIVATE windpitch_control)
