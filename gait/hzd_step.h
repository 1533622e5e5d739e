#pragma once
// One step on the hybrid zero dynamics of the rigid planar model: the four
// actuated coordinates follow their Bezier virtual constraints exactly, the
// underactuated torso pitch theta follows from the unactuated row of the
// single-support dynamics, integrated with fixed-step RK4; then the swing
// foot touches down and the impact map relabels the legs. Westervelt et al.
// 2007, Sec. 6.3, with the time phase s = t / T.
//
// This is the optimizer's model of a step (shooting). The independent check
// of a finished gait is gait_verifier.h, which integrates the full 5-DOF
// closed loop with its own integrator.

#include <array>
#include <vector>

#include "gait/bezier.h"
#include "plants/rigid/planar_rigid_model.h"

namespace marlo::gait {

// The actuated coordinates' Bezier coefficients of one step that are free:
// c2..c5 of (qLA_st, qLA_sw, qKA_st, qKA_sw). c0 and c1 are fixed by the
// step's initial state (position and rate continuity at the impact).
using FreeCoefficients = Eigen::Matrix<double, 4, 4>;  // (actuated joint, k - 2)

// One sample of a simulated step.
struct StepSample {
  double t = 0;
  Vector5d q = Vector5d::Zero();
  Vector5d dq = Vector5d::Zero();
  Vector5d ddq = Vector5d::Zero();
  plants::MotorVector u = plants::MotorVector::Zero();     // motor side, N m
  Eigen::Vector2d ground_force = Eigen::Vector2d::Zero();  // (tangential, normal), N
  Eigen::Vector2d swing_foot = Eigen::Vector2d::Zero();    // relative to the stance foot, m
};

struct StepResult {
  std::vector<StepSample> samples;      // at t_k = k T / N, k = 0..N
  Vector5d q_minus = Vector5d::Zero();  // just before touchdown
  Vector5d dq_minus = Vector5d::Zero();
  plants::ImpactResult impact;      // relabelled post-impact state and impulse
  double cost = 0;                  // integral of |u|^2 dt over the step (Simpson)
  double torso_pitch_integral = 0;  // integral of theta^2 dt over the step (Simpson)
  bool finite = true;               // false if the integration blew up
};

// Simulates steps on the HZD. Holds a reference to the model (one per thread:
// the model is const, but keep one simulator per worker for clarity).
class HzdStepSimulator {
 public:
  // rk4_steps must be a multiple of 4 (nodes at T/4, T/2 and 3T/4, where the
  // terrain under the swing foot changes and the clearance is measured;
  // Simpson's rule for the cost needs it even). Throws
  // std::invalid_argument otherwise, or if the model's input matrix acts on
  // theta (this formulation needs theta unactuated).
  HzdStepSimulator(const plants::PlanarRigidModel& model, int rk4_steps);

  const plants::PlanarRigidModel& model() const { return model_; }
  int rk4_steps() const { return rk4_steps_; }

  // The full Bezier gait of a step from its initial state and free
  // coefficients; theta's set is left zero (FitTheta fills it).
  BezierGait ActuatedGait(const Vector5d& q0, const Vector5d& dq0, const FreeCoefficients& free,
                          double step_duration) const;

  // Simulates the step from (q0, dq0) with the actuated coordinates on the
  // Bezier of `gait` (theta's set unused). Fills `result` (reusing its
  // storage).
  void Simulate(const Vector5d& q0, const Vector5d& dq0, const BezierGait& gait,
                StepResult& result) const;

  // theta's acceleration and the motor torques that keep the actuated
  // coordinates on q^d(t), at state (theta, theta_dot).
  struct ZeroDynamics {
    double theta_ddot = 0;
    plants::MotorVector u = plants::MotorVector::Zero();
  };
  ZeroDynamics Evaluate(const JointSample& desired, double theta, double theta_dot,
                        bool with_torques) const;

 private:
  const plants::PlanarRigidModel& model_;
  int rk4_steps_;
  Eigen::Matrix4d actuated_input_inverse_;
};

// Least-squares degree-5 Bezier fit of theta(t) over the samples; writes it
// into gait's theta set and returns the largest |theta - fit| at the samples.
double FitTheta(const std::vector<StepSample>& samples, double step_duration, BezierGait& gait);

}  // namespace marlo::gait
