# The raw DDS ping-pong `windpitch bench loop` compares the loop with: the
# vendors' own APIs and the IDL's generated types, no bus.
add_executable(windpitch_raw_pingpong raw_pingpong.cpp)
target_include_directories(windpitch_raw_pingpong PRIVATE ${CMAKE_BINARY_DIR}/idl/generated)
target_link_libraries(windpitch_raw_pingpong PRIVATE windpitch_types_fastdds windpitch_types_cyclonedds windpitch_core
                                                     windpitch_warnings)

# Micro-benchmarks of the per-sample work (Google Benchmark): a developer's
# tool, built with the tests (scripts/build; not in the image).
if(WINDPITCH_BUILD_TESTS)
  find_package(benchmark REQUIRED)
  add_executable(windpitch_micro_benchmarks micro_benchmarks.cpp)
  target_compile_definitions(windpitch_micro_benchmarks PRIVATE WINDPITCH_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  target_link_libraries(windpitch_micro_benchmarks PRIVATE windpitch_study benchmark::benchmark windpitch_warnings)
endif()
