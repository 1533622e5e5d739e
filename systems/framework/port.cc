#include "systems/framework/port.h"

#include <stdexcept>

#include "systems/framework/system.h"

namespace marlo::systems {

bool InputPort::HasValue(const Context& context) const {
  return get_system().EvalInputOrNull(context, get_index()) != nullptr;
}

const AbstractValue& InputPort::EvalAbstract(const Context& context) const {
  const AbstractValue* value = get_system().EvalInputOrNull(context, get_index());
  if (value == nullptr) {
    throw std::logic_error("Input port '" + FullName() + "' (" + signature().Describe() +
                           ") has no value: it is neither connected nor fixed" +
                           (is_optional() ? " (it is optional: check HasValue() first)" : ""));
  }
  return *value;
}

const Eigen::VectorXd& InputPort::Eval(const Context& context) const {
  if (kind() != PortKind::kVector) {
    throw std::logic_error("Input port '" + FullName() + "' is an " + signature().Describe() +
                           "; read it with Eval<T>()");
  }
  return EvalAbstract(context).get_value<Eigen::VectorXd>();
}

void InputPort::FixValue(Context* context, const Eigen::VectorXd& value) const {
  if (kind() != PortKind::kVector) {
    throw std::invalid_argument("Input port '" + FullName() + "' is an " + signature().Describe() +
                                "; it cannot be fixed to a vector");
  }
  if (value.size() != size()) {
    throw std::invalid_argument("Input port '" + FullName() + "' expects a vector of size " +
                                std::to_string(size()) + " but was fixed to one of size " +
                                std::to_string(value.size()));
  }
  FixAbstractValue(context, AbstractValue::Make<Eigen::VectorXd>(value));
}

void InputPort::FixAbstractValue(Context* context, std::unique_ptr<AbstractValue> value) const {
  get_system().ValidateContext(*context);
  if (std::type_index(value->type()) != signature().type) {
    throw std::invalid_argument("Input port '" + FullName() + "' carries " +
                                signature().Describe() + " but was fixed to a value of type " +
                                value->type_name());
  }
  if (kind() == PortKind::kVector && value->get_value<Eigen::VectorXd>().size() != size()) {
    throw std::invalid_argument("Input port '" + FullName() + "' expects a vector of size " +
                                std::to_string(size()) + " but was fixed to one of size " +
                                std::to_string(value->get_value<Eigen::VectorXd>().size()));
  }
  context->Invalidate();
  context->fixed_inputs_.at(get_index()) = std::move(value);
}

const AbstractValue& OutputPort::EvalAbstract(const Context& context) const {
  return get_system().EvalOutput(context, get_index());
}

const Eigen::VectorXd& OutputPort::Eval(const Context& context) const {
  if (kind() != PortKind::kVector) {
    throw std::logic_error("Output port '" + FullName() + "' is an " + signature().Describe() +
                           "; read it with Eval<T>()");
  }
  return EvalAbstract(context).get_value<Eigen::VectorXd>();
}

}  // namespace marlo::systems
