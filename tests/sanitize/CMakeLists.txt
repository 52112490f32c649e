# Built only with WINDPITCH_LIBRARIES_ONLY (scripts/sanitize): with the pure
# libraries' own unit tests come the services' parts that need no DDS, and
# with WINDPITCH_FUZZ the fuzz targets.
include(${CMAKE_CURRENT_SOURCE_DIR}/../../services/parts.cmake)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../services ${CMAKE_CURRENT_BINARY_DIR}/services)
if(WINDPITCH_FUZZ)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
endif()
