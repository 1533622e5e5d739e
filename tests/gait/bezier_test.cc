#include "gait/bezier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace marlo::gait {
namespace {

// Degree elevation: s^m = sum_k C(k, m) / C(5, m) b_k(s).
BezierCoefficients MonomialCoefficients(int m) {
  auto choose = [](int n, int r) {
    if (r > n) return 0.0;
    double c = 1;
    for (int i = 0; i < r; ++i) c = c * (n - i) / (i + 1);
    return c;
  };
  BezierCoefficients c;
  for (int k = 0; k <= 5; ++k) c[k] = choose(k, m) / choose(5, m);
  return c;
}

TEST(BezierTest, ReproducesMonomialsAndTheirDerivatives) {
  for (int m = 0; m <= 5; ++m) {
    const BezierCoefficients c = MonomialCoefficients(m);
    for (double s : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      const BezierPoint p = EvaluateBezier(c, s);
      EXPECT_NEAR(p.value, std::pow(s, m), 1e-14) << "m=" << m << " s=" << s;
      const double d1 = m >= 1 ? m * std::pow(s, m - 1) : 0.0;
      const double d2 = m >= 2 ? m * (m - 1) * std::pow(s, m - 2) : 0.0;
      EXPECT_NEAR(p.d_ds, d1, 1e-13) << "m=" << m << " s=" << s;
      EXPECT_NEAR(p.d2_ds2, d2, 1e-12) << "m=" << m << " s=" << s;
    }
  }
}

TEST(BezierTest, BernsteinBasisIsAPartitionOfUnity) {
  for (double s : {0.0, 0.2, 0.6, 1.0}) {
    EXPECT_NEAR(BernsteinBasis(s).sum(), 1.0, 1e-15);
  }
  EXPECT_DOUBLE_EQ(BernsteinBasis(0.0)[0], 1.0);
  EXPECT_DOUBLE_EQ(BernsteinBasis(1.0)[5], 1.0);
}

TEST(BezierTest, EndpointPropertiesMatchTheControlPoints) {
  BezierCoefficients c;
  c << 0.3, -0.1, 0.7, 0.2, 1.1, -0.4;
  const BezierPoint p0 = EvaluateBezier(c, 0.0);
  const BezierPoint p1 = EvaluateBezier(c, 1.0);
  EXPECT_DOUBLE_EQ(p0.value, c[0]);
  EXPECT_DOUBLE_EQ(p1.value, c[5]);
  EXPECT_NEAR(p0.d_ds, 5 * (c[1] - c[0]), 1e-14);
  EXPECT_NEAR(p1.d_ds, 5 * (c[5] - c[4]), 1e-14);
  EXPECT_NEAR(p0.d2_ds2, 20 * (c[2] - 2 * c[1] + c[0]), 1e-13);
  EXPECT_NEAR(p1.d2_ds2, 20 * (c[5] - 2 * c[4] + c[3]), 1e-13);
}

TEST(BezierTest, SetBoundaryGivesTheRequestedTimeRates) {
  BezierCoefficients c = BezierCoefficients::Zero();
  const double T = 0.35;
  SetBezierBoundary(0.2, -1.5, 0.4, 2.5, T, c);
  const BezierPoint p0 = EvaluateBezier(c, 0.0);
  const BezierPoint p1 = EvaluateBezier(c, 1.0);
  EXPECT_NEAR(p0.value, 0.2, 1e-15);
  EXPECT_NEAR(p0.d_ds / T, -1.5, 1e-13);
  EXPECT_NEAR(p1.value, 0.4, 1e-15);
  EXPECT_NEAR(p1.d_ds / T, 2.5, 1e-13);
}

TEST(BezierTest, FitRecoversAQuinticExactly) {
  BezierCoefficients c;
  c << 0.1, 0.5, -0.3, 0.8, 0.2, -0.6;
  std::vector<double> s, y;
  for (int j = 0; j <= 20; ++j) {
    s.push_back(j / 20.0);
    y.push_back(EvaluateBezier(c, s.back()).value);
  }
  const BezierCoefficients fit = FitBezier(s, y);
  EXPECT_LT((fit - c).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(BezierTest, FitOfANonPolynomialIsTheLeastSquaresOne) {
  // sin is not a quintic: the fit's residual is orthogonal to the basis.
  std::vector<double> s, y;
  for (int j = 0; j <= 40; ++j) {
    s.push_back(j / 40.0);
    y.push_back(std::sin(3.0 * s.back()));
  }
  const BezierCoefficients fit = FitBezier(s, y);
  BezierCoefficients normal = BezierCoefficients::Zero();
  double max_error = 0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double r = y[j] - EvaluateBezier(fit, s[j]).value;
    normal += r * BernsteinBasis(s[j]);
    max_error = std::max(max_error, std::abs(r));
  }
  EXPECT_LT(normal.cwiseAbs().maxCoeff(), 1e-12);
  // Chebyshev's bound for the best quintic on [0, 1] is 3^6 / (6! 2^11) = 5e-4;
  // least squares on a grid stays within a small factor of it.
  EXPECT_LT(max_error, 1e-3);
}

TEST(BezierTest, FitRefusesBadInput) {
  const std::vector<double> s = {0, 0.5, 1}, y = {0, 1, 2};
  EXPECT_THROW(FitBezier(s, y), std::invalid_argument);
  const std::vector<double> s6 = {0, 0.2, 0.4, 0.6, 0.8, 1}, y5 = {0, 1, 2, 3, 4};
  try {
    FitBezier(s6, y5);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "FitBezier: 6 phases but 5 values");
  }
  std::vector<double> y6 = {0, 1, NAN, 3, 4, 5};
  try {
    FitBezier(s6, y6);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "FitBezier: sample 2 is not finite");
  }
  const std::vector<double> repeated = {0, 0, 0, 1, 1, 1, 1};
  const std::vector<double> y7(7, 1.0);
  EXPECT_THROW(FitBezier(repeated, y7), std::invalid_argument);
}

