#pragma once
// Degree-5 Bezier virtual constraints in a time phase s = t / T.
//
// The paper parametrizes one step of walking by alpha, 30 numbers: 5 sets of
// 6 Bezier coefficients, one set per planar configuration variable, in the
// order of the rigid design model's q:
//
//   q = (theta, qLA_stance, qLA_swing, qKA_stance, qKA_swing)
//   index i = 0      1           2          3           4
//
//   alpha[6 * i + k] is Bezier coefficient k (k = 0..5) of q_i.
//
// Policies, gait libraries and the HZD tracker all share this ordering
// (kAlphaIndex below spells it out). The first four sets after theta are the
// virtual constraints the motors enforce; theta's set is the nominal course of
// the underactuated degree of freedom (a least-squares fit, see FitBezier).
//
// Phase: s = t / T, clamped to [0, 1]. Past T (a late impact) the desired
// trajectory is held at its final value with zero rate, as the Michigan lab's
// time-phase controllers do; before t = 0 it is held at its initial value.

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>

namespace marlo::gait {

inline constexpr int kBezierDegree = 5;
inline constexpr int kBezierCoefficientCount = kBezierDegree + 1;         // 6
inline constexpr int kJointCount = 5;                                     // planar q
inline constexpr int kAlphaSize = kJointCount * kBezierCoefficientCount;  // 30
// Table I: every step lasts T = 0.35 s.
inline constexpr double kStepDuration = 0.35;

// Indices into q (and into the sets of alpha).
enum JointIndex : int {
  kTheta = 0,
  kStanceLegAngle = 1,
  kSwingLegAngle = 2,
  kStanceKneeAngle = 3,
  kSwingKneeAngle = 4,
};

// Short names of q's elements, in order; gait libraries name alpha's columns
// "alpha_<joint>_<k>" from these.
inline constexpr std::array<const char*, kJointCount> kJointNames = {"theta", "qLA_st", "qLA_sw",
                                                                     "qKA_st", "qKA_sw"};

// The position of coefficient k of q_joint in alpha.
constexpr int AlphaIndex(int joint, int k) { return kBezierCoefficientCount * joint + k; }

using Vector5d = Eigen::Matrix<double, kJointCount, 1>;
using Alpha = Eigen::Matrix<double, kAlphaSize, 1>;
using BezierCoefficients = Eigen::Matrix<double, kBezierCoefficientCount, 1>;

// A scalar Bezier polynomial and its first two derivatives with respect to s.
struct BezierPoint {
  double value = 0;
  double d_ds = 0;
  double d2_ds2 = 0;
};

// Evaluates sum_k c_k * C(5,k) s^k (1-s)^(5-k) and its s-derivatives at s
// (no clamping; any real s).
BezierPoint EvaluateBezier(const BezierCoefficients& c, double s);

// The Bernstein basis b_k(s) = C(5,k) s^k (1-s)^(5-k), k = 0..5.
BezierCoefficients BernsteinBasis(double s);

// Least-squares degree-5 Bezier through the samples (s_j, y_j); needs at
// least 6 distinct s. Throws std::invalid_argument on mismatched sizes, too
// few samples or non-finite input.
BezierCoefficients FitBezier(std::span<const double> s, std::span<const double> y);

// Coefficients fixed by boundary conditions, with s = t / T: the value and
// time-rate at t = 0 fix c0 and c1; at t = T they fix c4 and c5:
//   y(0) = c0, y'(0) = 5 (c1 - c0) / T, y(T) = c5, y'(T) = 5 (c5 - c4) / T.
void SetBezierBoundary(double value0, double rate0, double value1, double rate1,
                       double step_duration, BezierCoefficients& c);

// Desired joint trajectory of one step.
struct JointSample {
  Vector5d q = Vector5d::Zero();
  Vector5d qdot = Vector5d::Zero();
  Vector5d qddot = Vector5d::Zero();
};

// The virtual constraints of one step: alpha and the step duration.
struct BezierGait {
  Alpha alpha = Alpha::Zero();
  double step_duration = kStepDuration;

  BezierCoefficients coefficients(int joint) const;
  void set_coefficients(int joint, const BezierCoefficients& c);

  // q^d, its time-rate and time-acceleration at time t since the step began
  // (s = t / T clamped to [0, 1]; rates are zero outside).
  JointSample Evaluate(double t) const;
  Vector5d Position(double t) const { return Evaluate(t).q; }
  Vector5d Velocity(double t) const { return Evaluate(t).qdot; }
  Vector5d Acceleration(double t) const { return Evaluate(t).qddot; }
};

// "alpha_<joint>_<k>" for every alpha index, in alpha's order.
std::array<std::string, kAlphaSize> AlphaNames();

}  // namespace marlo::gait
