# The vendor-neutral bus. Its public headers (include/) name no vendor; the
# backends (src/fastdds, src/cyclonedds) are the only code that does.
add_library(windpitch_bus STATIC
  src/participant.cpp
  src/dds_config.cpp
  src/topic_qos.cpp
  src/security.cpp
  src/discovery.cpp
  src/fastdds/participant.cpp
  src/fastdds/discovery.cpp
  src/cyclonedds/participant.cpp
  src/cyclonedds/discovery.cpp
  ${WINDPITCH_TOPICS_SOURCE})
add_dependencies(windpitch_bus windpitch_generate)
target_include_directories(windpitch_bus PUBLIC include PRIVATE src)
target_link_libraries(windpitch_bus
  PUBLIC windpitch_msg windpitch_core Threads::Threads
  PRIVATE windpitch_warnings windpitch_types_fastdds windpitch_types_cyclonedds fastrtps CycloneDDS::ddsc tinyxml2)

# Cyclone's DDS Security plugins, loaded by path at run time: Debian ships
# them in the library package's private directory.
find_path(WINDPITCH_CYCLONE_SECURITY_DIR libdds_security_auth.so
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}
                /usr/lib /usr/local/lib
          NO_DEFAULT_PATH)
if(NOT WINDPITCH_CYCLONE_SECURITY_DIR)
  message(FATAL_ERROR "Cyclone DDS's security plugins (libdds_security_auth.so) not found: install cyclonedds-dev")
endif()
target_compile_definitions(windpitch_bus PRIVATE WINDPITCH_CYCLONE_SECURITY_DIR="${WINDPITCH_CYCLONE_SECURITY_DIR}")

if(WINDPITCH_BUILD_TESTS)
  # Unit tests of the generated types, the QoS table and discovery's parsing
  # (the test helpers of tests/common hand out their DDS domains).
  add_executable(bus_unit_test test/msg_test.cpp test/topic_qos_test.cpp test/discovery_test.cpp)
  target_link_libraries(bus_unit_test PRIVATE windpitch_bus windpitch_test_common GTest::gtest_main windpitch_warnings)
  gtest_discover_tests(bus_unit_test PROPERTIES LABELS "unit")
endif()
