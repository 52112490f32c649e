# Tests at three levels (see tests/README.md): unit tests of the pure
# libraries, tests of the bus through its public API, and multi-process tests,
# each on its own DDS domain so that ctest may run them in parallel.

add_library(windpitch_test_common STATIC common/test_domains.cpp)
target_include_directories(windpitch_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(windpitch_test_common PRIVATE WINDPITCH_TEST_POOL="${CMAKE_CURRENT_SOURCE_DIR}/common/test_pool")
target_link_libraries(windpitch_test_common PUBLIC windpitch_msg windpitch_services_common PRIVATE windpitch_warnings)

# A stranger on the bus: writes any topic's sample given as JSON.
add_executable(json_publisher common/json_publisher.cpp)
target_link_libraries(json_publisher PRIVATE windpitch_services_common windpitch_warnings)

# A stranger that tries to command the turbine (tests/security).
add_executable(stranger security/stranger.cpp)
target_link_libraries(stranger PRIVATE windpitch_services_common windpitch_test_common windpitch_warnings)

add_subdirectory(bus)

add_test(NAME docs_topics_table
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.sh $<TARGET_FILE:windpitch> ${PROJECT_SOURCE_DIR}/docs/topics.md)
set_tests_properties(docs_topics_table PROPERTIES LABELS "unit")

# No test waits for discovery with a fixed sleep (each sleep polls or times a step).
add_test(NAME no_fixed_sleep_waits_for_discovery
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lint/sleeps_test.py ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(no_fixed_sleep_waits_for_discovery PROPERTIES LABELS "unit")
# No DDS domain or TCP port kept by hand: each test takes its own from the pool.
add_test(NAME no_hand_kept_domain_or_port
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lint/pool_numbers_test.py ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(no_hand_kept_domain_or_port PROPERTIES LABELS "unit")
# Every case of every GoogleTest binary is a ctest test (none left out by a filter).
add_test(NAME every_gtest_case_runs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lint/every_gtest_case_runs_test.py
                 ${CMAKE_CTEST_COMMAND} ${CMAKE_BINARY_DIR})
set_tests_properties(every_gtest_case_runs PROPERTIES LABELS "unit")
# The pool passes over a domain a process left from an earlier test is still on.
add_executable(test_domains_test common/test_domains_test.cpp)
target_link_libraries(test_domains_test PRIVATE windpitch_test_common GTest::gtest_main windpitch_warnings)
gtest_discover_tests(test_domains_test PROPERTIES LABELS "unit")
add_test(NAME pool_passes_over_a_domain_in_use
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/common/test_domains_test.py)
set_tests_properties(pool_passes_over_a_domain_in_use PROPERTIES LABELS "unit")

add_test(NAME idlgen_rejects_what_breaks_interop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/idlgen_test.sh ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/tools/idlgen/windpitch_idlgen.py ${PROJECT_SOURCE_DIR}/idl/windpitch.idl)
set_tests_properties(idlgen_rejects_what_breaks_interop PROPERTIES LABELS "unit")
add_subdirectory(plant)
add_subdirectory(controller)
add_subdirectory(monitor)
add_subdirectory(console)
add_subdirectory(reliability)
add_subdirectory(services)

# A script of tests/ run by python3 on the windpitch binary and a work
# directory of its own (build/tests/NAME), then ARGS:
#   windpitch_script_test(NAME SCRIPT [ARGS ...] [PROPERTIES ...])
function(windpitch_script_test name script)
  cmake_parse_arguments(T "" "" "ARGS;PROPERTIES" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:windpitch>
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES ${T_PROPERTIES})
endfunction()

# The laws built on their own, with core/ alone, and one MNACC step.
windpitch_script_test(the_laws_build_without_the_simulator law_alone/law_alone_test.py ARGS ${CMAKE_COMMAND}
                      PROPERTIES LABELS "slow" TIMEOUT 300)
windpitch_script_test(montecarlo_reduced_study sim/montecarlo_test.py PROPERTIES LABELS "unit")
# What docs/results.md claims of the study, on 10 full-length runs per cell of
# MNACC and both baselines (`ctest -R claims`); both cores.
windpitch_script_test(claims_of_the_montecarlo_study sim/claims_test.py ARGS 10
                      PROPERTIES LABELS "study" TIMEOUT 900 PROCESSORS 2)
# tools/analysis's count of the actuator's limits at the samples outside.
windpitch_script_test(actuator_at_violations_counts_the_study analysis/actuator_at_violations_test.py
                      PROPERTIES LABELS "unit" TIMEOUT 120)
windpitch_script_test(failover_summary_reads_the_stress_output analysis/failover_summary_test.py
                      PROPERTIES LABELS "unit" TIMEOUT 60)
windpitch_script_test(ctrl_c_stops_sim_and_montecarlo_promptly sim/interrupt_test.py PROPERTIES LABELS "unit" TIMEOUT 120)
windpitch_script_test(tune_writes_a_file_the_controller_accepts sim/tune_test.py PROPERTIES LABELS "unit")
windpitch_script_test(controller_makes_the_laws_of_its_turbines_at_start controller/prepared_laws_test.py
                      PROPERTIES LABELS "multiprocess" TIMEOUT 60)
windpitch_script_test(sim_plot_draws_the_papers_figures sim/plot_test.py PROPERTIES LABELS "unit")
windpitch_script_test(sim_writes_openfasts_text_output sim/openfast_out_test.py PROPERTIES LABELS "unit")
windpitch_script_test(up_starts_and_stops_the_system up/up_test.py
                      PROPERTIES LABELS "multiprocess" TIMEOUT 120)

# No allocation on the per-sample path of plant, controller and monitor, in
# their own processes on each vendor, with a counting allocator preloaded.
add_library(count_allocations SHARED alloc/count_allocations.c)
foreach(vendor fastdds cyclonedds)
  windpitch_script_test(no_allocation_per_sample_${vendor} alloc/allocation_test.py
                        ARGS $<TARGET_FILE:count_allocations> ${vendor}
                        PROPERTIES LABELS "multiprocess" TIMEOUT 120)
endforeach()
# The same for the DISCON library, called by `windpitch sim --discon`: in
# law mode and in bridge mode (Fast DDS bridge, Cyclone controller).
windpitch_script_test(no_allocation_per_discon_call alloc/discon_allocation_test.py
                      ARGS $<TARGET_FILE:count_allocations> $<TARGET_FILE:windpitch_discon> ${PROJECT_SOURCE_DIR}/config
                      PROPERTIES LABELS "multiprocess" TIMEOUT 180)

# scripts/bench, briefly: every part runs and writes what docs/benchmarks.md
# is made of (its timings mean nothing here); Debian's python3, which has
# the matplotlib the farm's plot needs.
add_test(NAME scripts_bench_smoke
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/common/pooled.py
                 ${WINDPITCH_PLOT_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/bench --smoke --build ${CMAKE_BINARY_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/scripts_bench_smoke --domain @domains:15)
set_tests_properties(scripts_bench_smoke PROPERTIES LABELS "multiprocess" TIMEOUT 300)

# The closed loop in real time for 60 s (run alone, so that other tests do not
# take its CPU).
windpitch_script_test(realtime_fault_free integration/realtime_test.py ARGS scenarios/fault_free.yaml
                      PROPERTIES LABELS "multiprocess" TIMEOUT 180 RUN_SERIAL TRUE)
windpitch_script_test(realtime_severe_fault integration/realtime_test.py
                      ARGS ${CMAKE_CURRENT_SOURCE_DIR}/integration/severe_fault.yaml
                      PROPERTIES LABELS "multiprocess" TIMEOUT 180 RUN_SERIAL TRUE)

# --realtime-priority, --lock-memory and --cpu read back from the kernel on
# every thread, permitted (root) and refused (capabilities dropped).
windpitch_script_test(realtime_settings_apply_or_warn integration/realtime_settings_test.py
                      PROPERTIES LABELS "multiprocess" TIMEOUT 120 SKIP_RETURN_CODE 77)

# Plant, controller and monitor on three hosts: network namespaces joined by a
# bridge in a namespace of its own (needs root, as scripts/test runs in CI).
# Skipped (77, with the reason) only where not root.
windpitch_script_test(netns_three_hosts integration/netns_test.py ARGS ${PROJECT_SOURCE_DIR}/config
                      PROPERTIES LABELS "multiprocess" TIMEOUT 150 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# The same hosts on bad networks: loss, delay with jitter, a partition
# (iptables and tests/integration/net_delay: this machine's kernel has no
# netem). Root only, as the namespaces.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETFILTER_QUEUE REQUIRED IMPORTED_TARGET libnetfilter_queue)
add_executable(net_delay integration/net_delay.cpp)
target_link_libraries(net_delay PRIVATE PkgConfig::NETFILTER_QUEUE)
windpitch_script_test(bad_networks integration/netem_test.py ARGS ${PROJECT_SOURCE_DIR}/config $<TARGET_FILE:net_delay>
                      PROPERTIES LABELS "multiprocess" TIMEOUT 400 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# The pure libraries, the services' parts without DDS and their unit tests
# built with clang under AddressSanitizer + UndefinedBehaviorSanitizer (with
# the fuzz targets of tests/fuzz, each run for 30 s on its corpus) and under
# ThreadSanitizer (the journal's, the console's and the study's threads):
# each a build tree of its own, so they run alone.
foreach(kind address,undefined thread)
  string(REPLACE "," "_" tree ${kind})
  add_test(NAME sanitizers_${tree}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/run.sh ${kind} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sanitize_${tree})
  set_tests_properties(sanitizers_${tree} PROPERTIES LABELS "slow" TIMEOUT 1200 RUN_SERIAL TRUE)
endforeach()

# docker-compose on a real engine: builds the image, so it runs alone and long.
# Skipped (77, with the reason) only where no engine can run at all.
add_test(NAME compose_on_a_real_engine
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docker/compose_test.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/compose_test)
set_tests_properties(compose_on_a_real_engine PROPERTIES LABELS "multiprocess" TIMEOUT 1500 RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77)

# Hot standby in real time: the primary killed or hung at a random moment (the
# seed's), on each pair of vendors, fault-free and during a pitch bias; every
# sample judged on the flying controller's state (run alone: the takeover is
# timed in control periods). The stress label, by hand (`ctest -L stress`,
# not in scripts/test): 20 runs per pair, half killed, half stopped, both
# scenarios in turn (docs/reliability.md has their figures).
set(failover_fault_free scenarios/fault_free.yaml)
set(failover_bias ${CMAKE_CURRENT_SOURCE_DIR}/reliability/failover_bias.yaml)
foreach(case "fastdds;cyclonedds;kill;fault_free;1" "cyclonedds;fastdds;stop;bias;2"
             "cyclonedds;cyclonedds;kill;bias;3" "fastdds;fastdds;stop;fault_free;4")
  list(GET case 0 primary)
  list(GET case 1 backup)
  list(GET case 2 how)
  list(GET case 3 scenario)
  list(GET case 4 seed)
  windpitch_script_test(failover_${how}_${primary}_to_${backup}_${scenario} reliability/failover_test.py
                        ARGS ${primary} ${backup} ${how} ${failover_${scenario}} ${seed}
                        PROPERTIES LABELS "multiprocess" TIMEOUT 120 RUN_SERIAL TRUE)
endforeach()
foreach(primary fastdds cyclonedds)
  foreach(backup fastdds cyclonedds)
    foreach(how kill stop)
      windpitch_script_test(failover_stress_${how}_${primary}_to_${backup} reliability/failover_test.py
                            ARGS ${primary} ${backup} ${how} "${failover_fault_free},${failover_bias}" 100 10
                            PROPERTIES LABELS "stress" TIMEOUT 900 RUN_SERIAL TRUE)
    endforeach()
  endforeach()
endforeach()

# Hot standby with nothing failing, 10 minutes at 100 Hz on each plant and
# primary vendor (`windpitch up --standby`): the command never changes hands.
# By hand, with the stress label (docs/reliability.md has the counts).
foreach(plant fastdds cyclonedds)
  foreach(primary fastdds cyclonedds)
    windpitch_script_test(standby_soak_plant_${plant}_primary_${primary} reliability/standby_soak_test.py
                          ARGS ${plant} ${primary} 600 PROPERTIES LABELS "stress" TIMEOUT 700 RUN_SERIAL TRUE)
  endforeach()
endforeach()

# Every configuration file kind kept outside config/, each kind of mistake:
# status 2, the file, the line and the key.
windpitch_script_test(bad_configuration_exits_2_naming_file_line_key config/bad_config_test.py
                      ARGS ${PROJECT_SOURCE_DIR}/config PROPERTIES LABELS "multiprocess" TIMEOUT 120)

# A controller killed mid-run and started again (no standby): briefly (the
# plant holds) and long enough for the plant to feather.
windpitch_script_test(controller_restart_mid_run_briefly reliability/restart_test.py ARGS cyclonedds 0.5
                      PROPERTIES LABELS "multiprocess" TIMEOUT 90 RUN_SERIAL TRUE)
windpitch_script_test(controller_restart_mid_run_after_feathering reliability/restart_test.py ARGS fastdds 3
                      PROPERTIES LABELS "multiprocess" TIMEOUT 90 RUN_SERIAL TRUE)

# The monitor and the console killed mid-run and started again: every alarm
# is listed again with its id and state, and acknowledgements go on.
windpitch_script_test(monitor_and_console_restart_keep_every_alarm reliability/console_restart_test.py
                      PROPERTIES LABELS "multiprocess" TIMEOUT 90)

# DDS Security on each vendor: the secure stack works and no stranger (no
# credentials, no grant, forged permissions) is heard; nothing in clear on
# the wire. Each run first without security, where the strangers succeed.
foreach(vendor fastdds cyclonedds)
  windpitch_script_test(secure_stack_${vendor} security/secure_stack_test.py
                        ARGS ${PROJECT_SOURCE_DIR} $<TARGET_FILE:stranger> ${vendor}
                        PROPERTIES LABELS "multiprocess" TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()

# DDS Security across vendors, measured (docs/security.md has the table).
windpitch_script_test(security_across_vendors security/across_vendors_test.py
                      ARGS ${PROJECT_SOURCE_DIR} $<TARGET_FILE:json_publisher>
                      PROPERTIES LABELS "multiprocess" TIMEOUT 300)
# A DISCON library as the law of `windpitch sim` and `montecarlo`: the
# project's own equals the built-in law's run (docs/discon.md).
windpitch_script_test(sim_with_a_discon_library_equals_the_built_in_law discon/discon_sim_test.py
                      ARGS $<TARGET_FILE:windpitch_discon> ${PROJECT_SOURCE_DIR}/config
                      PROPERTIES LABELS "unit" TIMEOUT 300)
# NREL's 5 MW turbine file against its published rated point, with each law.
windpitch_script_test(nrel_5mw_turbine_holds_its_rated_point discon/nrel_5mw_rated_test.py
                      ARGS $<TARGET_FILE:windpitch_discon> ${PROJECT_SOURCE_DIR}/config
                      PROPERTIES LABELS "unit" TIMEOUT 120)
# The DISCON library's bridge mode: the loop closed with the controller
# service over DDS, across vendors, and the monitor watching the turbine.
windpitch_script_test(discon_bridge_fastdds_to_cyclonedds_controller discon/discon_bridge_test.py
                      ARGS $<TARGET_FILE:windpitch_discon> ${PROJECT_SOURCE_DIR}/config fastdds cyclonedds
                      PROPERTIES LABELS "multiprocess" TIMEOUT 180 RUN_SERIAL TRUE)
windpitch_script_test(discon_bridge_cyclonedds_to_fastdds_controller discon/discon_bridge_test.py
                      ARGS $<TARGET_FILE:windpitch_discon> ${PROJECT_SOURCE_DIR}/config cyclonedds fastdds
                      PROPERTIES LABELS "multiprocess" TIMEOUT 180 RUN_SERIAL TRUE)

# Packaging (tests/package): the version on every command, the installed
# files, the CMake package, the .deb on a fresh Debian.
windpitch_script_test(every_command_prints_the_projects_version package/version_test.py ARGS ${PROJECT_VERSION}
                      PROPERTIES LABELS "unit" TIMEOUT 60)
windpitch_script_test(installed_windpitch_runs_and_its_cmake_package_builds package/install_test.py
                      ARGS ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                      PROPERTIES LABELS "slow" TIMEOUT 300)
windpitch_script_test(deb_installs_and_runs_on_a_fresh_debian package/deb_test.py
                      ARGS ${CMAKE_CPACK_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION}
                      PROPERTIES LABELS "slow" TIMEOUT 900 SKIP_RETURN_CODE 77)
windpitch_script_test(service_logs_have_time_level_and_service services/log_test.py
                      PROPERTIES LABELS "unit" TIMEOUT 120)
# windpitch record of a lockstep run (two turbines) equals the in-process sim.
windpitch_script_test(record_of_a_lockstep_run_equals_the_sim record/record_test.py
                      PROPERTIES LABELS "multiprocess" TIMEOUT 240)
# The systemd units: systemd-analyze verify, and each unit's command run.
windpitch_script_test(systemd_units_verify_and_run package/systemd_test.py ARGS ${PROJECT_SOURCE_DIR}/services/systemd
                      PROPERTIES LABELS "unit" TIMEOUT 120 SKIP_RETURN_CODE 77)
# windpitch health and windpitch hz against a running plant and monitor.
windpitch_script_test(health_and_hz_see_the_running_services services/health_hz_test.py
                      PROPERTIES LABELS "multiprocess" TIMEOUT 120)
# windpitch topics --live: who is on the domain, from each vendor's discovery.
add_test(NAME topics_live_lists_what_is_on_the_domain
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/services/topics_live_test.py $<TARGET_FILE:windpitch>
                 $<TARGET_FILE:json_publisher> ${CMAKE_CURRENT_BINARY_DIR}/topics_live)
set_tests_properties(topics_live_lists_what_is_on_the_domain PROPERTIES LABELS "multiprocess" TIMEOUT 180)
