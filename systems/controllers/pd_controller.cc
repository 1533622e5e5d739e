#include "systems/controllers/pd_controller.h"

#include <stdexcept>

namespace marlo::systems {

PdController::PdController(std::string name, const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
                           const Eigen::VectorXd& effort_limit, double period)
    : LeafSystem(std::move(name)), kp_(kp), kd_(kd), limit_(effort_limit) {
  const Eigen::Index n = kp.size();
  if (kd.size() != n || effort_limit.size() != n) {
    throw std::invalid_argument("PdController '" + get_name() + "': kp, kd and limit sizes " +
                                std::to_string(n) + ", " + std::to_string(kd.size()) + ", " +
                                std::to_string(effort_limit.size()) + " differ");
  }
  if ((effort_limit.array() < 0).any()) {
    throw std::invalid_argument("PdController '" + get_name() + "': effort limits must be >= 0");
  }
  DeclareVectorInputPort("state", static_cast<int>(2 * n));
  DeclareVectorInputPort("desired", static_cast<int>(2 * n));
  DeclareDiscreteState(Eigen::VectorXd::Zero(n));
  DeclareVectorOutputPort("effort", static_cast<int>(n), &PdController::CalcEffort,
                          DirectFeedthrough::None());
  DeclarePeriodicDiscreteUpdateEvent(period, 0, Bind(&PdController::Update));
}

void PdController::Update(const Context& context, DiscreteValues* next) const {
  const Eigen::Index n = kp_.size();
  const Eigen::VectorXd& x = get_input_port(0).Eval(context);
  const Eigen::VectorXd& xd = get_input_port(1).Eval(context);
  Eigen::VectorXd effort =
      kp_.cwiseProduct(xd.head(n) - x.head(n)) + kd_.cwiseProduct(xd.tail(n) - x.tail(n));
  next->get_mutable_vector(0) = effort.cwiseMax(-limit_).cwiseMin(limit_);
}

void PdController::CalcEffort(const Context& context, Eigen::VectorXd* effort) const {
  *effort = context.get_discrete_state(0);
}

}  // namespace marlo::systems
