#include "learning/svr_regressor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "learning/regressor.h"

namespace marlo::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Two smooth outputs of one feature on [-1.2, 1.2], like alpha over speed.
void Data(int n, Eigen::MatrixXd* x, Eigen::MatrixXd* y) {
  x->resize(n, 1);
  y->resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double v = -1.2 + 2.4 * i / (n - 1);
    (*x)(i, 0) = v;
    (*y)(i, 0) = 0.3 * std::sin(2 * v) + 0.1;
    (*y)(i, 1) = -0.2 * v * v + 0.5;
  }
}

SvrOptions SmallGrid() {
  SvrOptions o;
  o.c_values = {10, 1000};
  o.gamma_values = {0.3, 1};
  o.epsilon_values = {0.001, 0.01};
  o.folds = 4;
  return o;
}

TEST(SvrRegressorTest, FitsSmoothOutputsBetweenTrainingPoints) {
  Eigen::MatrixXd x, y, xt, yt;
  Data(13, &x, &y);
  Data(25, &xt, &yt);  // includes points halfway between training points
  SvrRegressor svr({"v"}, {"a", "b"}, SmallGrid());
  svr.Fit(x, y);
  double worst = 0;
  for (int i = 0; i < xt.rows(); ++i) {
    const Eigen::VectorXd p = svr.Predict(Eigen::VectorXd(xt.row(i).transpose()));
    worst = std::max(worst, (p - yt.row(i).transpose()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 0.01);
  ASSERT_EQ(svr.models().size(), 2u);
  for (const auto& m : svr.models()) {
    EXPECT_TRUE(m.c == 10 || m.c == 1000);  // chosen from the grid
    EXPECT_GT(m.support.rows(), 0);
    EXPECT_EQ(m.support.rows(), m.coefficients.size());
  }
  EXPECT_EQ(svr.feature_min()[0], -1.2);
  EXPECT_EQ(svr.feature_max()[0], 1.2);
}

TEST(SvrRegressorTest, FitIsReproducibleAndReloadsBitIdentical) {
  Eigen::MatrixXd x, y;
  Data(13, &x, &y);
  SvrRegressor a({"v"}, {"a", "b"}, SmallGrid()), b({"v"}, {"a", "b"}, SmallGrid());
  a.Fit(x, y);
  b.Fit(x, y);
  // Outputs and grid points on one thread or several: the same models.
  SvrOptions serial = SmallGrid(), threaded = SmallGrid();
  serial.jobs = 1;
  threaded.jobs = 3;
  int last_done = -1, total = 0;
  threaded.progress = [&](const FitProgress& p) {
    last_done = p.done;
    total = p.total;
  };
  SvrRegressor c({"v"}, {"a", "b"}, serial), d({"v"}, {"a", "b"}, threaded);
  c.Fit(x, y);
  d.Fit(x, y);
  EXPECT_EQ(total, 2 * (8 * 4 + 1));  // per output: 8 grid points x 4 folds, then the final fit
  EXPECT_EQ(last_done, total);
  const auto reloaded = Regressor::FromJson(nlohmann::json::parse(a.ToJson().dump()), "svr.json");
  EXPECT_EQ(reloaded->kind(), "svr_rbf");
  EXPECT_EQ(c.ToJson(), a.ToJson());
  EXPECT_EQ(d.ToJson(), a.ToJson());
  for (double v : {-1.1, -0.33, 0.0, 0.71, 1.2}) {
    const Eigen::VectorXd f = Eigen::VectorXd::Constant(1, v);
    EXPECT_EQ(a.Predict(f), b.Predict(f));
    EXPECT_EQ(a.Predict(f), reloaded->Predict(f));
  }
}

TEST(SvrRegressorTest, RefusesBadModelsAndData) {
  Eigen::MatrixXd x, y;
  Data(13, &x, &y);
  SvrRegressor svr({"v"}, {"a", "b"}, SmallGrid());
  EXPECT_THAT([&] { svr.Fit(x.topRows(3), y.topRows(3)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("3 samples for 4-fold")));
  svr.Fit(x, y);
  nlohmann::json json = svr.ToJson();
  json["model"]["outputs"].erase(1);
  EXPECT_THAT([&] { Regressor::FromJson(json, "p.json"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("p.json: svr_rbf model: outputs has 1 models for 2 outputs")));
  json = svr.ToJson();
  json["model"]["output_scaling"]["scale"] = {1.0, -2.0};
  EXPECT_THAT([&] { Regressor::FromJson(json, "p.json"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("output_scaling")));
  SvrOptions empty = SmallGrid();
  empty.gamma_values.clear();
  EXPECT_THAT([&] { SvrRegressor({"v"}, {"a"}, empty); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("grids must be non-empty")));
}

}  // namespace
}  // namespace marlo::learning
