#pragma once
// LeafSystem: the base class of every block that computes. A block declares,
// in its constructor, its ports, state, parameters and events; the framework
// allocates them in each Context and calls the block's const callbacks.
//
//   class Gain2 : public LeafSystem {
//    public:
//     Gain2() : LeafSystem("gain2") {
//       DeclareVectorInputPort("u", 1);
//       DeclareVectorOutputPort("y", 1, &Gain2::CalcY, DirectFeedthrough::From({"u"}));
//     }
//    private:
//     void CalcY(const Context& c, Eigen::VectorXd* y) const {
//       *y = 2 * get_input_port(0).Eval(c);
//     }
//   };
//
// Rules: callbacks are const and read only the context they are given;
// outputs are memoized per context until anything in it changes; an output
// declares which inputs it reads at the same instant (default: all of them),
// which is what the DiagramBuilder's algebraic-loop check relies on.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "systems/framework/event.h"
#include "systems/framework/system.h"

namespace marlo::systems {

struct InputPortOptions {
  std::vector<std::string> element_names;  // empty, or one per element
  bool optional = false;                   // an optional input may stay unconnected
};

class LeafSystem : public System {
 public:
  ~LeafSystem() override;

  bool HasDirectFeedthrough(int input, int output) const override;
  void CollectLeaves(Context* context, std::vector<LeafAndContext>* leaves) const override;
  const AbstractValue& EvalOutput(const Context& context, int output) const override;

  // --- What the simulator reads. ---
  int num_continuous_states() const { return static_cast<int>(initial_continuous_.size()); }
  void CalcTimeDerivatives(const Context& context, Eigen::VectorXd* derivatives) const;
  const std::vector<PeriodicEvent>& periodic_events() const { return periodic_events_; }
  const std::vector<PublishCallback>& per_step_publish_events() const { return per_step_; }
  const std::vector<EventHandler>& initialization_events() const { return initialization_; }
  const std::vector<WitnessFunction>& witness_functions() const { return witnesses_; }

 protected:
  explicit LeafSystem(std::string name);

  // --- Ports. ---
  const InputPort& DeclareVectorInputPort(std::string name, int size,
                                          InputPortOptions options = {});
  template <class T>
  const InputPort& DeclareAbstractInputPort(std::string name, bool optional = false) {
    return AddInputPort(std::move(name), PortSignature{PortKind::kAbstract, 0, typeid(T)}, {},
                        optional);
  }

  using VectorCalc = std::function<void(const Context&, Eigen::VectorXd*)>;
  const OutputPort& DeclareVectorOutputPort(
      std::string name, int size, VectorCalc calc,
      DirectFeedthrough feedthrough = DirectFeedthrough::All(),
      std::vector<std::string> element_names = {});
  template <class S>
  const OutputPort& DeclareVectorOutputPort(
      std::string name, int size, void (S::*calc)(const Context&, Eigen::VectorXd*) const,
      DirectFeedthrough feedthrough = DirectFeedthrough::All(),
      std::vector<std::string> element_names = {}) {
    return DeclareVectorOutputPort(std::move(name), size, Bind(calc), std::move(feedthrough),
                                   std::move(element_names));
  }

  // `model` gives the type and the initial value of the output's storage.
  template <class T>
  const OutputPort& DeclareAbstractOutputPort(
      std::string name, T model, std::function<void(const Context&, T*)> calc,
      DirectFeedthrough feedthrough = DirectFeedthrough::All()) {
    return AddAbstractOutput(
        std::move(name), PortSignature{PortKind::kAbstract, 0, typeid(T)}, {},
        AbstractValue::Make<T>(std::move(model)),
        [calc = std::move(calc)](const Context& context, AbstractValue* value) {
          calc(context, &value->get_mutable_value<T>());
        },
        std::move(feedthrough));
  }
  template <class T, class S>
  const OutputPort& DeclareAbstractOutputPort(
      std::string name, T model, void (S::*calc)(const Context&, T*) const,
      DirectFeedthrough feedthrough = DirectFeedthrough::All()) {
    return DeclareAbstractOutputPort<T>(std::move(name), std::move(model),
                                        std::function<void(const Context&, T*)>(Bind(calc)),
                                        std::move(feedthrough));
  }

