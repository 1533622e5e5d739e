#pragma once
// The error of a hand-written spec file: the message names the file and key.

#include <stdexcept>

namespace marlo::gait {

class SpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace marlo::gait
