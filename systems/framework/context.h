#pragma once
// Context: everything about a system that changes. A System is a const
// description; its Context holds time, state, numeric parameters and fixed
// input values. A Diagram's context is a tree whose leaves are the contexts of
// its leaf systems. A context is bound to the system that made it: handing it
// to another system is an error that names both.
//
// Mutation and the output memo: outputs are computed on demand and memoized
// per context. Every mutable accessor (GetMutable..., SetTime, fixing an
// input) marks all memos of the whole tree stale, so do not keep a mutable
// reference across evaluations and write through it later.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "systems/framework/state.h"
#include "systems/framework/value.h"

namespace marlo::systems {

class System;

class Context {
 public:
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  ~Context();

  // A deep copy, bound to the same system; parents and memos are rebuilt.
  std::unique_ptr<Context> Clone() const;

  double get_time() const { return time_; }
  // Sets the time of this context and every subcontext.
  void SetTime(double time);

  // --- Leaf data. On a diagram's context these refer to an empty state. ---
  const State& get_state() const { return state_; }
  State& get_mutable_state() {
    Invalidate();
    return state_;
  }
  const Eigen::VectorXd& get_continuous_state() const { return state_.get_continuous_state(); }
  Eigen::VectorXd& get_mutable_continuous_state() {
    Invalidate();
    return state_.get_mutable_continuous_state();
  }
  int num_discrete_state_groups() const { return state_.get_discrete_state().num_groups(); }
  const Eigen::VectorXd& get_discrete_state(int group = 0) const {
    return state_.get_discrete_state(group);
  }
  Eigen::VectorXd& get_mutable_discrete_state(int group = 0) {
    Invalidate();
    return state_.get_mutable_discrete_state(group);
  }
  int num_abstract_states() const { return state_.num_abstract_states(); }
  template <class T>
  const T& get_abstract_state(int index) const {
    return state_.get_abstract_state<T>(index);
  }
  template <class T>
  T& get_mutable_abstract_state(int index) {
    Invalidate();
    return state_.get_mutable_abstract_state<T>(index);
  }
  int num_numeric_parameters() const { return static_cast<int>(parameters_.size()); }
  const Eigen::VectorXd& get_numeric_parameter(int index) const;
  Eigen::VectorXd& get_mutable_numeric_parameter(int index);

  // Per-context work storage declared by the system (LeafSystem::DeclareScratch):
  // logs written by publish events, reusable buffers. Not state: it is neither
  // integrated nor updated by events, and it may change inside const calls.
  template <class T>
  T& get_scratch(int index) const {
    return scratch_at(index).get_mutable_value<T>();
  }

  // --- Tree structure. ---
  int num_subcontexts() const { return static_cast<int>(subcontexts_.size()); }
  const Context& subcontext(int index) const { return *subcontexts_.at(index); }
  Context& get_mutable_subcontext(int index) {
    Invalidate();
    return *subcontexts_.at(index);
  }
  const Context* parent() const { return parent_; }
  // Total continuous-state size of this context and all subcontexts.
  int num_total_continuous_states() const;

  // The system that created this context, and its name for messages.
  const System& system() const { return *system_; }
  const std::string& system_name() const { return system_name_; }
  std::uint64_t system_id() const { return system_id_; }

  // Marks every memoized output in the tree stale. Called by all mutators.
  void Invalidate() { ++*epoch_; }
  std::uint64_t epoch() const { return *epoch_; }

 private:
  friend class System;
  friend class LeafSystem;
  friend class Diagram;
  friend class InputPort;

  struct OutputMemo {
    std::unique_ptr<AbstractValue> value;
    std::uint64_t epoch = ~std::uint64_t{0};
    bool computing = false;
  };

  Context(const System* system, std::uint64_t system_id, std::string system_name);
  void AdoptSubcontext(std::unique_ptr<Context> child);
  void SetRoot(std::uint64_t* epoch);
  AbstractValue& scratch_at(int index) const;

  const System* system_;
  std::uint64_t system_id_;
  std::string system_name_;
  Context* parent_ = nullptr;
  int index_in_parent_ = -1;
  std::uint64_t own_epoch_ = 0;         // the counter, used when this is the root
  std::uint64_t* epoch_ = &own_epoch_;  // the root's counter
  double time_ = 0;
  State state_;
  std::vector<Eigen::VectorXd> parameters_;
  std::vector<std::unique_ptr<AbstractValue>> fixed_inputs_;  // null = not fixed
  mutable std::vector<OutputMemo> output_memos_;
  std::vector<std::unique_ptr<AbstractValue>> scratch_;
  std::vector<std::unique_ptr<Context>> subcontexts_;
};

}  // namespace marlo::systems
