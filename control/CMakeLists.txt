# The pitch laws as a pure library: MNACC and the two baselines.
add_library(windpitch_control STATIC
  src/closed_loop.cpp
  src/gp_derivative.cpp
  src/law_config.cpp
  src/mnacc.cpp
  src/montecarlo.cpp
  src/pi_laws.cpp
  src/tune.cpp)
target_include_directories(windpitch_control PUBLIC include)
target_link_libraries(windpitch_control PUBLIC windpitch_plant PRIVATE Eigen3::Eigen windpitch_warnings)

if(WINDPITCH_BUILD_TESTS)
  add_executable(control_test test/gp_derivative_test.cpp test/nussbaum_constraints_test.cpp
                              test/mnacc_regulation_test.cpp test/montecarlo_test.cpp test/tune_test.cpp
                              test/pi_laws_test.cpp)
  target_compile_definitions(control_test PRIVATE WINDPITCH_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  target_link_libraries(control_test PRIVATE windpitch_control GTest::gtest_main windpitch_warnings)
  gtest_discover_tests(control_test PROPERTIES LABELS "unit")
endif()
