# Tests at three levels (see tests/README.md): unit tests of the pure
# libraries, tests of the bus through its public API, and multi-process tests,
# each on its own DDS domain so that ctest may run them in parallel.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(windpitch_test_common STATIC common/child_process.cpp)
target_include_directories(windpitch_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(windpitch_test_common PUBLIC windpitch_msg PRIVATE windpitch_warnings)

add_subdirectory(bus)
