#include "learning/mlp_regressor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "learning/regression_metrics.h"

namespace marlo::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Three outputs of two features on a grid, like alpha over (v, h).
void Grid(int nv, int nh, Eigen::MatrixXd* x, Eigen::MatrixXd* y) {
  x->resize(nv * nh, 2);
  y->resize(nv * nh, 3);
  int r = 0;
  for (int i = 0; i < nv; ++i) {
    for (int j = 0; j < nh; ++j) {
      const double v = -1.2 + 2.4 * i / (nv - 1), h = -0.1 + 0.2 * j / (nh - 1);
      x->row(r) << v, h;
      y->row(r++) << 0.3 * std::sin(1.5 * v) + h, 0.2 * v * h - 0.1 * v * v, 0.6 + 0 * v;
    }
  }
}

TEST(MlpRegressorTest, AnalyticJacobianMatchesFiniteDifferences) {
  MlpOptions o;
  o.hidden = {4, 3};
  MlpRegressor net({"a", "b"}, {"y0", "y1"}, o);
  ASSERT_EQ(net.num_parameters(), 4 * 3 + 3 * 5 + 2 * 4);
  Eigen::VectorXd p = Eigen::VectorXd::LinSpaced(net.num_parameters(), -0.9, 0.8);
  for (int k = 0; k < p.size(); k += 2) p[k] = -p[k] * 0.7;
  Eigen::MatrixXd inputs(2, 3);
  inputs << 0.3, -0.5, 0.9, -0.2, 0.4, 0.1;
  Eigen::MatrixXd jacobian;
  const Eigen::MatrixXd out = net.Forward(p, inputs, &jacobian);
  ASSERT_EQ(jacobian.rows(), 6);
  ASSERT_EQ(jacobian.cols(), p.size());
  const double h = 1e-6;
  double worst = 0;
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    Eigen::VectorXd up = p, down = p;
    up[k] += h;
    down[k] -= h;
    const Eigen::MatrixXd d = (net.Forward(up, inputs) - net.Forward(down, inputs)) / (2 * h);
    const Eigen::VectorXd column = Eigen::Map<const Eigen::VectorXd>(d.data(), d.size());
    worst = std::max(worst, (column - jacobian.col(k)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-8);
}

TEST(MlpRegressorTest, LearnsASmoothMapAndGeneralizesToAFinerGrid) {
  Eigen::MatrixXd x, y, xt, yt;
  Grid(13, 5, &x, &y);
  Grid(25, 11, &xt, &yt);
  MlpRegressor net({"v", "h"}, {"a", "b", "c"});
  net.Fit(x, y);
  Eigen::MatrixXd predicted(xt.rows(), 3);
  for (Eigen::Index i = 0; i < xt.rows(); ++i) {
    predicted.row(i) = net.Predict(Eigen::VectorXd(xt.row(i).transpose())).transpose();
  }
  const RegressionMetrics m = EvaluateRegression(yt, predicted);
  EXPECT_GT(m.min_r2, 0.999);
  EXPECT_LT(m.max_rmse, 3e-3);
  EXPECT_EQ(m.constant_outputs, 1);  // the third output
  EXPECT_LT(m.rmse[2], 1e-6);        // a constant output stays constant
  EXPECT_GT(net.training_report().iterations, 0);
}

TEST(MlpRegressorTest, FitIsReproducibleAndReloadsBitIdentical) {
  Eigen::MatrixXd x, y;
  Grid(7, 3, &x, &y);
  MlpOptions o;
  o.hidden = {5};
  o.restarts = 2;
  MlpRegressor a({"v", "h"}, {"a", "b", "c"}, o), b({"v", "h"}, {"a", "b", "c"}, o);
  a.Fit(x, y);
  b.Fit(x, y);
  EXPECT_EQ(a.parameters(), b.parameters());
  // Restarts in parallel threads: the same fit.
  o.jobs = 1;
  MlpRegressor serial({"v", "h"}, {"a", "b", "c"}, o);
  serial.Fit(x, y);
  EXPECT_EQ(serial.parameters(), a.parameters());
  o.jobs = 3;
  int reports = 0, last_done = -1, total = 0;
  o.progress = [&](const FitProgress& p) {
    ++reports;
    last_done = p.done;
    total = p.total;
  };
  MlpRegressor threaded({"v", "h"}, {"a", "b", "c"}, o);
  threaded.Fit(x, y);
  EXPECT_EQ(threaded.parameters(), a.parameters());
  EXPECT_EQ(total, 2);  // one unit per restart
  EXPECT_EQ(last_done, 2);
  EXPECT_EQ(reports, 3);  // the start and each restart
  const auto reloaded = Regressor::FromJson(nlohmann::json::parse(a.ToJson().dump()), "nn.json");
  const Eigen::Vector2d f(0.37, -0.03);
  EXPECT_EQ(a.Predict(f), reloaded->Predict(f));
}

// Five neurons, two restarts, every sample fitted (the weight-decay tests).
MlpOptions SmallNetWithoutEarlyStopping() {
  MlpOptions o;
  o.hidden = {5};
  o.restarts = 2;
  o.validation_fraction = 0;
  return o;
}

TEST(MlpRegressorTest, WeightDecayShrinksTheWeights) {
  Eigen::MatrixXd x, y;
  Grid(7, 3, &x, &y);
  MlpOptions o = SmallNetWithoutEarlyStopping();
  MlpRegressor free({"v", "h"}, {"a", "b", "c"}, o);
  o.weight_decays = {1.0};
  MlpRegressor decayed({"v", "h"}, {"a", "b", "c"}, o);
  free.Fit(x, y);
  decayed.Fit(x, y);
  EXPECT_LT(decayed.parameters().norm(), 0.5 * free.parameters().norm());
  EXPECT_GT(decayed.training_report().training_mse, free.training_report().training_mse);
  EXPECT_EQ(decayed.training_report().weight_decay, 1.0);
  EXPECT_EQ(decayed.training_report().cv_mse, 0.0);  // one value: no cross-validation
}

TEST(MlpRegressorTest, CrossValidationChoosesTheWeightDecayFromTheTrainingData) {
  Eigen::MatrixXd x, y;
  Grid(7, 3, &x, &y);
  MlpOptions o = SmallNetWithoutEarlyStopping();
  o.folds = 3;
  // A decay of 100 flattens the network to its biases; cross-validation
  // must prefer the small one on this smooth map.
  o.weight_decays = {100.0, 1e-4};
  MlpRegressor net({"v", "h"}, {"a", "b", "c"}, o);
  net.Fit(x, y);
  EXPECT_EQ(net.training_report().weight_decay, 1e-4);
  EXPECT_GT(net.training_report().cv_mse, 0.0);
  o.jobs = 2;  // folds in parallel: the same choice and fit
  MlpRegressor threaded({"v", "h"}, {"a", "b", "c"}, o);
  threaded.Fit(x, y);
  EXPECT_EQ(threaded.training_report().cv_mse, net.training_report().cv_mse);
  EXPECT_EQ(threaded.parameters(), net.parameters());
  o.jobs = 0;
  const auto reloaded = Regressor::FromJson(nlohmann::json::parse(net.ToJson().dump()), "nn.json");
  EXPECT_EQ(dynamic_cast<const MlpRegressor&>(*reloaded).training_report().weight_decay, 1e-4);
  o.folds = 30;  // more folds than samples
  MlpRegressor too_few({"v", "h"}, {"a", "b", "c"}, o);
  EXPECT_THAT([&] { too_few.Fit(x, y); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("21 training samples are too few")));
  o.weight_decays = {-1.0};
  EXPECT_THAT([&] { MlpRegressor({"v"}, {"a"}, o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("weight_decay must be >= 0")));
}

TEST(MlpRegressorTest, RefusesAModelOfTheWrongSize) {
  Eigen::MatrixXd x, y;
  Grid(7, 3, &x, &y);
  MlpOptions o;
  o.hidden = {3};
  o.restarts = 1;
  MlpRegressor net({"v", "h"}, {"a", "b", "c"}, o);
  net.Fit(x, y);
  nlohmann::json json = net.ToJson();
  json["model"]["hidden"] = {4};
  EXPECT_THAT([&] { Regressor::FromJson(json, "nn.json"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "nn.json: mlp_tanh model: parameters has 21 values, the layers need 27")));
  json = net.ToJson();
  json["model"]["activation"] = "relu";
  EXPECT_THAT([&] { Regressor::FromJson(json, "nn.json"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("activation must be \"tanh\"")));
  EXPECT_THAT([] { MlpRegressor({"v"}, {"a"}, MlpOptions{.hidden = {0}}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("a hidden layer has no neurons")));
}

}  // namespace
}  // namespace marlo::learning
