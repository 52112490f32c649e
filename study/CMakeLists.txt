# The laws on the simulated turbine, in one process: the closed loop of
# `windpitch sim`, the Monte-Carlo study of the paper's Table 5, and MNACC's
# gain design (Algorithm 1). Links the plant and the laws.
add_library(windpitch_study STATIC
  src/closed_loop.cpp
  src/montecarlo.cpp
  src/montecarlo_report.cpp
  src/openfast_output.cpp
  src/parallel_runs.cpp
  src/run_files.cpp
  src/tune.cpp)
target_include_directories(windpitch_study PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(windpitch_study PUBLIC windpitch_control windpitch_plant Threads::Threads nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:windpitch_warnings>)

if(WINDPITCH_BUILD_TESTS)
  add_executable(study_test test/guarded_loop_test.cpp test/mnacc_regulation_test.cpp test/mnacc_actuator_duty_test.cpp
                            test/mnacc_reversal_test.cpp test/mnacc_standby_test.cpp test/montecarlo_test.cpp test/parallel_runs_test.cpp
                            test/tune_test.cpp)
  target_compile_definitions(study_test PRIVATE WINDPITCH_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  target_link_libraries(study_test PRIVATE windpitch_study GTest::gtest_main windpitch_warnings)
  gtest_discover_tests(study_test PROPERTIES LABELS "unit")
endif()
