#pragma once
// The state of one leaf system: continuous (integrated), discrete (changed
// only by discrete updates) and abstract (any copyable type, changed only by
// unrestricted updates).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "systems/framework/value.h"

namespace marlo::systems {

// The discrete state groups a discrete-update handler writes into. The
// framework fills it with the current values before calling the handler, so
// a handler only writes what changes.
class DiscreteValues {
 public:
  DiscreteValues() = default;
  explicit DiscreteValues(std::vector<Eigen::VectorXd> groups) : groups_(std::move(groups)) {}

  int num_groups() const { return static_cast<int>(groups_.size()); }
  const Eigen::VectorXd& get_vector(int group = 0) const;
  Eigen::VectorXd& get_mutable_vector(int group = 0);

  // Copies values without reallocating (sizes must match).
  void CopyFrom(const DiscreteValues& other);

 private:
  void CheckGroup(int group) const;
  std::vector<Eigen::VectorXd> groups_;
};

class State {
 public:
  State() = default;
  State(const State& other);
  State& operator=(const State& other);
  State(State&&) = default;
  State& operator=(State&&) = default;

  const Eigen::VectorXd& get_continuous_state() const { return continuous_; }
  Eigen::VectorXd& get_mutable_continuous_state() { return continuous_; }

  const DiscreteValues& get_discrete_state() const { return discrete_; }
  DiscreteValues& get_mutable_discrete_state() { return discrete_; }
  const Eigen::VectorXd& get_discrete_state(int group) const { return discrete_.get_vector(group); }
  Eigen::VectorXd& get_mutable_discrete_state(int group) {
    return discrete_.get_mutable_vector(group);
  }

  int num_abstract_states() const { return static_cast<int>(abstract_.size()); }
  const AbstractValue& get_abstract_state(int index) const;
  AbstractValue& get_mutable_abstract_state(int index);
  template <class T>
  const T& get_abstract_state(int index) const {
    return get_abstract_state(index).get_value<T>();
  }
  template <class T>
  T& get_mutable_abstract_state(int index) {
    return get_mutable_abstract_state(index).get_mutable_value<T>();
  }

  // Copies every value from `other` (same layout) reusing this state's storage.
  void CopyFrom(const State& other);

 private:
  friend class LeafSystem;
  Eigen::VectorXd continuous_;
  DiscreteValues discrete_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_;
};

}  // namespace marlo::systems
