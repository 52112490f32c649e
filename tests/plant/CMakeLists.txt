add_executable(scripted_controller scripted_controller.cpp)
target_link_libraries(scripted_controller PRIVATE windpitch_services_common windpitch_warnings)

add_executable(plant_lockstep_test lockstep_test.cpp)
target_compile_definitions(plant_lockstep_test PRIVATE
  WINDPITCH_PATH="$<TARGET_FILE:windpitch>"
  SCRIPTED_CONTROLLER_PATH="$<TARGET_FILE:scripted_controller>"
  LOCKSTEP_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/lockstep_scenario.yaml")
target_link_libraries(plant_lockstep_test PRIVATE windpitch_plant windpitch_bus windpitch_test_common nlohmann_json::nlohmann_json GTest::gtest_main
                                                  windpitch_warnings)
add_dependencies(plant_lockstep_test windpitch scripted_controller)
gtest_discover_tests(plant_lockstep_test TEST_FILTER "*LockstepOverDds.*" PROPERTIES LABELS "multiprocess" TIMEOUT 120)
# The real-time run is timed in control periods: alone.
gtest_discover_tests(plant_lockstep_test TEST_FILTER "RealTimeOverDds.*"
                     PROPERTIES LABELS "multiprocess" TIMEOUT 120 RUN_SERIAL TRUE)

add_executable(plant_service_test plant_service_test.cpp)
target_compile_definitions(plant_service_test PRIVATE WINDPITCH_PATH="$<TARGET_FILE:windpitch>")
target_link_libraries(plant_service_test PRIVATE windpitch_bus windpitch_test_common GTest::gtest_main
                                                 windpitch_warnings)
add_dependencies(plant_service_test windpitch)
gtest_discover_tests(plant_service_test PROPERTIES LABELS "multiprocess" TIMEOUT 60 RUN_SERIAL TRUE)
