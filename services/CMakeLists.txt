# The `windpitch` executable: every service and tool is a subcommand, each its
# own DDS participant. Services are thin adapters around the pure libraries
# (plant/, monitor/, ...) and the bus; none includes a vendor header.
add_library(windpitch_services_common STATIC
  common/bus_options.cpp
  common/periodic.cpp
  common/progress.cpp
  common/service_status.cpp
  common/shutdown.cpp)
target_include_directories(windpitch_services_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(windpitch_services_common PUBLIC windpitch_bus CLI11::CLI11 nlohmann_json::nlohmann_json
                                                PRIVATE windpitch_warnings)

add_executable(windpitch
  main.cpp
  controller/controller_service.cpp
  echo/echo.cpp
  plant/plant_messages.cpp
  plant/plant_service.cpp
  sim/montecarlo_command.cpp
  sim/montecarlo_report.cpp
  sim/run_files.cpp
  sim/sim_command.cpp
  topics/topics.cpp)
target_link_libraries(windpitch PRIVATE windpitch_services_common windpitch_plant windpitch_control windpitch_warnings)
install(TARGETS windpitch RUNTIME DESTINATION bin)
