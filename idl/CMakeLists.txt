# One IDL, three generators, run at build time (nothing generated is committed):
#   fastddsgen -> windpitch_types_fastdds   (Fast DDS classes)
#   idlc       -> windpitch_types_cyclonedds (Cyclone C structs and descriptors)
#   windpitch_idlgen -> windpitch_msg (the vendor-neutral structs services use)
#                       and the glue between them (in the two type libraries)

set(IDL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/windpitch.idl)
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(IDLGEN ${PROJECT_SOURCE_DIR}/tools/idlgen/windpitch_idlgen.py)


# Neutral types and glue.
set(NEUTRAL_HEADER ${GEN_DIR}/neutral/include/windpitch/msg/windpitch.hpp)
set(NEUTRAL_SOURCES ${GEN_DIR}/neutral/src/topics.cpp ${GEN_DIR}/neutral/src/fastdds_hooks.cpp
                    ${GEN_DIR}/neutral/src/cyclonedds_hooks.cpp)
add_custom_command(
  OUTPUT ${NEUTRAL_HEADER} ${NEUTRAL_SOURCES}
  COMMAND Python3::Interpreter ${IDLGEN} ${IDL_FILE} --out ${GEN_DIR}/neutral
  DEPENDS ${IDL_FILE} ${IDLGEN}
  COMMENT "windpitch_idlgen: vendor-neutral types from windpitch.idl"
  VERBATIM)

add_custom_target(windpitch_generate DEPENDS ${NEUTRAL_HEADER} ${NEUTRAL_SOURCES})

# The neutral types: headers only. The topic descriptors (topics.cpp) are
# compiled into the bus, which links them to the two vendors' glue.
add_library(windpitch_msg INTERFACE)
target_include_directories(windpitch_msg INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include ${GEN_DIR}/neutral/include)
add_dependencies(windpitch_msg windpitch_generate)
set(WINDPITCH_TOPICS_SOURCE ${GEN_DIR}/neutral/src/topics.cpp PARENT_SCOPE)

if(WINDPITCH_LIBRARIES_ONLY)
  return()
endif()

find_program(FASTDDSGEN fastddsgen REQUIRED)
find_program(CYCLONE_IDLC idlc HINTS /usr/bin REQUIRED)

# Fast DDS.
set(FASTDDS_SOURCES ${GEN_DIR}/fastdds/windpitch.cxx ${GEN_DIR}/fastdds/windpitchPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${FASTDDS_SOURCES} ${GEN_DIR}/fastdds/windpitch.h ${GEN_DIR}/fastdds/windpitchPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN_DIR}/fastdds
  # No -typeobject: Cyclone 0.10 rejects Fast DDS type information.
  COMMAND ${FASTDDSGEN} -replace -d ${GEN_DIR}/fastdds ${IDL_FILE}
  DEPENDS ${IDL_FILE}
  COMMENT "fastddsgen: Fast DDS types from windpitch.idl"
  VERBATIM)

# Cyclone DDS.
add_custom_command(
  OUTPUT ${GEN_DIR}/cyclonedds/windpitch.c ${GEN_DIR}/cyclonedds/windpitch.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN_DIR}/cyclonedds
  COMMAND ${CYCLONE_IDLC} -o ${GEN_DIR}/cyclonedds ${IDL_FILE}
  DEPENDS ${IDL_FILE}
  COMMENT "idlc: Cyclone DDS types from windpitch.idl"
  VERBATIM)

# Generated vendor code is compiled without windpitch's warning flags.
add_library(windpitch_types_fastdds STATIC ${FASTDDS_SOURCES} ${GEN_DIR}/neutral/src/fastdds_hooks.cpp)
target_include_directories(windpitch_types_fastdds PRIVATE ${GEN_DIR}/fastdds ${PROJECT_SOURCE_DIR}/bus/src)
target_link_libraries(windpitch_types_fastdds PUBLIC windpitch_msg fastrtps fastcdr)

add_library(windpitch_types_cyclonedds STATIC ${GEN_DIR}/cyclonedds/windpitch.c
                                              ${GEN_DIR}/neutral/src/cyclonedds_hooks.cpp)
target_include_directories(windpitch_types_cyclonedds PRIVATE ${GEN_DIR}/cyclonedds ${PROJECT_SOURCE_DIR}/bus/src)
target_link_libraries(windpitch_types_cyclonedds PUBLIC windpitch_msg CycloneDDS::ddsc)
foreach(lib windpitch_types_fastdds windpitch_types_cyclonedds)
  target_include_directories(${lib} PRIVATE ${PROJECT_SOURCE_DIR}/bus/include)
  add_dependencies(${lib} windpitch_generate)
endforeach()
