cmake_minimum_required(VERSION 3.20)
project(windpitch VERSION 0.1.0 DESCRIPTION "Fault-tolerant wind turbine pitch control over DDS" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries also go into libwindpitch_discon.so.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(WINDPITCH_WERROR "Treat warnings in windpitch's own code as errors" OFF)
option(WINDPITCH_BUILD_TESTS "Build the test suite" ON)
# Only the pure libraries, the services' parts that need no DDS, and their
# tests (no DDS vendor at all): the sanitizer and fuzzing builds of
# tests/sanitize, with clang and WINDPITCH_SANITIZE ("address,undefined" or
# "thread"); WINDPITCH_FUZZ adds the libFuzzer targets of tests/fuzz.
option(WINDPITCH_LIBRARIES_ONLY "Build only what needs no DDS vendor" OFF)
set(WINDPITCH_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
option(WINDPITCH_FUZZ "Build the libFuzzer targets (clang, with WINDPITCH_SANITIZE)" OFF)
if(WINDPITCH_SANITIZE)
  add_compile_options(-fsanitize=${WINDPITCH_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${WINDPITCH_SANITIZE})
endif()
if(WINDPITCH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage of the libraries guides the fuzzer
  add_link_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(NOT WINDPITCH_LIBRARIES_ONLY)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  find_package(CycloneDDS 0.10 REQUIRED)
  find_package(CLI11 REQUIRED)
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Warnings for windpitch's own code (generated code gets the vendors' defaults).
add_library(windpitch_warnings INTERFACE)
target_compile_options(windpitch_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                                    $<$<BOOL:${WINDPITCH_WERROR}>:-Werror>)

include(cmake/install_layout.cmake)
# Where the shipped config/ lives when running from the build tree.
set(WINDPITCH_SOURCE_CONFIG_DIR "${PROJECT_SOURCE_DIR}/config")

if(WINDPITCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(core)     # units, configuration files, the turbine's description, PM, statistics
add_subdirectory(idl)      # the topics: one IDL, generated for both vendors
if(NOT WINDPITCH_LIBRARIES_ONLY)
  add_subdirectory(bus)    # the vendor-neutral DDS layer
endif()
add_subdirectory(plant)    # the benchmark turbine simulated: a pure library
add_subdirectory(control)  # the pitch laws: a pure library, without the simulator
add_subdirectory(study)    # the laws on the simulated turbine: sim, Monte-Carlo, tuning
add_subdirectory(monitor)  # the monitor's checks: a pure library
add_subdirectory(messages) # the IDL's samples to and from the libraries' types, and their checks
if(WINDPITCH_LIBRARIES_ONLY)
  add_subdirectory(tests/sanitize)  # the services' parts without DDS, their tests, the fuzz targets
else()
  add_subdirectory(bench)     # micro-benchmarks, the raw DDS ping-pong
  add_subdirectory(discon)    # the Bladed-style DISCON interface: our laws for OpenFAST, any DISCON law on our plant
  add_subdirectory(services)  # the `windpitch` executable and its subcommands
  if(WINDPITCH_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
endif()

if(NOT WINDPITCH_LIBRARIES_ONLY)
  include(cmake/install.cmake)  # cmake --install, find_package(windpitch), cpack -G DEB
endif()
