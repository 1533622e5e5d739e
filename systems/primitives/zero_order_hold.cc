#include "systems/primitives/zero_order_hold.h"

namespace marlo::systems {

ZeroOrderHold::ZeroOrderHold(std::string name, double period, int size, double offset)
    : LeafSystem(std::move(name)) {
  DeclareVectorInputPort("u", size);
  DeclareDiscreteState(Eigen::VectorXd::Zero(size));
  DeclareVectorOutputPort("y", size, &ZeroOrderHold::CalcOutput, DirectFeedthrough::None());
  DeclarePeriodicDiscreteUpdateEvent(period, offset, Bind(&ZeroOrderHold::Sample));
}

void ZeroOrderHold::Sample(const Context& context, DiscreteValues* next) const {
  next->get_mutable_vector(0) = get_input_port(0).Eval(context);
}

void ZeroOrderHold::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = context.get_discrete_state(0);
}

}  // namespace marlo::systems
