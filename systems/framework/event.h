#pragma once
// Event declarations of a leaf system. The simulator (systems/analysis/
// simulator.h) documents when each kind runs and in which order.

#include <functional>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/state.h"

namespace marlo::systems {

enum class EventKind { kPublish, kDiscreteUpdate, kUnrestrictedUpdate };

using PublishCallback = std::function<void(const Context&)>;
using DiscreteUpdateCallback = std::function<void(const Context&, DiscreteValues*)>;
using UnrestrictedUpdateCallback = std::function<void(const Context&, State*)>;

// One event handler of any kind; exactly the callback of `kind` is set.
struct EventHandler {
  EventKind kind = EventKind::kPublish;
  PublishCallback publish;
  DiscreteUpdateCallback discrete;
  UnrestrictedUpdateCallback unrestricted;
};

// Fires at offset + k * period for k = 0, 1, 2, ... (times computed from k,
// never accumulated, so rates that divide each other coincide exactly).
struct PeriodicEvent {
  double period = 0;
  double offset = 0;
  EventHandler handler;
};

enum class WitnessDirection {
  kPositiveToNegative,  // guard goes from > 0 to <= 0 (an impact: gap closes)
  kNegativeToPositive,  // guard goes from < 0 to >= 0
  kCrossesZero,         // either
};

// A guard function of the continuous state; when it crosses zero in the
// declared direction during integration the simulator localizes the crossing
// time to within the witness time tolerance and then runs `on_trigger`, an
// unrestricted update (an impact map, a mode switch).
struct WitnessFunction {
  std::string name;
  WitnessDirection direction = WitnessDirection::kPositiveToNegative;
  std::function<double(const Context&)> guard;
  UnrestrictedUpdateCallback on_trigger;
};

}  // namespace marlo::systems
