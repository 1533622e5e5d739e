#include "gait/bezier.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marlo::gait {
namespace {

constexpr std::array<double, kBezierCoefficientCount> kBinomial = {1, 5, 10, 10, 5, 1};

// The weights of the six control points in the value and the first two
// s-derivatives at s: value = sum_k c_k value[k], and so on. Powers by
// repeated multiplication: std::pow here was two thirds of a gait
// optimization's time (it sits inside every zero-dynamics evaluation and
// every 1 kHz controller tick), and one set of weights serves all five joints.
struct BasisWeights {
  std::array<double, kBezierCoefficientCount> value{}, d_ds{}, d2_ds2{};
};

BasisWeights WeightsAt(double s) {
  std::array<double, kBezierCoefficientCount> sp, rp;
  sp[0] = 1.0;
  rp[0] = 1.0;
  const double r = 1.0 - s;
  for (int k = 1; k < kBezierCoefficientCount; ++k) {
    sp[k] = sp[k - 1] * s;
    rp[k] = rp[k - 1] * r;
  }
  // The derivative curves are Bezier curves of degree 4 and 3 on the control
  // points' first and second differences; written per control point:
  //   d/ds: 5 (b4_{k-1} - b4_k),  d2/ds2: 20 (b3_{k-2} - 2 b3_{k-1} + b3_k).
  constexpr std::array<double, 5> kBinomial4 = {1, 4, 6, 4, 1};
  constexpr std::array<double, 4> kBinomial3 = {1, 3, 3, 1};
  auto b4 = [&](int k) { return k < 0 || k > 4 ? 0.0 : kBinomial4[k] * sp[k] * rp[4 - k]; };
  auto b3 = [&](int k) { return k < 0 || k > 3 ? 0.0 : kBinomial3[k] * sp[k] * rp[3 - k]; };
  BasisWeights w;
  for (int k = 0; k < kBezierCoefficientCount; ++k) {
    w.value[k] = kBinomial[k] * sp[k] * rp[kBezierDegree - k];
    w.d_ds[k] = 5.0 * (b4(k - 1) - b4(k));
    w.d2_ds2[k] = 20.0 * (b3(k - 2) - 2.0 * b3(k - 1) + b3(k));
  }
  return w;
}

}  // namespace

BezierCoefficients BernsteinBasis(double s) {
  const BasisWeights w = WeightsAt(s);
  return Eigen::Map<const BezierCoefficients>(w.value.data());
}

BezierPoint EvaluateBezier(const BezierCoefficients& c, double s) {
  const BasisWeights w = WeightsAt(s);
  BezierPoint p;
  for (int k = 0; k < kBezierCoefficientCount; ++k) {
    p.value += c[k] * w.value[k];
    p.d_ds += c[k] * w.d_ds[k];
    p.d2_ds2 += c[k] * w.d2_ds2[k];
  }
  return p;
}

BezierCoefficients FitBezier(std::span<const double> s, std::span<const double> y) {
  if (s.size() != y.size()) {
    throw std::invalid_argument("FitBezier: " + std::to_string(s.size()) + " phases but " +
                                std::to_string(y.size()) + " values");
  }
  if (s.size() < static_cast<std::size_t>(kBezierCoefficientCount)) {
    throw std::invalid_argument("FitBezier: expected at least 6 samples, found " +
                                std::to_string(s.size()));
  }
  Eigen::MatrixXd a(s.size(), kBezierCoefficientCount);
  Eigen::VectorXd b(s.size());
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (!std::isfinite(s[j]) || !std::isfinite(y[j])) {
      throw std::invalid_argument("FitBezier: sample " + std::to_string(j) + " is not finite");
    }
    a.row(j) = BernsteinBasis(s[j]).transpose();
    b[j] = y[j];
  }
  // Column-pivoting QR: rank-deficient input (too few distinct phases) is
  // detected rather than silently fitted.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < kBezierCoefficientCount) {
    throw std::invalid_argument("FitBezier: expected at least 6 distinct phases");
  }
  return qr.solve(b);
}

void SetBezierBoundary(double value0, double rate0, double value1, double rate1,
                       double step_duration, BezierCoefficients& c) {
  c[0] = value0;
  c[1] = value0 + rate0 * step_duration / kBezierDegree;
  c[5] = value1;
  c[4] = value1 - rate1 * step_duration / kBezierDegree;
}

BezierCoefficients BezierGait::coefficients(int joint) const {
  return alpha.segment<kBezierCoefficientCount>(AlphaIndex(joint, 0));
}

void BezierGait::set_coefficients(int joint, const BezierCoefficients& c) {
  alpha.segment<kBezierCoefficientCount>(AlphaIndex(joint, 0)) = c;
}

JointSample BezierGait::Evaluate(double t) const {
  if (!(step_duration > 0)) {
    throw std::invalid_argument("BezierGait: step_duration must be positive, found " +
                                std::to_string(step_duration));
  }
  double s = t / step_duration;
  // A tolerance, so t = k * (T / N) summed up to T still counts as inside.
  const bool inside = s >= -1e-12 && s <= 1.0 + 1e-12;
  s = std::clamp(s, 0.0, 1.0);
  const BasisWeights w = WeightsAt(s);
  // alpha holds each joint's six coefficients contiguously: a 6 x 5 matrix.
  const Eigen::Map<const Eigen::Matrix<double, kBezierCoefficientCount, kJointCount>> c(
      alpha.data());
  using Weights = Eigen::Map<const BezierCoefficients>;
  JointSample out;
  out.q.noalias() = c.transpose() * Weights(w.value.data());
  if (inside) {
    const double inv_t = 1.0 / step_duration;
    out.qdot.noalias() = c.transpose() * Weights(w.d_ds.data());
    out.qdot *= inv_t;
    out.qddot.noalias() = c.transpose() * Weights(w.d2_ds2.data());
    out.qddot *= inv_t * inv_t;
  }
  return out;
}

std::array<std::string, kAlphaSize> AlphaNames() {
  std::array<std::string, kAlphaSize> names;
  for (int i = 0; i < kJointCount; ++i) {
    for (int k = 0; k < kBezierCoefficientCount; ++k) {
      names[AlphaIndex(i, k)] = std::string("alpha_") + kJointNames[i] + "_" + std::to_string(k);
    }
  }
  return names;
}

}  // namespace marlo::gait
