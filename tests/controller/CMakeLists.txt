add_executable(closed_loop_dds_test closed_loop_dds_test.cpp)
target_compile_definitions(closed_loop_dds_test PRIVATE WINDPITCH_PATH="$<TARGET_FILE:windpitch>"
                                                        WINDPITCH_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(closed_loop_dds_test PRIVATE windpitch_study windpitch_bus windpitch_test_common nlohmann_json::nlohmann_json
                                                   GTest::gtest_main windpitch_warnings)
add_dependencies(closed_loop_dds_test windpitch)
gtest_discover_tests(closed_loop_dds_test PROPERTIES LABELS "multiprocess" TIMEOUT 400)
