#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "learning/bilinear_interpolator.h"
#include "learning/linear_interpolator.h"

namespace marlo::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(LinearInterpolatorTest, ThePapersEquationsOneAndTwo) {
  LinearInterpolator li("v", {"a", "b"});
  Eigen::MatrixXd x(3, 1), y(3, 2);
  x << 0.4, -0.2, 0.2;  // unsorted on purpose
  y << 4, 40, -2, -20, 2, 20;
  li.Fit(x, y);
  // zeta = (phi - phi_i) / (phi_{i+1} - phi_i) between the neighbours.
  EXPECT_NEAR(li.Predict(Eigen::VectorXd::Constant(1, 0.3))[0], 3.0, 1e-12);
  EXPECT_NEAR(li.Predict(Eigen::VectorXd::Constant(1, -0.1))[1], -10.0, 1e-12);
  EXPECT_EQ(li.Predict(Eigen::VectorXd::Constant(1, 0.2))[0], 2.0);  // a knot exactly
  EXPECT_EQ(li.Predict(Eigen::VectorXd::Constant(1, 9.0))[0], 4.0);  // held at the end
  EXPECT_EQ(li.feature_min()[0], -0.2);
  EXPECT_EQ(li.feature_max()[0], 0.4);
}

TEST(BilinearInterpolatorTest, ReproducesABilinearFunctionOnItsGrid) {
  BilinearInterpolator bi("v", "h", {"f"});
  auto f = [](double v, double h) { return 1 + 2 * v - 3 * h + 4 * v * h; };
  Eigen::MatrixXd x(12, 2), y(12, 1);
  int r = 0;
  for (double v : {-1.0, 0.0, 0.5, 1.0}) {
    for (double h : {-0.1, 0.0, 0.1}) {
      x.row(r) << v, h;
      y(r++, 0) = f(v, h);
    }
  }
  bi.Fit(x, y);
  for (double v : {-0.7, 0.25, 0.9}) {
    for (double h : {-0.05, 0.03}) {
      EXPECT_NEAR(bi.Predict(Eigen::Vector2d(v, h))[0], f(v, h), 1e-12);
    }
  }
}

TEST(BilinearInterpolatorTest, MissingGridPointIsNamed) {
  BilinearInterpolator bi("v", "h", {"f"});
  Eigen::MatrixXd x(3, 2), y(3, 1);
  x << 0, 0, 1, 0, 0, 1;
  y << 1, 2, 3;
  EXPECT_THAT([&] { bi.Fit(x, y); }, ThrowsMessage<std::invalid_argument>(
                                         HasSubstr("no sample at v = 1.000000, h = 1.000000")));
}

TEST(RegressorTest, SaveAndLoadGiveBitIdenticalPredictions) {
  BilinearInterpolator bi("v", "h", {"a", "b"});
  Eigen::MatrixXd x(4, 2), y(4, 2);
  x << 0, 0, 1, 0, 0, 1, 1, 1;
  y << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8;
  bi.Fit(x, y);
  const nlohmann::json json = bi.ToJson();
  auto loaded = Regressor::FromJson(nlohmann::json::parse(json.dump()), "mem");
  EXPECT_EQ(loaded->kind(), "bilinear_interpolation");
  const Eigen::Vector2d q(0.3141592653589793, 0.2718281828459045);
  EXPECT_EQ(loaded->Predict(q), bi.Predict(q));
}

TEST(RegressorTest, WrongFilesAreRefused) {
  nlohmann::json json = {{"kind", "svr"}, {"features", {"v"}}, {"outputs", {"a"}}};
  EXPECT_THAT(
      [&] { Regressor::FromJson(json, "p.json"); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("p.json: unknown regressor kind 'svr'")));
  json = {{"kind", "linear_interpolation"}, {"features", {"v", "h"}}, {"outputs", {"a"}}};
  EXPECT_THAT([&] { Regressor::FromJson(json, "p.json"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("needs 1 feature, the file has 2")));
  json = {{"kind", "linear_interpolation"}, {"outputs", {"a"}}};
  EXPECT_THAT([&] { Regressor::FromJson(json, "p.json"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("p.json: regressor field 'features' is missing")));
  LinearInterpolator li("v", {"a"});
  Eigen::MatrixXd x(2, 1), y(2, 2);
  EXPECT_THAT([&] { li.Fit(x, y); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("expected n x 1 and n x 1")));
}

}  // namespace
}  // namespace marlo::learning
