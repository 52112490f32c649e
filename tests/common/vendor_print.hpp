#pragma once
// Lets gtest print a vendor parameter by name.

#include <ostream>

#include "windpitch/bus/vendor.hpp"

namespace windpitch::bus {
inline void PrintTo(Vendor vendor, std::ostream* os) { *os << to_string(vendor); }
}  // namespace windpitch::bus
