#include "systems/framework/state.h"

#include <stdexcept>

namespace marlo::systems {

void DiscreteValues::CheckGroup(int group) const {
  if (group < 0 || group >= num_groups()) {
    throw std::out_of_range("DiscreteValues: group " + std::to_string(group) +
                            " requested but there are " + std::to_string(num_groups()));
  }
}

const Eigen::VectorXd& DiscreteValues::get_vector(int group) const {
  CheckGroup(group);
  return groups_[group];
}

Eigen::VectorXd& DiscreteValues::get_mutable_vector(int group) {
  CheckGroup(group);
  return groups_[group];
}

void DiscreteValues::CopyFrom(const DiscreteValues& other) {
  if (other.groups_.size() != groups_.size()) {
    groups_ = other.groups_;
    return;
  }
  for (std::size_t i = 0; i < groups_.size(); ++i) groups_[i] = other.groups_[i];
}

State::State(const State& other) : continuous_(other.continuous_), discrete_(other.discrete_) {
  abstract_.reserve(other.abstract_.size());
  for (const auto& value : other.abstract_) abstract_.push_back(value->Clone());
}

State& State::operator=(const State& other) {
  if (this != &other) {
    State copy(other);
    *this = std::move(copy);
  }
  return *this;
}

const AbstractValue& State::get_abstract_state(int index) const {
  if (index < 0 || index >= num_abstract_states()) {
    throw std::out_of_range("State: abstract state " + std::to_string(index) +
                            " requested but there are " + std::to_string(num_abstract_states()));
  }
  return *abstract_[index];
}

AbstractValue& State::get_mutable_abstract_state(int index) {
  return const_cast<AbstractValue&>(std::as_const(*this).get_abstract_state(index));
}

void State::CopyFrom(const State& other) {
  continuous_ = other.continuous_;
  discrete_.CopyFrom(other.discrete_);
  if (abstract_.size() != other.abstract_.size()) {
    *this = other;
    return;
  }
  for (std::size_t i = 0; i < abstract_.size(); ++i) abstract_[i]->SetFrom(*other.abstract_[i]);
}

}  // namespace marlo::systems
