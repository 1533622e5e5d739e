#include "learning/svr_regressor.h"

#include <libsvm/svm.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <stdexcept>

#include "learning/parallel_for.h"

namespace marlo::learning {
namespace {

void Quiet(const char*) {}

// A LIBSVM problem over rows of a dense matrix; owns the node storage that
// LIBSVM's problem (and a model trained on it) points into.
class SvmProblem {
 public:
  SvmProblem(const Eigen::MatrixXd& x, const Eigen::VectorXd& y)
      : targets_(y.data(), y.data() + y.size()) {
    const auto d = static_cast<std::size_t>(x.cols());
    nodes_.resize(static_cast<std::size_t>(x.rows()) * (d + 1));
    rows_.resize(static_cast<std::size_t>(x.rows()));
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      svm_node* row = &nodes_[static_cast<std::size_t>(r) * (d + 1)];
      for (std::size_t j = 0; j < d; ++j) {
        row[j].index = static_cast<int>(j) + 1;
        row[j].value = x(r, static_cast<Eigen::Index>(j));
      }
      row[d].index = -1;
      rows_[static_cast<std::size_t>(r)] = row;
    }
    problem_.l = static_cast<int>(x.rows());
    problem_.y = targets_.data();
    problem_.x = rows_.data();
  }
  svm_problem* get() { return &problem_; }

 private:
  std::vector<double> targets_;
  std::vector<svm_node> nodes_;
  std::vector<svm_node*> rows_;
  svm_problem problem_{};
};

svm_parameter Parameters(double c, double gamma, double epsilon, double tolerance) {
  svm_parameter p{};
  p.svm_type = EPSILON_SVR;
  p.kernel_type = RBF;
  p.gamma = gamma;
  p.C = c;
  p.p = epsilon;
  p.eps = tolerance;
  p.cache_size = 16;
  p.shrinking = 1;
  p.probability = 0;
  return p;
}

struct ModelDeleter {
  void operator()(svm_model* m) const { svm_free_and_destroy_model(&m); }
};
using ModelPtr = std::unique_ptr<svm_model, ModelDeleter>;

ModelPtr Train(SvmProblem& problem, const svm_parameter& parameters) {
  if (const char* error = svm_check_parameter(problem.get(), &parameters)) {
    throw std::invalid_argument(std::string("svr_rbf: LIBSVM refused the parameters: ") + error);
  }
  return ModelPtr(svm_train(problem.get(), &parameters));
}

double Evaluate(const SvrRegressor::OutputModel& m, const Eigen::VectorXd& x) {
  double sum = -m.rho;
  for (Eigen::Index i = 0; i < m.support.rows(); ++i) {
    sum +=
        m.coefficients[i] * std::exp(-m.gamma * (m.support.row(i).transpose() - x).squaredNorm());
  }
  return sum;
}

}  // namespace

SvrRegressor::SvrRegressor(std::vector<std::string> feature_names,
                           std::vector<std::string> output_names, SvrOptions options)
    : Regressor(std::move(feature_names), std::move(output_names)), options_(std::move(options)) {
  if (options_.c_values.empty() || options_.gamma_values.empty() ||
      options_.epsilon_values.empty() || options_.folds < 2) {
    throw std::invalid_argument(
        "svr_rbf: the hyperparameter grids must be non-empty and folds >= 2");
  }
  svm_set_print_string_function(&Quiet);
}

