#include "run_program.hpp"

#include <stdexcept>

#include "child.hpp"

namespace windpitch::services {

int run_program(const std::vector<std::string>& args) {
  if (args.empty()) return 127;
  try {
    ChildProcess child(args, {ChildOptions::Output::inherit, "", {}, true});
    return child.wait();
  } catch (const std::runtime_error&) {
    return 127;  // as a shell says of a program it cannot start
  }
}

}  // namespace windpitch::services
