add_executable(monitor_service_test monitor_service_test.cpp)
target_compile_definitions(monitor_service_test PRIVATE WINDPITCH_PATH="$<TARGET_FILE:windpitch>")
target_link_libraries(monitor_service_test PRIVATE windpitch_bus windpitch_test_common nlohmann_json::nlohmann_json
                                                   GTest::gtest_main windpitch_warnings)
add_dependencies(monitor_service_test windpitch)
gtest_discover_tests(monitor_service_test PROPERTIES LABELS "multiprocess" TIMEOUT 120)
