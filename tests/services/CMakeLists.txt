# The services' parts that need no DDS, tested alone (and under the
# sanitizers, tests/sanitize): the monitor's alarm journal (a thread of its
# own), the console's state (shared with its web threads) and its request
# parsing (text from anyone), and who may use the console.
find_package(OpenSSL REQUIRED)
find_package(spdlog REQUIRED)  # the monitor's journal logs a write it could not make
set(services_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../services)
add_executable(service_parts_test journal_test.cpp console_requests_test.cpp console_state_test.cpp console_access_test.cpp
                                  ${services_dir}/monitor/alarm_log.cpp ${services_dir}/console/console_requests.cpp
                                  ${services_dir}/console/console_state.cpp ${services_dir}/console/console_access.cpp
                                  ${services_dir}/common/log.cpp)
target_include_directories(service_parts_test PRIVATE ${services_dir})
target_link_libraries(service_parts_test PRIVATE windpitch_plant windpitch_monitor windpitch_messages nlohmann_json::nlohmann_json Threads::Threads
                                                 GTest::gtest_main OpenSSL::Crypto spdlog::spdlog windpitch_warnings)
gtest_discover_tests(service_parts_test PROPERTIES LABELS "unit")