void SvrRegressor::Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) {
  CheckTrainingData(features, outputs);
  const Eigen::Index n = features.rows();
  if (n < options_.folds) {
    throw std::invalid_argument("svr_rbf: " + std::to_string(n) + " samples for " +
                                std::to_string(options_.folds) + "-fold cross-validation");
  }
  feature_scaling_ = ColumnScaling::Standardize(features);
  output_scaling_ = ColumnScaling::Standardize(outputs);
  const Eigen::MatrixXd x = feature_scaling_.Apply(features);
  const Eigen::MatrixXd y = output_scaling_.Apply(outputs);

  // Folds: a seeded shuffle, then round-robin.
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(options_.seed);
  for (std::size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[rng() % i]);  // Fisher-Yates, portable
  }
  std::vector<int> fold(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < order.size(); ++i) {
    fold[static_cast<std::size_t>(order[i])] = static_cast<int>(i) % options_.folds;
  }

  // Every (output, grid point) pair is one task of `folds` LIBSVM trainings,
  // then every output's final model one more: each writes only its own slot,
  // so the fit is the same for any number of jobs.
  struct GridPoint {
    double c, gamma, epsilon;
  };
  std::vector<GridPoint> grid;
  for (double c : options_.c_values) {
    for (double gamma : options_.gamma_values) {
      for (double epsilon : options_.epsilon_values) grid.push_back({c, gamma, epsilon});
    }
  }
  const int outputs_count = num_outputs(), points = static_cast<int>(grid.size());
  FitProgressCounter progress(options_.progress, outputs_count * (points * options_.folds + 1));
  std::vector<double> cv_mse(static_cast<std::size_t>(outputs_count * points));
  ParallelFor(outputs_count * points, options_.jobs, [&](int task) {
    const int j = task / points;
    const GridPoint& g = grid[static_cast<std::size_t>(task % points)];
    const svm_parameter p = Parameters(g.c, g.gamma, g.epsilon, options_.solver_tolerance);
    double squared_error = 0;
    for (int k = 0; k < options_.folds; ++k) {
      std::vector<Eigen::Index> train, held;
      for (Eigen::Index r = 0; r < n; ++r) {
        (fold[static_cast<std::size_t>(r)] == k ? held : train).push_back(r);
      }
      SvmProblem problem(x(train, Eigen::all), y(train, j));
      const ModelPtr model = Train(problem, p);
      std::vector<svm_node> query(static_cast<std::size_t>(x.cols()) + 1);
      query.back().index = -1;
      for (Eigen::Index r : held) {
        for (Eigen::Index d = 0; d < x.cols(); ++d) {
          query[static_cast<std::size_t>(d)] = {static_cast<int>(d) + 1, x(r, d)};
        }
        const double e = svm_predict(model.get(), query.data()) - y(r, j);
        squared_error += e * e;
      }
      progress.Finished();
    }
    cv_mse[static_cast<std::size_t>(task)] = squared_error / static_cast<double>(n);
  });

  models_.assign(static_cast<std::size_t>(outputs_count), {});
  ParallelFor(outputs_count, options_.jobs, [&](int j) {
    OutputModel& best = models_[static_cast<std::size_t>(j)];
    best.cv_mse = std::numeric_limits<double>::infinity();
    for (int g = 0; g < points; ++g) {  // the first of equal errors, in grid order
      const double mse = cv_mse[static_cast<std::size_t>(j * points + g)];
      if (mse < best.cv_mse) {
        best.cv_mse = mse;
        best.c = grid[static_cast<std::size_t>(g)].c;
        best.gamma = grid[static_cast<std::size_t>(g)].gamma;
        best.epsilon = grid[static_cast<std::size_t>(g)].epsilon;
      }
    }
    // The final model on all training data, copied out of LIBSVM's struct.
    SvmProblem problem(x, y.col(j));
    const ModelPtr model =
        Train(problem, Parameters(best.c, best.gamma, best.epsilon, options_.solver_tolerance));
    best.support.resize(model->l, num_features());
    best.coefficients.resize(model->l);
    for (int i = 0; i < model->l; ++i) {
      best.coefficients[i] = model->sv_coef[0][i];
      for (const svm_node* node = model->SV[i]; node->index != -1; ++node) {
        best.support(i, node->index - 1) = node->value;
      }
    }
    best.rho = model->rho[0];
    progress.Finished();
  });
  feature_min_ = features.colwise().minCoeff().transpose();
  feature_max_ = features.colwise().maxCoeff().transpose();
}

void SvrRegressor::Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
                           Eigen::Ref<Eigen::VectorXd> output) const {
  CheckPredictSizes(feature.size(), output.size());
  if (models_.empty()) throw std::logic_error("svr_rbf: predict before fit");
  const Eigen::VectorXd x =
      (feature - feature_scaling_.offset).cwiseProduct(feature_scaling_.scale);
  for (int j = 0; j < num_outputs(); ++j) {
    output[j] = Evaluate(models_[static_cast<std::size_t>(j)], x) / output_scaling_.scale[j] +
                output_scaling_.offset[j];
  }
}

