#include "systems/primitives/low_pass_filter.h"

#include <stdexcept>

namespace marlo::systems {

LowPassFilter::LowPassFilter(std::string name, double time_constant, int size)
    : LeafSystem(std::move(name)), time_constant_(time_constant) {
  if (!(time_constant > 0)) {
    throw std::invalid_argument("LowPassFilter '" + get_name() +
                                "': time constant must be positive, got " +
                                std::to_string(time_constant));
  }
  DeclareVectorInputPort("u", size);
  DeclareContinuousState(size);
  DeclareVectorOutputPort("y", size, &LowPassFilter::CalcOutput, DirectFeedthrough::None());
}

void LowPassFilter::SetInitialOutput(Context* context, const Eigen::VectorXd& y0) const {
  ValidateContext(*context);
  if (y0.size() != num_continuous_states()) {
    throw std::invalid_argument("LowPassFilter '" + get_name() + "': initial output of size " +
                                std::to_string(y0.size()) + " for a filter of size " +
                                std::to_string(num_continuous_states()));
  }
  context->get_mutable_continuous_state() = y0;
}

void LowPassFilter::DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const {
  *xdot = (get_input_port(0).Eval(context) - context.get_continuous_state()) / time_constant_;
}

void LowPassFilter::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = context.get_continuous_state();
}

}  // namespace marlo::systems
