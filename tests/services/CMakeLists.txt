# The services' parts that need no DDS, tested alone (and under the
# sanitizers, tests/sanitize): the monitor's alarm journal (a thread of its
# own), the console's state (shared with its web threads) and its request
# parsing (text from anyone), and who may use the console (services/parts.cmake).
add_executable(service_parts_test journal_test.cpp console_requests_test.cpp console_state_test.cpp console_access_test.cpp)
target_link_libraries(service_parts_test PRIVATE windpitch_monitor_journal windpitch_console_parts windpitch_plant
                                                 GTest::gtest_main windpitch_warnings)
gtest_discover_tests(service_parts_test PROPERTIES LABELS "unit")
