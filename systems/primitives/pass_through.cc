#include "systems/primitives/pass_through.h"

namespace marlo::systems {

PassThrough::PassThrough(std::string name, int size) : LeafSystem(std::move(name)) {
  DeclareVectorInputPort("u", size);
  DeclareVectorOutputPort("y", size, &PassThrough::CalcOutput, DirectFeedthrough::From({"u"}));
}

void PassThrough::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = get_input_port(0).Eval(context);
}

}  // namespace marlo::systems
