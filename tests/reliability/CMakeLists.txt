add_executable(stranger_test stranger_test.cpp)
target_compile_definitions(stranger_test PRIVATE WINDPITCH_PATH="$<TARGET_FILE:windpitch>"
                                                 WINDPITCH_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(stranger_test PRIVATE windpitch_study windpitch_bus windpitch_test_common
                                            nlohmann_json::nlohmann_json GTest::gtest_main windpitch_warnings)
add_dependencies(stranger_test windpitch)
# Lockstep as fast as the loop goes, with a monitor that judges a sample
# without its controller state after 200 ms (SampleJoin::kStateWait): beside
# a browser test on 2 cores it was starved longer than that (CI). Alone.
gtest_discover_tests(stranger_test PROPERTIES LABELS "multiprocess" TIMEOUT 300 RUN_SERIAL TRUE)

add_executable(ownership_writer ownership_writer.cpp)
target_link_libraries(ownership_writer PRIVATE windpitch_services_common windpitch_warnings)
add_executable(vendor_ownership_test vendor_ownership_test.cpp)
target_compile_definitions(vendor_ownership_test PRIVATE OWNERSHIP_WRITER_PATH="$<TARGET_FILE:ownership_writer>")
target_link_libraries(vendor_ownership_test PRIVATE windpitch_bus windpitch_test_common GTest::gtest_main
                                                    windpitch_warnings)
add_dependencies(vendor_ownership_test ownership_writer)
gtest_discover_tests(vendor_ownership_test PROPERTIES LABELS "multiprocess" TIMEOUT 60 RUN_SERIAL TRUE)
