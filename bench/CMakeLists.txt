# The raw DDS ping-pong `windpitch bench loop` compares the loop with: the
# vendors' own APIs and the IDL's generated types, no bus.
add_executable(windpitch_raw_pingpong raw_pingpong.cpp)
target_include_directories(windpitch_raw_pingpong PRIVATE ${CMAKE_BINARY_DIR}/idl/generated)
target_link_libraries(windpitch_raw_pingpong PRIVATE windpitch_types_fastdds windpitch_types_cyclonedds windpitch_core
                                                     windpitch_warnings)

# What `windpitch bench` measures (loop, jitter, farm, wakeup): the runs, the
# child processes they start and what they read of them. A library over the
# services' common parts (options, progress, stop on Ctrl-C); the CLI is
# services/bench.
add_library(windpitch_bench STATIC src/bench_farm.cpp src/bench_jitter.cpp src/bench_loop.cpp src/bench_process.cpp)
target_include_directories(windpitch_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(windpitch_bench PUBLIC windpitch_services_common nlohmann_json::nlohmann_json
                                      PRIVATE windpitch_core windpitch_warnings)
# `windpitch bench loop` runs the raw DDS ping-pong above (WINDPITCH_RAW_PINGPONG overrides).
target_compile_definitions(windpitch_bench PRIVATE WINDPITCH_RAW_PINGPONG="$<TARGET_FILE:windpitch_raw_pingpong>")
add_dependencies(windpitch_bench windpitch_raw_pingpong)

# Micro-benchmarks of the per-sample work (Google Benchmark): a developer's
# tool, built with the tests (scripts/build; not in the image).
if(WINDPITCH_BUILD_TESTS)
  find_package(benchmark REQUIRED)
  add_executable(windpitch_micro_benchmarks micro_benchmarks.cpp)
  target_compile_definitions(windpitch_micro_benchmarks PRIVATE WINDPITCH_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  target_link_libraries(windpitch_micro_benchmarks PRIVATE windpitch_study benchmark::benchmark windpitch_warnings)
endif()
