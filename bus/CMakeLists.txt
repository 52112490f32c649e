# The vendor-neutral bus. Its public headers (include/) name no vendor; the
# backends (src/fastdds, src/cyclonedds) are the only code that does.
add_library(windpitch_bus STATIC
  src/participant.cpp
  src/dds_config.cpp
  src/topic_qos.cpp
  src/fastdds/participant.cpp
  src/cyclonedds/participant.cpp
  ${WINDPITCH_TOPICS_SOURCE})
add_dependencies(windpitch_bus windpitch_generate)
target_include_directories(windpitch_bus PUBLIC include PRIVATE src)
target_link_libraries(windpitch_bus
  PUBLIC windpitch_msg windpitch_core Threads::Threads
  PRIVATE windpitch_warnings windpitch_types_fastdds windpitch_types_cyclonedds fastrtps CycloneDDS::ddsc tinyxml2)
