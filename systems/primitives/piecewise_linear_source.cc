#include "systems/primitives/piecewise_linear_source.h"

#include <algorithm>
#include <stdexcept>

namespace marlo::systems {

PiecewiseLinearSource::PiecewiseLinearSource(std::string name, std::vector<double> times,
                                             std::vector<Eigen::VectorXd> values, bool hold)
    : LeafSystem(std::move(name)),
      times_(std::move(times)),
      values_(std::move(values)),
      hold_(hold) {
  if (times_.empty() || times_.size() != values_.size()) {
    throw std::invalid_argument(
        "PiecewiseLinearSource '" + get_name() + "': " + std::to_string(times_.size()) +
        " times and " + std::to_string(values_.size()) + " values; need the same non-zero number");
  }
  for (std::size_t i = 1; i < times_.size(); ++i) {
    if (!(times_[i] > times_[i - 1])) {
      throw std::invalid_argument("PiecewiseLinearSource '" + get_name() +
                                  "': times must increase strictly; time " + std::to_string(i) +
                                  " is " + std::to_string(times_[i]) + " after " +
                                  std::to_string(times_[i - 1]));
    }
    if (values_[i].size() != values_[0].size()) {
      throw std::invalid_argument("PiecewiseLinearSource '" + get_name() + "': value " +
                                  std::to_string(i) + " has size " +
                                  std::to_string(values_[i].size()) + ", value 0 has size " +
                                  std::to_string(values_[0].size()));
    }
  }
  DeclareVectorOutputPort("y", static_cast<int>(values_[0].size()),
                          &PiecewiseLinearSource::CalcOutput, DirectFeedthrough::None());
}

Eigen::VectorXd PiecewiseLinearSource::ValueAt(double t) const {
  if (t <= times_.front()) return values_.front();
  if (t >= times_.back()) return values_.back();
  const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - times_.begin()) - 1;
  if (hold_) return values_[i];
  const double s = (t - times_[i]) / (times_[i + 1] - times_[i]);
  return (1 - s) * values_[i] + s * values_[i + 1];
}

void PiecewiseLinearSource::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = ValueAt(context.get_time());
}

}  // namespace marlo::systems