TEST(BezierGaitTest, AlphaOrderingIsSixCoefficientsPerJoint) {
  EXPECT_EQ(kAlphaSize, 30);
  EXPECT_EQ(AlphaIndex(kTheta, 0), 0);
  EXPECT_EQ(AlphaIndex(kStanceLegAngle, 0), 6);
  EXPECT_EQ(AlphaIndex(kSwingKneeAngle, 5), 29);
  const auto names = AlphaNames();
  EXPECT_EQ(names[0], "alpha_theta_0");
  EXPECT_EQ(names[7], "alpha_qLA_st_1");
  EXPECT_EQ(names[29], "alpha_qKA_sw_5");
}

TEST(BezierGaitTest, TimeDerivativesScaleWithTheStepDuration) {
  BezierGait gait;
  gait.step_duration = 0.35;
  for (int i = 0; i < kJointCount; ++i) {
    // q_i(s) = (i + 1) s^2, so q_i(t) = (i + 1) (t / T)^2.
    gait.set_coefficients(i, (i + 1.0) * MonomialCoefficients(2));
  }
  const double T = gait.step_duration;
  const double t = 0.21;
  const JointSample q = gait.Evaluate(t);
  for (int i = 0; i < kJointCount; ++i) {
    EXPECT_NEAR(q.q[i], (i + 1) * std::pow(t / T, 2), 1e-14);
    EXPECT_NEAR(q.qdot[i], (i + 1) * 2 * t / (T * T), 1e-13);
    EXPECT_NEAR(q.qddot[i], (i + 1) * 2 / (T * T), 1e-11);
  }
  EXPECT_EQ(gait.coefficients(2), 3.0 * MonomialCoefficients(2));
}

TEST(BezierGaitTest, EachJointFollowsItsOwnCoefficients) {
  // Joint i follows s^(i + 1): a mix-up of joints or of the value and
  // derivative weights shows at once.
  BezierGait gait;
  gait.step_duration = 0.35;
  for (int i = 0; i < kJointCount; ++i) gait.set_coefficients(i, MonomialCoefficients(i + 1));
  const double T = gait.step_duration;
  for (const double t : {0.0, 0.07, 0.2, 0.35}) {
    const double s = t / T;
    const JointSample q = gait.Evaluate(t);
    for (int i = 0; i < kJointCount; ++i) {
      const int m = i + 1;
      EXPECT_NEAR(q.q[i], std::pow(s, m), 1e-14) << "joint " << i << " t=" << t;
      EXPECT_NEAR(q.qdot[i], m * std::pow(s, m - 1) / T, 1e-12) << "joint " << i << " t=" << t;
      const double d2 = m >= 2 ? m * (m - 1) * std::pow(s, m - 2) / (T * T) : 0.0;
      EXPECT_NEAR(q.qddot[i], d2, 1e-10) << "joint " << i << " t=" << t;
      const BezierPoint p = EvaluateBezier(gait.coefficients(i), s);
      EXPECT_NEAR(q.q[i], p.value, 1e-15);
    }
  }
}

TEST(BezierGaitTest, HoldsTheEndValuesOutsideTheStep) {
  BezierGait gait;
  for (int i = 0; i < kJointCount; ++i) gait.set_coefficients(i, MonomialCoefficients(1));
  const JointSample late = gait.Evaluate(0.5);
  const JointSample early = gait.Evaluate(-0.1);
  for (int i = 0; i < kJointCount; ++i) {
    EXPECT_DOUBLE_EQ(late.q[i], 1.0);
    EXPECT_DOUBLE_EQ(late.qdot[i], 0.0);
    EXPECT_DOUBLE_EQ(early.q[i], 0.0);
    EXPECT_DOUBLE_EQ(early.qdot[i], 0.0);
  }
  gait.step_duration = 0;
  EXPECT_THROW(gait.Evaluate(0.1), std::invalid_argument);
}

}  // namespace
}  // namespace marlo::gait
