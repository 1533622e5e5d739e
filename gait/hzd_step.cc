#include "gait/hzd_step.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

namespace marlo::gait {

HzdStepSimulator::HzdStepSimulator(const plants::PlanarRigidModel& model, int rk4_steps)
    : model_(model), rk4_steps_(rk4_steps) {
  if (rk4_steps < 4 || rk4_steps % 4 != 0) {
    throw std::invalid_argument("HzdStepSimulator: rk4_steps must be a multiple of 4, found " +
                                std::to_string(rk4_steps));
  }
  const plants::PlanarInputMatrix& b = model.InputMatrix();
  if (b.row(0).cwiseAbs().maxCoeff() > 1e-12) {
    throw std::invalid_argument(
        "HzdStepSimulator: the model's input matrix acts on theta; the HZD formulation needs "
        "theta unactuated");
  }
  const Eigen::Matrix4d actuated = b.bottomRows<4>();
  Eigen::FullPivLU<Eigen::Matrix4d> lu(actuated);
  if (!lu.isInvertible()) {
    throw std::invalid_argument("HzdStepSimulator: the actuated rows of B are singular");
  }
  actuated_input_inverse_ = lu.inverse();
}

BezierGait HzdStepSimulator::ActuatedGait(const Vector5d& q0, const Vector5d& dq0,
                                          const FreeCoefficients& free,
                                          double step_duration) const {
  BezierGait gait;
  gait.step_duration = step_duration;
  for (int a = 0; a < 4; ++a) {
    const int joint = a + 1;
    BezierCoefficients c;
    c[0] = q0[joint];
    c[1] = q0[joint] + dq0[joint] * step_duration / kBezierDegree;
    for (int k = 2; k <= 5; ++k) c[k] = free(a, k - 2);
    gait.set_coefficients(joint, c);
  }
  return gait;
}

HzdStepSimulator::ZeroDynamics HzdStepSimulator::Evaluate(const JointSample& desired, double theta,
                                                          double theta_dot,
                                                          bool with_torques) const {
  plants::PlanarVector q = desired.q;
  plants::PlanarVector dq = desired.qdot;
  q[kTheta] = theta;
  dq[kTheta] = theta_dot;
  const plants::SingleSupportDynamics dyn = model_.SingleSupport(q, dq);
  // Row 0 carries no motor torque: M_00 theta_dd + M_0a qdd_a + bias_0 = 0.
  ZeroDynamics out;
  const Eigen::Vector4d qdd_a = desired.qddot.tail<4>();
  out.theta_ddot = -(dyn.mass.row(0).tail<4>().dot(qdd_a) + dyn.bias[0]) / dyn.mass(0, 0);
  if (with_torques) {
    const Eigen::Vector4d rhs = dyn.mass.bottomLeftCorner<4, 1>() * out.theta_ddot +
                                dyn.mass.bottomRightCorner<4, 4>() * qdd_a + dyn.bias.tail<4>();
    out.u = actuated_input_inverse_ * rhs;
  }
  return out;
}

void HzdStepSimulator::Simulate(const Vector5d& q0, const Vector5d& dq0, const BezierGait& gait,
                                StepResult& result) const {
  const int n = rk4_steps_;
  const double period = gait.step_duration;
  const double dt = period / n;
  result.samples.resize(n + 1);
  result.finite = true;
  double theta = q0[kTheta];
  double theta_dot = dq0[kTheta];

  auto fill_sample = [&](int k, double t, const JointSample& desired, double th, double thd) {
    StepSample& s = result.samples[k];
    const ZeroDynamics z = Evaluate(desired, th, thd, true);
    s.t = t;
    s.q = desired.q;
    s.dq = desired.qdot;
    s.ddq = desired.qddot;
    s.q[kTheta] = th;
    s.dq[kTheta] = thd;
    s.ddq[kTheta] = z.theta_ddot;
    s.u = z.u;
    s.ground_force = model_.GroundForce(s.q, s.dq, s.ddq);
    s.swing_foot = model_.SwingFootPosition(s.q);
    return z.theta_ddot;
  };

  // The desired motion at the end of one RK4 step is the next one's start.
  JointSample d0 = gait.Evaluate(0.0);
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const JointSample dh = gait.Evaluate(t + 0.5 * dt);
    const JointSample d1 = gait.Evaluate((k + 1) * dt);
    // The stage at the node doubles as the sample there.
    const double a1 = fill_sample(k, t, d0, theta, theta_dot);
    const double v1 = theta_dot;
    const double v2 = theta_dot + 0.5 * dt * a1;
    const double a2 = Evaluate(dh, theta + 0.5 * dt * v1, v2, false).theta_ddot;
    const double v3 = theta_dot + 0.5 * dt * a2;
    const double a3 = Evaluate(dh, theta + 0.5 * dt * v2, v3, false).theta_ddot;
    const double v4 = theta_dot + dt * a3;
    const double a4 = Evaluate(d1, theta + dt * v3, v4, false).theta_ddot;
    theta += dt / 6.0 * (v1 + 2 * v2 + 2 * v3 + v4);
    theta_dot += dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
    if (!std::isfinite(theta) || !std::isfinite(theta_dot)) {
      result.finite = false;
      return;
    }
    d0 = d1;
  }
  // The last node is the pre-impact state: evaluate it with the Bezier's
  // final rates (t = T inside the phase), not the held values past T.
  const JointSample d_end = gait.Evaluate(period);
  fill_sample(n, period, d_end, theta, theta_dot);
  result.q_minus = result.samples[n].q;
  result.dq_minus = result.samples[n].dq;
  result.impact = model_.Impact(result.q_minus, result.dq_minus);

  // Simpson's rule on the nodes.
  double integral = 0, pitch_integral = 0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    integral += w * result.samples[k].u.squaredNorm();
    pitch_integral += w * result.samples[k].q[kTheta] * result.samples[k].q[kTheta];
  }
  result.cost = integral * dt / 3.0;
  result.torso_pitch_integral = pitch_integral * dt / 3.0;
  result.finite = result.impact.dq.allFinite() && std::isfinite(result.cost);
}

double FitTheta(const std::vector<StepSample>& samples, double step_duration, BezierGait& gait) {
  std::vector<double> s(samples.size()), y(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    s[k] = samples[k].t / step_duration;
    y[k] = samples[k].q[kTheta];
  }
  const BezierCoefficients c = FitBezier(s, y);
  gait.set_coefficients(kTheta, c);
  double worst = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    worst = std::max(worst, std::abs(EvaluateBezier(c, s[k]).value - y[k]));
  }
  return worst;
}

}  // namespace marlo::gait
