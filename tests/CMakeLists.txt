# Tests at three levels (see tests/README.md): unit tests of the pure
# libraries, tests of the bus through its public API, and multi-process tests,
# each on its own DDS domain so that ctest may run them in parallel.

add_library(windpitch_test_common STATIC common/child_process.cpp)
target_include_directories(windpitch_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(windpitch_test_common PUBLIC windpitch_msg PRIVATE windpitch_warnings)

add_subdirectory(bus)

add_test(NAME docs_topics_table
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.sh $<TARGET_FILE:windpitch> ${PROJECT_SOURCE_DIR}/docs/topics.md)
set_tests_properties(docs_topics_table PROPERTIES LABELS "unit")

add_test(NAME idlgen_rejects_what_breaks_interop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/idlgen_test.sh ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/tools/idlgen/windpitch_idlgen.py ${PROJECT_SOURCE_DIR}/idl/windpitch.idl)
set_tests_properties(idlgen_rejects_what_breaks_interop PROPERTIES LABELS "unit")
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(monitor)
add_subdirectory(console)

add_test(NAME montecarlo_reduced_study
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/montecarlo_test.py $<TARGET_FILE:windpitch>
                 ${CMAKE_CURRENT_BINARY_DIR}/montecarlo_test)
set_tests_properties(montecarlo_reduced_study PROPERTIES LABELS "unit")

add_test(NAME tune_writes_a_file_the_controller_accepts
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/tune_test.py $<TARGET_FILE:windpitch>
                 ${CMAKE_CURRENT_BINARY_DIR}/tune_test)
set_tests_properties(tune_writes_a_file_the_controller_accepts PROPERTIES LABELS "unit")

add_test(NAME sim_plot_draws_the_papers_figures
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/plot_test.py $<TARGET_FILE:windpitch>
                 ${CMAKE_CURRENT_BINARY_DIR}/plot_test)
set_tests_properties(sim_plot_draws_the_papers_figures PROPERTIES LABELS "unit")

add_test(NAME up_starts_and_stops_the_system
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/up/up_test.py $<TARGET_FILE:windpitch>
                 ${CMAKE_CURRENT_BINARY_DIR}/up_test 87 18487)
set_tests_properties(up_starts_and_stops_the_system PROPERTIES LABELS "multiprocess" TIMEOUT 120)

# The closed loop in real time for 60 s (run alone, so that other tests do not
# take its CPU).
foreach(scenario fault_free severe_fault)
  if(scenario STREQUAL "fault_free")
    set(file scenarios/fault_free.yaml)
    set(domain 88)
  else()
    set(file ${CMAKE_CURRENT_SOURCE_DIR}/integration/severe_fault.yaml)
    set(domain 89)
  endif()
  add_test(NAME realtime_${scenario}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/realtime_test.py
                   $<TARGET_FILE:windpitch> ${CMAKE_CURRENT_BINARY_DIR}/realtime_${scenario} ${file} ${domain} 184${domain})
  set_tests_properties(realtime_${scenario} PROPERTIES LABELS "multiprocess" TIMEOUT 180 RUN_SERIAL TRUE)
endforeach()

# Plant, controller and monitor on three hosts: network namespaces joined by a
# bridge in a namespace of its own (needs root, as scripts/test runs in CI).
add_test(NAME netns_three_hosts
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/integration/netns_test.py $<TARGET_FILE:windpitch>
                 ${CMAKE_CURRENT_BINARY_DIR}/netns_test ${PROJECT_SOURCE_DIR}/config)
set_tests_properties(netns_three_hosts PROPERTIES LABELS "multiprocess" TIMEOUT 150 RUN_SERIAL TRUE)

# docker-compose on a real engine: builds the image, so it runs alone and long.
add_test(NAME compose_on_a_real_engine
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docker/compose_test.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/compose_test 18490)
set_tests_properties(compose_on_a_real_engine PROPERTIES LABELS "multiprocess" TIMEOUT 1500 RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77)
