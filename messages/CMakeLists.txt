# The IDL's samples and the libraries' types, each way, and the check of every
# sample before anything uses it: what the services have in common between
# the bus and the pure libraries. Plain copies into preallocated samples:
# nothing here allocates per sample, nothing here needs DDS.
add_library(windpitch_messages STATIC
  src/controller_messages.cpp
  src/fault_messages.cpp
  src/monitor_messages.cpp
  src/plant_messages.cpp
  src/sample_validation.cpp)
target_include_directories(windpitch_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(windpitch_messages PUBLIC windpitch_msg windpitch_plant windpitch_control windpitch_monitor
                                                nlohmann_json::nlohmann_json
                                         PRIVATE windpitch_warnings)
