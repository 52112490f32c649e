# libFuzzer targets (clang, built with the sanitizers of WINDPITCH_SANITIZE):
# the YAML loaders, the sample validation, the console's request parsing.
# Each is run by ctest for FUZZ_SECONDS on its committed corpus (corpus/NAME;
# new inputs go to the build tree, never into the sources).
set(FUZZ_SECONDS 30 CACHE STRING "How long ctest runs each fuzz target [s]")
set(services_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../services)
function(windpitch_fuzz name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${services_dir})
  target_link_libraries(${name} PRIVATE ${F_LIBRARIES})
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${name}> ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/${name}.work)
  set_tests_properties(${name} PROPERTIES LABELS "fuzz" TIMEOUT 600)
endfunction()

windpitch_fuzz(fuzz_yaml_configs LIBRARIES windpitch_plant windpitch_control windpitch_monitor)
windpitch_fuzz(fuzz_sample_validation LIBRARIES windpitch_plant windpitch_control)
windpitch_fuzz(fuzz_console_requests LIBRARIES windpitch_console_parts)
