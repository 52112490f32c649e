# Micro-benchmarks of the per-sample work (Google Benchmark); the system
# benchmarks are `windpitch bench` and scripts/bench.
find_package(benchmark REQUIRED)
add_executable(windpitch_micro_benchmarks micro_benchmarks.cpp)
target_compile_definitions(windpitch_micro_benchmarks PRIVATE WINDPITCH_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(windpitch_micro_benchmarks PRIVATE windpitch_study benchmark::benchmark windpitch_warnings)