  // --- State and parameters; each returns the index to read it back. ---
  // Continuous state is one vector per system, declared at most once.
  void DeclareContinuousState(const Eigen::VectorXd& initial_value);
  void DeclareContinuousState(int size) { DeclareContinuousState(Eigen::VectorXd::Zero(size)); }
  int DeclareDiscreteState(const Eigen::VectorXd& initial_value);
  template <class T>
  int DeclareAbstractState(T initial_value) {
    initial_abstract_.push_back(AbstractValue::Make<T>(std::move(initial_value)));
    return static_cast<int>(initial_abstract_.size()) - 1;
  }
  int DeclareNumericParameter(const Eigen::VectorXd& default_value);
  // Per-context work storage (see Context::get_scratch).
  template <class T>
  int DeclareScratch(T initial_value) {
    scratch_models_.push_back(AbstractValue::Make<T>(std::move(initial_value)));
    return static_cast<int>(scratch_models_.size()) - 1;
  }

  // --- Events (order and timing: systems/analysis/simulator.h). ---
  void DeclarePeriodicPublishEvent(double period, double offset, PublishCallback callback);
  void DeclarePeriodicDiscreteUpdateEvent(double period, double offset,
                                          DiscreteUpdateCallback callback);
  void DeclarePeriodicUnrestrictedUpdateEvent(double period, double offset,
                                              UnrestrictedUpdateCallback callback);
  void DeclarePerStepPublishEvent(PublishCallback callback);
  void DeclareInitializationPublishEvent(PublishCallback callback);
  void DeclareInitializationDiscreteUpdateEvent(DiscreteUpdateCallback callback);
  void DeclareInitializationUnrestrictedUpdateEvent(UnrestrictedUpdateCallback callback);
  void DeclareWitnessFunction(std::string name, WitnessDirection direction,
                              std::function<double(const Context&)> guard,
                              UnrestrictedUpdateCallback on_trigger);

  // Time derivatives of the continuous state; `derivatives` is pre-sized.
  virtual void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* derivatives) const;

  // Adapts a const member function of the derived class to a callback:
  //   DeclarePeriodicDiscreteUpdateEvent(1e-3, 0, Bind(&MyBlock::Update));
  template <class S, class R, class... Args>
  std::function<R(Args...)> Bind(R (S::*method)(Args...) const) const {
    const S* self = static_cast<const S*>(this);
    return [self, method](Args... args) -> R { return (self->*method)(args...); };
  }

 private:
  using AbstractCalc = std::function<void(const Context&, AbstractValue*)>;
  struct OutputDecl {
    AbstractCalc calc;
    std::unique_ptr<AbstractValue> model;
    DirectFeedthrough feedthrough = DirectFeedthrough::All();
  };

  const OutputPort& AddAbstractOutput(std::string name, PortSignature signature,
                                      std::vector<std::string> element_names,
                                      std::unique_ptr<AbstractValue> model, AbstractCalc calc,
                                      DirectFeedthrough feedthrough);
  std::unique_ptr<Context> DoCreateContext() const final;
  static void CheckPeriod(const std::string& system, double period, double offset);

  std::vector<OutputDecl> output_decls_;
  Eigen::VectorXd initial_continuous_;
  bool continuous_declared_ = false;
  std::vector<Eigen::VectorXd> initial_discrete_;
  std::vector<std::unique_ptr<AbstractValue>> initial_abstract_;
  std::vector<Eigen::VectorXd> default_parameters_;
  std::vector<std::unique_ptr<AbstractValue>> scratch_models_;
  std::vector<PeriodicEvent> periodic_events_;
  std::vector<PublishCallback> per_step_;
  std::vector<EventHandler> initialization_;
  std::vector<WitnessFunction> witnesses_;
};

}  // namespace marlo::systems
