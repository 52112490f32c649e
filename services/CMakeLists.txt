# The `windpitch` executable: every service and tool is a subcommand, each its
# own DDS participant. Services are thin adapters around the pure libraries
# (plant/, monitor/, ...) and the bus; none includes a vendor header.
include(parts.cmake)

add_library(windpitch_services_common STATIC
  common/bus_options.cpp
  common/child.cpp
  common/log_options.cpp
  common/periodic.cpp
  common/plot_run.cpp
  common/progress.cpp
  common/realtime.cpp
  common/run_program.cpp
  common/run_report.cpp
  common/service_status.cpp
  common/shutdown.cpp)
target_include_directories(windpitch_services_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(windpitch_services_common PUBLIC windpitch_bus windpitch_service_log CLI11::CLI11 nlohmann_json::nlohmann_json
                                                PRIVATE windpitch_warnings)

add_executable(windpitch
  main.cpp
  bench/bench_command.cpp
  console/console_service.cpp
  controller/controller_service.cpp
  echo/echo.cpp
  health/health_command.cpp
  monitor/input_gate.cpp
  operator/alarms_command.cpp
  operator/inject_command.cpp
  monitor/monitor_service.cpp
  plant/plant_service.cpp
  record/record_command.cpp
  sim/montecarlo_command.cpp
  sim/run_choices.cpp
  sim/sim_command.cpp
  sim/tune_command.cpp
  topics/hz_command.cpp
  topics/topics.cpp
  topics/live_topics.cpp
  up/up_command.cpp)
target_link_libraries(windpitch PRIVATE windpitch_services_common windpitch_bench windpitch_messages
                                        windpitch_console_parts windpitch_monitor_journal windpitch_plant windpitch_control
                                        windpitch_study windpitch_monitor windpitch_discon_host windpitch_warnings)
# The plotting tool `windpitch sim --plot` runs (WINDPITCH_PLOT_TOOL overrides),
# with Debian's python3, where apt puts python3-matplotlib.
find_program(WINDPITCH_PLOT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT WINDPITCH_PLOT_PYTHON)
  set(WINDPITCH_PLOT_PYTHON python3)
endif()
# The console's page and the plot tool, installed in share/windpitch (the
# source tree's from the build tree; WINDPITCH_CONSOLE_WEB and WINDPITCH_PLOT_TOOL override).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(windpitch PRIVATE PkgConfig::CPP_HTTPLIB OpenSSL::Crypto)
target_compile_definitions(windpitch PRIVATE WINDPITCH_CONSOLE_WEB="${CMAKE_CURRENT_SOURCE_DIR}/console/web")
# The console's charts: Debian's Chart.js (libjs-chart.js, a Depends of the
# .deb), served by the console itself (WINDPITCH_CHART_JS overrides).
find_file(WINDPITCH_CHART_JS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH REQUIRED)
target_compile_definitions(windpitch PRIVATE WINDPITCH_CHART_JS="${WINDPITCH_CHART_JS}")
target_compile_definitions(windpitch_services_common PRIVATE WINDPITCH_PLOT_TOOL="${PROJECT_SOURCE_DIR}/tools/plot/windpitch_plot.py"
                                                             WINDPITCH_PLOT_PYTHON="${WINDPITCH_PLOT_PYTHON}")
