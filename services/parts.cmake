# The services' parts that need no DDS, as libraries of their own: the
# windpitch executable links them, tests/services tests them alone, and the
# sanitizer build (tests/sanitize, which has no DDS) builds them too.
set(windpitch_services_dir ${CMAKE_CURRENT_LIST_DIR})
find_package(spdlog REQUIRED)   # the services' log lines (libspdlog-dev)
find_package(OpenSSL REQUIRED)  # the console's token and password hash (libssl-dev)

# One line an event on stderr, text or JSON (services/common/log.hpp).
add_library(windpitch_service_log STATIC ${windpitch_services_dir}/common/log.cpp)
target_include_directories(windpitch_service_log PUBLIC ${windpitch_services_dir})
target_link_libraries(windpitch_service_log PRIVATE spdlog::spdlog windpitch_warnings)

# The monitor's alarm journal: a thread of its own, each transition on disk
# before it is published, and what a restarted monitor takes up.
add_library(windpitch_monitor_journal STATIC ${windpitch_services_dir}/monitor/alarm_log.cpp)
target_link_libraries(windpitch_monitor_journal PUBLIC windpitch_service_log windpitch_msg nlohmann_json::nlohmann_json
                                                       Threads::Threads
                                                PRIVATE windpitch_warnings)

# The console's state (shared with its web threads), its request parsing
# (text from anyone) and who may use it.
add_library(windpitch_console_parts STATIC ${windpitch_services_dir}/console/console_access.cpp
                                           ${windpitch_services_dir}/console/console_requests.cpp
                                           ${windpitch_services_dir}/console/console_state.cpp)
target_include_directories(windpitch_console_parts PUBLIC ${windpitch_services_dir})
target_link_libraries(windpitch_console_parts PUBLIC windpitch_messages windpitch_monitor nlohmann_json::nlohmann_json
                                                     OpenSSL::Crypto
                                              PRIVATE windpitch_warnings)
