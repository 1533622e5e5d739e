#include "gait/bezier.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marlo::gait {
namespace {

constexpr std::array<double, kBezierCoefficientCount> kBinomial = {1, 5, 10, 10, 5, 1};

}  // namespace

BezierCoefficients BernsteinBasis(double s) {
  BezierCoefficients b;
  const double r = 1.0 - s;
  for (int k = 0; k < kBezierCoefficientCount; ++k) {
    b[k] = kBinomial[k] * std::pow(s, k) * std::pow(r, kBezierDegree - k);
  }
  return b;
}

BezierPoint EvaluateBezier(const BezierCoefficients& c, double s) {
  // Differences of the control points give the derivative curves (degree 4
  // and 3), which keeps the evaluation exact and cheap.
  const double r = 1.0 - s;
  BezierPoint p;
  for (int k = 0; k <= 5; ++k) {
    p.value += c[k] * kBinomial[k] * std::pow(s, k) * std::pow(r, 5 - k);
  }
  constexpr std::array<double, 5> kBinomial4 = {1, 4, 6, 4, 1};
  for (int k = 0; k <= 4; ++k) {
    p.d_ds += 5.0 * (c[k + 1] - c[k]) * kBinomial4[k] * std::pow(s, k) * std::pow(r, 4 - k);
  }
  constexpr std::array<double, 4> kBinomial3 = {1, 3, 3, 1};
  for (int k = 0; k <= 3; ++k) {
    p.d2_ds2 += 20.0 * (c[k + 2] - 2.0 * c[k + 1] + c[k]) * kBinomial3[k] * std::pow(s, k) *
                std::pow(r, 3 - k);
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
  const double inv_t = 1.0 / step_duration;
  JointSample out;
  for (int i = 0; i < kJointCount; ++i) {
    const BezierPoint p = EvaluateBezier(coefficients(i), s);
    out.q[i] = p.value;
    if (inside) {
      out.qdot[i] = p.d_ds * inv_t;
      out.qddot[i] = p.d2_ds2 * inv_t * inv_t;
    }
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
