#pragma once
// Type-erased values for abstract ports, abstract state and fixed inputs.
// Any copyable C++ type can travel through an abstract port; vector ports
// carry Eigen::VectorXd in the same wrapper.

#include <memory>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <utility>

namespace marlo::systems {

// Human-readable name of a C++ type, for error messages.
std::string PrettyTypeName(const char* mangled_name);
inline std::string PrettyTypeName(const std::type_info& type) {
  return PrettyTypeName(type.name());
}

template <class T>
class Value;

class AbstractValue {
 public:
  virtual ~AbstractValue() = default;
  virtual std::unique_ptr<AbstractValue> Clone() const = 0;
  // Copies `other`'s value into this one; both must hold the same type.
  virtual void SetFrom(const AbstractValue& other) = 0;
  virtual const std::type_info& type() const = 0;
  std::string type_name() const { return PrettyTypeName(type()); }

  template <class T>
  const T& get_value() const {
    return checked_cast<T>().value_;
  }
  template <class T>
  T& get_mutable_value() {
    return const_cast<Value<T>&>(checked_cast<T>()).value_;
  }
  template <class T>
  static std::unique_ptr<AbstractValue> Make(T value) {
    return std::make_unique<Value<T>>(std::move(value));
  }

 private:
  template <class T>
  const Value<T>& checked_cast() const {
    if (type() != typeid(T)) {
      throw std::logic_error("AbstractValue: holds a value of type " + type_name() +
                             " but was read as " + PrettyTypeName(typeid(T)));
    }
    return static_cast<const Value<T>&>(*this);
  }
};

template <class T>
class Value final : public AbstractValue {
 public:
  explicit Value(T value) : value_(std::move(value)) {}
  std::unique_ptr<AbstractValue> Clone() const override {
    return std::make_unique<Value<T>>(value_);
  }
  void SetFrom(const AbstractValue& other) override { value_ = other.get_value<T>(); }
  const std::type_info& type() const override { return typeid(T); }

 private:
  friend class AbstractValue;
  T value_;
};

}  // namespace marlo::systems
