#include "systems/primitives/constant_vector_source.h"

#include <stdexcept>

namespace marlo::systems {

ConstantVectorSource::ConstantVectorSource(std::string name, const Eigen::VectorXd& value,
                                           std::vector<std::string> element_names)
    : LeafSystem(std::move(name)) {
  DeclareNumericParameter(value);
  DeclareVectorOutputPort("y", static_cast<int>(value.size()), &ConstantVectorSource::CalcOutput,
                          DirectFeedthrough::None(), std::move(element_names));
}

void ConstantVectorSource::SetValue(Context* context, const Eigen::VectorXd& value) const {
  ValidateContext(*context);
  if (value.size() != get_output_port(0).size()) {
    throw std::invalid_argument("ConstantVectorSource '" + get_name() + "': value of size " +
                                std::to_string(value.size()) + " for an output of size " +
                                std::to_string(get_output_port(0).size()));
  }
  context->get_mutable_numeric_parameter(0) = value;
}

void ConstantVectorSource::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = context.get_numeric_parameter(0);
}

}  // namespace marlo::systems
