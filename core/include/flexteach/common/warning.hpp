#pragma once
#include <string>

namespace flexteach {

// A result that is valid but deserves the user's attention (a limit exceeded, an ill-posed
// inverse, a tolerance not met). `code` is a stable identifier for tests and filters
// ("motor_torque_limit", "lightly_damped_zeros", …); `message` is for people.
struct Warning {
  std::string code;
  std::string message;
};

}  // namespace flexteach