nlohmann::json SvrRegressor::ModelToJson() const {
  nlohmann::json outputs = nlohmann::json::array();
  for (const OutputModel& m : models_) {
    nlohmann::json support = nlohmann::json::array();
    for (Eigen::Index i = 0; i < m.support.rows(); ++i) {
      support.push_back(std::vector<double>(m.support.cols()));
      for (Eigen::Index d = 0; d < m.support.cols(); ++d) support.back()[d] = m.support(i, d);
    }
    outputs.push_back(
        {{"c", m.c},
         {"gamma", m.gamma},
         {"epsilon", m.epsilon},
         {"cv_mse", m.cv_mse},
         {"rho", m.rho},
         {"coefficients", std::vector<double>(m.coefficients.data(),
                                              m.coefficients.data() + m.coefficients.size())},
         {"support_vectors", support}});
  }
  return {{"feature_scaling", feature_scaling_.ToJson()},
          {"output_scaling", output_scaling_.ToJson()},
          {"outputs", outputs}};
}

void SvrRegressor::ModelFromJson(const nlohmann::json& model, const std::string& source) {
  const std::string where = source + ": svr_rbf model";
  try {
    feature_scaling_ = ColumnScaling::FromJson(model.at("feature_scaling"), num_features(),
                                               where + " feature_scaling");
    output_scaling_ = ColumnScaling::FromJson(model.at("output_scaling"), num_outputs(),
                                              where + " output_scaling");
    const auto& outputs = model.at("outputs");
    if (static_cast<int>(outputs.size()) != num_outputs()) {
      throw std::invalid_argument("outputs has " + std::to_string(outputs.size()) + " models for " +
                                  std::to_string(num_outputs()) + " outputs");
    }
    models_.clear();
    for (const auto& o : outputs) {
      OutputModel m;
      m.c = o.at("c").get<double>();
      m.gamma = o.at("gamma").get<double>();
      m.epsilon = o.at("epsilon").get<double>();
      m.cv_mse = o.at("cv_mse").get<double>();
      m.rho = o.at("rho").get<double>();
      const auto coefficients = o.at("coefficients").get<std::vector<double>>();
      const auto support = o.at("support_vectors").get<std::vector<std::vector<double>>>();
      if (support.size() != coefficients.size()) {
        throw std::invalid_argument("output " + std::to_string(models_.size()) + " has " +
                                    std::to_string(support.size()) + " support vectors and " +
                                    std::to_string(coefficients.size()) + " coefficients");
      }
      const auto l = static_cast<Eigen::Index>(support.size());
      m.coefficients = Eigen::Map<const Eigen::VectorXd>(coefficients.data(), l);
      m.support.resize(l, num_features());
      for (Eigen::Index i = 0; i < l; ++i) {
        if (static_cast<int>(support[static_cast<std::size_t>(i)].size()) != num_features()) {
          throw std::invalid_argument("a support vector of output " +
                                      std::to_string(models_.size()) + " has the wrong size");
        }
        for (int d = 0; d < num_features(); ++d)
          m.support(i, d) = support[static_cast<std::size_t>(i)][static_cast<std::size_t>(d)];
      }
      const std::string at = "outputs[" + std::to_string(models_.size()) + "]";
      // exp(-gamma d^2) with gamma <= 0 does not decay: no RBF kernel.
      if (!(m.gamma > 0) || !(m.gamma <= kMaxModelValue)) {
        throw std::invalid_argument(at + ".gamma: expected a number in (0, 1e9], found " +
                                    std::to_string(m.gamma));
      }
      if (!(m.c > 0) || !(m.c <= kMaxModelValue) || !(m.epsilon >= 0) ||
          !(m.epsilon <= kMaxModelValue)) {
        throw std::invalid_argument(at + ": expected c in (0, 1e9] and epsilon in [0, 1e9]");
      }
      CheckModelValues(Eigen::Matrix<double, 1, 1>(m.rho), at + ".rho");
      CheckModelValues(m.coefficients, at + ".coefficients");
      CheckModelValues(m.support, at + ".support_vectors");
      models_.push_back(std::move(m));
    }
  } catch (...) {
    RethrowAsModelError(source);
  }
}

}  // namespace marlo::learning
