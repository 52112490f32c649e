#pragma once
// How the Fast DDS backend handles one topic type; generated per IDL struct
// (fastdds_hooks.cpp) around the classes fastddsgen made.

#include <fastdds/dds/topic/TypeSupport.hpp>

namespace windpitch::bus::detail {

struct FastddsTypeHooks {
  eprosima::fastdds::dds::TypeSupport (*make_type_support)();
  void* (*new_vendor_sample)();                 // one per reader or writer, made once
  void (*delete_vendor_sample)(void* sample);
  void (*to_vendor)(const void* neutral, void* vendor);    // copies, never allocates
  void (*from_vendor)(const void* vendor, void* neutral);  // copies, never allocates
};

}  // namespace windpitch::bus::detail
