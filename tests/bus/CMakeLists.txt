add_executable(interop_peer interop_peer.cpp)
target_link_libraries(interop_peer PRIVATE windpitch_services_common windpitch_test_common windpitch_warnings)

add_executable(interop_test interop_test.cpp)
target_compile_definitions(interop_test PRIVATE INTEROP_PEER_PATH="$<TARGET_FILE:interop_peer>")
target_link_libraries(interop_test PRIVATE windpitch_bus windpitch_test_common GTest::gtest_main windpitch_warnings)
add_dependencies(interop_test interop_peer)
gtest_discover_tests(interop_test PROPERTIES LABELS "multiprocess;interop" TIMEOUT 60 DISCOVERY_TIMEOUT 30)

add_executable(locator_probe locator_probe.cpp)
target_link_libraries(locator_probe PRIVATE fastrtps fastcdr nlohmann_json::nlohmann_json windpitch_warnings)

# Multi-process tests of the default configuration, of `windpitch echo` and
# of a writer's own history depth.
foreach(t loopback_test echo_test writer_history_test)
  add_executable(${t} ${t}.cpp)
  target_compile_definitions(${t} PRIVATE
    WINDPITCH_PATH="$<TARGET_FILE:windpitch>"
    INTEROP_PEER_PATH="$<TARGET_FILE:interop_peer>"
    LOCATOR_PROBE_PATH="$<TARGET_FILE:locator_probe>"
    WINDPITCH_FASTDDS_PROFILE="${PROJECT_SOURCE_DIR}/config/dds/fastdds.xml")
  target_link_libraries(${t} PRIVATE windpitch_services_common windpitch_test_common GTest::gtest_main
                                     windpitch_warnings)
  add_dependencies(${t} windpitch interop_peer locator_probe)
  gtest_discover_tests(${t} PROPERTIES LABELS "multiprocess" TIMEOUT 60)
endforeach()
