#include "systems/framework/context.h"

#include <stdexcept>

namespace marlo::systems {

Context::Context(const System* system, std::uint64_t system_id, std::string system_name)
    : system_(system), system_id_(system_id), system_name_(std::move(system_name)) {}

Context::~Context() = default;

std::unique_ptr<Context> Context::Clone() const {
  std::unique_ptr<Context> copy(new Context(system_, system_id_, system_name_));
  copy->time_ = time_;
  copy->state_ = state_;
  copy->parameters_ = parameters_;
  copy->fixed_inputs_.reserve(fixed_inputs_.size());
  for (const auto& fixed : fixed_inputs_) {
    copy->fixed_inputs_.push_back(fixed ? fixed->Clone() : nullptr);
  }
  copy->output_memos_.resize(output_memos_.size());
  for (std::size_t i = 0; i < output_memos_.size(); ++i) {
    if (output_memos_[i].value) copy->output_memos_[i].value = output_memos_[i].value->Clone();
  }
  for (const auto& scratch : scratch_) copy->scratch_.push_back(scratch->Clone());
  for (const auto& child : subcontexts_) copy->AdoptSubcontext(child->Clone());
  copy->SetRoot(&copy->own_epoch_);
  return copy;
}

void Context::SetTime(double time) {
  Invalidate();
  time_ = time;
  for (auto& child : subcontexts_) child->SetTime(time);
}

const Eigen::VectorXd& Context::get_numeric_parameter(int index) const {
  if (index < 0 || index >= num_numeric_parameters()) {
    throw std::out_of_range("Context of '" + system_name_ + "': numeric parameter " +
                            std::to_string(index) + " requested but there are " +
                            std::to_string(num_numeric_parameters()));
  }
  return parameters_[index];
}

Eigen::VectorXd& Context::get_mutable_numeric_parameter(int index) {
  Invalidate();
  return const_cast<Eigen::VectorXd&>(std::as_const(*this).get_numeric_parameter(index));
}

AbstractValue& Context::scratch_at(int index) const {
  if (index < 0 || index >= static_cast<int>(scratch_.size())) {
    throw std::out_of_range("Context of '" + system_name_ + "': scratch entry " +
                            std::to_string(index) + " does not exist");
  }
  return *scratch_[index];
}

int Context::num_total_continuous_states() const {
  int n = static_cast<int>(state_.get_continuous_state().size());
  for (const auto& child : subcontexts_) n += child->num_total_continuous_states();
  return n;
}

void Context::AdoptSubcontext(std::unique_ptr<Context> child) {
  child->parent_ = this;
  child->index_in_parent_ = static_cast<int>(subcontexts_.size());
  subcontexts_.push_back(std::move(child));
}

void Context::SetRoot(std::uint64_t* epoch) {
  epoch_ = epoch;
  for (auto& child : subcontexts_) child->SetRoot(epoch);
}

}  // namespace marlo::systems
