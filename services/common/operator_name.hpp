#pragma once
// Who gives an order or an acknowledgement: --by if given, else the login.

#include <cstdlib>
#include <string>

namespace windpitch::services {

inline std::string operator_name(const std::string& given) {
  if (!given.empty()) return given;
  const char* user = std::getenv("USER");
  return user != nullptr && *user != '\0' ? user : "operator";
}

}  // namespace windpitch::services
