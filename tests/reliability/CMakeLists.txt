add_executable(stranger_test stranger_test.cpp)
target_compile_definitions(stranger_test PRIVATE WINDPITCH_PATH="$<TARGET_FILE:windpitch>"
                                                 WINDPITCH_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(stranger_test PRIVATE windpitch_study windpitch_bus windpitch_test_common
                                            nlohmann_json::nlohmann_json GTest::gtest_main windpitch_warnings)
add_dependencies(stranger_test windpitch)
gtest_discover_tests(stranger_test PROPERTIES LABELS "multiprocess" TIMEOUT 300)
