# The console's browser test: Node.js runs playwright-core (installed from
# package-lock.json into the build tree, never into the sources), which drives
# Debian's chromium. scripts/setup installs nodejs, npm and chromium.
find_program(NODE_EXECUTABLE node REQUIRED)
find_program(NPM_EXECUTABLE npm REQUIRED)
find_program(CHROMIUM_EXECUTABLE chromium PATHS /usr/bin REQUIRED)
set(node_dir ${CMAKE_CURRENT_BINARY_DIR}/node)
add_custom_command(
  OUTPUT ${node_dir}/node_modules/playwright-core/package.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${node_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
          ${node_dir}
  COMMAND ${NPM_EXECUTABLE} ci --prefix ${node_dir} --no-audit --no-fund --loglevel=error
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci: playwright-core for the console's browser test")
add_custom_target(console_test_node ALL DEPENDS ${node_dir}/node_modules/playwright-core/package.json)

# The charts' history, alone in Node (no browser, no DDS).
add_test(NAME console_chart_history COMMAND ${NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/charts_test.js)
set_tests_properties(console_chart_history PROPERTIES LABELS "unit" TIMEOUT 60)

# The console against running services, with a monitor configuration of its
# own (the page must draw its limits, not the shipped ones).
add_test(NAME console_in_chromium
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/common/pooled.py
                 ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/console_test.js $<TARGET_FILE:windpitch>
                 ${CMAKE_CURRENT_BINARY_DIR}/artifacts @domain @port ${PROJECT_SOURCE_DIR}/config)
set_tests_properties(console_in_chromium PROPERTIES LABELS "multiprocess" TIMEOUT 120
                     ENVIRONMENT "NODE_PATH=${node_dir}/node_modules")

# What the console trusts: markup from the bus shown as text, orders from
# another site or without the run's token refused.
add_test(NAME console_trusts_nothing
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/common/pooled.py
                 ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/console_trust_test.js $<TARGET_FILE:windpitch>
                 $<TARGET_FILE:json_publisher> ${CMAKE_CURRENT_BINARY_DIR}/trust @domain @port @port @port)
set_tests_properties(console_trusts_nothing PROPERTIES LABELS "multiprocess" TIMEOUT 120
                     ENVIRONMENT "NODE_PATH=${node_dir}/node_modules")
