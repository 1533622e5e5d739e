#pragma once
// Input and output ports. A port has a name, an owning system and a kind:
// a vector of fixed size (carried as Eigen::VectorXd, with optional element
// names) or an abstract value of one C++ type. Ports are declared in a
// system's constructor and looked up by name.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <type_traits>
#include <typeindex>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/value.h"

namespace marlo::systems {

class System;

enum class PortKind { kVector, kAbstract };

// What a port carries; Connect() compares two of these.
struct PortSignature {
  PortKind kind = PortKind::kVector;
  int size = 0;                                    // vector ports
  std::type_index type = typeid(Eigen::VectorXd);  // the C++ type carried
  std::string Describe() const;                    // "vector of size 3", "abstract Foo"
};

class PortBase {
 public:
  const std::string& get_name() const { return name_; }
  int get_index() const { return index_; }
  const System& get_system() const { return *system_; }
  const PortSignature& signature() const { return signature_; }
  PortKind kind() const { return signature_.kind; }
  int size() const { return signature_.size; }
  const std::vector<std::string>& element_names() const { return element_names_; }
  // "system.port", for messages.
  std::string FullName() const;

 protected:
  PortBase(const System* system, int index, std::string name, PortSignature signature,
           std::vector<std::string> element_names)
      : system_(system),
        index_(index),
        name_(std::move(name)),
        signature_(std::move(signature)),
        element_names_(std::move(element_names)) {}

 private:
  const System* system_;
  int index_;
  std::string name_;
  PortSignature signature_;
  std::vector<std::string> element_names_;
};

class InputPort : public PortBase {
 public:
  InputPort(const System* system, int index, std::string name, PortSignature signature,
            std::vector<std::string> element_names, bool optional)
      : PortBase(system, index, std::move(name), std::move(signature), std::move(element_names)),
        optional_(optional) {}

  bool is_optional() const { return optional_; }

  // True when a value reaches this port in `context` (connected or fixed).
  bool HasValue(const Context& context) const;
  // The value of a vector port; throws if unconnected or not a vector port.
  const Eigen::VectorXd& Eval(const Context& context) const;
  // The value of an abstract port of type T; throws on the wrong type.
  template <class T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const AbstractValue& EvalAbstract(const Context& context) const;

  // Fixes this port's value in `context` (a leaf tested alone, or a
  // diagram's top-level input). The size or type must match the port.
  void FixValue(Context* context, const Eigen::VectorXd& value) const;
  template <class T>
  requires(!std::is_base_of_v<Eigen::EigenBase<T>, T>) void FixValue(Context* context,
                                                                     const T& value) const {
    FixAbstractValue(context, AbstractValue::Make<T>(value));
  }
  void FixAbstractValue(Context* context, std::unique_ptr<AbstractValue> value) const;

 private:
  bool optional_;
};

// Which inputs an output reads at the same instant ("direct feedthrough").
// The builder uses it to find algebraic loops; it defaults to All, the
// conservative answer.
class DirectFeedthrough {
 public:
  static DirectFeedthrough All() { return DirectFeedthrough(true, {}); }
  static DirectFeedthrough None() { return DirectFeedthrough(false, {}); }
  static DirectFeedthrough From(std::vector<std::string> input_names) {
    return DirectFeedthrough(false, std::move(input_names));
  }
  bool all() const { return all_; }
  const std::vector<std::string>& inputs() const { return inputs_; }

 private:
  DirectFeedthrough(bool all, std::vector<std::string> inputs)
      : all_(all), inputs_(std::move(inputs)) {}
  bool all_;
  std::vector<std::string> inputs_;
};

class OutputPort : public PortBase {
 public:
  OutputPort(const System* system, int index, std::string name, PortSignature signature,
             std::vector<std::string> element_names)
      : PortBase(system, index, std::move(name), std::move(signature), std::move(element_names)) {}

  // Computes (or returns the memoized) value in `context`.
  const Eigen::VectorXd& Eval(const Context& context) const;
  template <class T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const AbstractValue& EvalAbstract(const Context& context) const;
};

}  // namespace marlo::systems
