#include "systems/framework/value.h"

#include <cxxabi.h>

#include <cstdlib>

namespace marlo::systems {

std::string PrettyTypeName(const char* mangled_name) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(mangled_name, nullptr, nullptr, &status);
  std::string name = (status == 0 && demangled) ? demangled : mangled_name;
  std::free(demangled);
  // Eigen's dynamic vector is spelled out in full by the demangler; shorten it.
  if (name == "Eigen::Matrix<double, -1, 1, 0, -1, 1>") name = "Eigen::VectorXd";
  return name;
}

}  // namespace marlo::systems
