#pragma once
// MarloPlant: the simulated MARLO (plants/simbody/marlo_multibody.h) as a
// sampled block.
//
//                    +----------------------------+
//   motor_torque --->|                            |---> sensors       (MarloSensorMessage)
//   (6, motor side)  |         MarloPlant         |
//   external_force ->|  engine, one period per    |---> ground_truth  (MarloGroundTruth)
//   (3, world, N;    |  update, inputs held       |
//    optional)       +----------------------------+
//
// motor_torque: motor-side torques in the order of systems/messages/
//   marlo_messages.h (saturated at each motor's limit, then geared).
// external_force: a push at the torso link's own centre of mass (not the
//   torso body's, which on the planar plant includes the hips), world frame;
//   zero when unconnected.
// sensors: what the robot would send (encoders, IMU, leg force estimate).
// ground_truth: torso pose and twist, motor angles and rates, feet, contact
//   forces, energy, loop closure error, centre of mass (abstract value).
//
// Timing: a periodic unrestricted update every `period`, first at t = period.
// The update at t_k advances the engine from t_k - period to t_k with the inputs
// it reads at t_k (held: a zero-order hold), so after the updates of an
// instant the outputs show the state at the context's time. A controller's
// discrete update at t_k (which the simulator runs after the unrestricted
// ones) therefore sees the plant at t_k, and its output is applied over
// [t_k, t_{k+1}]. Neither output depends on the inputs at the same instant.
//
// The engine is MarloPlantOptions::engine's: the joint-space dynamics
// (default) or Simbody; both compute the same plant (docs/plant.md).
//
// State: the whole engine state is the context's abstract state 0 (a
// MarloPlantState), and abstract state 1 keeps the outputs computed from it;
// the System stays const. Each context lazily gets its own
// engine as scratch, which reloads the context's state only when it
// does not already hold it (after a context copy, a reset, a replay), so the
// usual step costs one engine advance plus one state copy.

#include <memory>

#include "plants/model/robot_description.h"
#include "plants/simbody/marlo_multibody.h"
#include "plants/terrain/terrain.h"
#include "systems/framework/leaf_system.h"
#include "systems/messages/marlo_messages.h"

namespace marlo::plants {

class MarloPlant : public systems::LeafSystem {
 public:
  // The initial state is MarloMultibody's default standing pose (legs 0.9 m,
  // feet on the terrain); set another with SetPose.
  MarloPlant(const RobotDescription& robot, const Terrain& terrain,
             const MarloPlantOptions& options = {}, std::string name = "marlo_plant");
  ~MarloPlant() override;

  const systems::InputPort& motor_torque_input() const { return get_input_port(0); }
  const systems::InputPort& external_force_input() const { return get_input_port(1); }
  const systems::OutputPort& sensors_output() const { return get_output_port(0); }
  const systems::OutputPort& ground_truth_output() const { return get_output_port(1); }

  const MarloPlantOptions& options() const { return options_; }

  // Writes `pose` (at `time`, normally the context's) into the context's
  // plant state. Throws like MarloMultibody::SetPose.
  void SetPose(systems::Context* context, const MarloPose& pose) const;
  // A standing pose for this plant (see MarloMultibody::StandingPose).
  MarloPose StandingPose(double leg_length, double x = 0, double y = 0, double foot_sink = 0) const;
  const MarloPlantState& GetPlantState(const systems::Context& context) const;

 private:
  struct EngineSlot;
  struct Outputs {
    systems::MarloSensorMessage sensors;
    MarloGroundTruth ground_truth;
  };
  MarloMultibody& Engine(const systems::Context& context) const;
  void Update(const systems::Context& context, systems::State* state) const;
  void CalcSensors(const systems::Context& context, systems::MarloSensorMessage* out) const;
  void CalcGroundTruth(const systems::Context& context, MarloGroundTruth* out) const;

  RobotDescription robot_;
  std::shared_ptr<const Terrain> terrain_;
  MarloPlantOptions options_;
  std::unique_ptr<MarloMultibody> prototype_;  // for poses and the initial state
  int state_index_ = 0;
  int engine_index_ = 0;
  int outputs_index_ = 0;
};

}  // namespace marlo::plants
