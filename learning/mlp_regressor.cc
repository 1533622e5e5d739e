#include "learning/mlp_regressor.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <stdexcept>

#include "learning/mlp_least_squares.h"
#include "learning/parallel_for.h"

namespace marlo::learning {
namespace {

// Uniform in [-1, 1) from the raw generator: std::uniform_real_distribution
// is not specified bit for bit across standard libraries.
double Uniform(std::mt19937& rng) {
  return 2.0 * (static_cast<double>(rng()) / 4294967296.0) - 1.0;
}

double MeanSquared(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.size() ? (a - b).squaredNorm() / static_cast<double>(a.size()) : 0.0;
}

// Refuses what would overflow the parameter count (an int) or has no neurons.
void CheckHiddenLayers(const std::vector<int>& hidden, const std::string& field) {
  if (hidden.empty()) throw std::invalid_argument(field + ": needs a hidden layer");
  if (hidden.size() > static_cast<std::size_t>(kMaxHiddenLayers)) {
    throw std::invalid_argument(field + ": " + std::to_string(hidden.size()) +
                                " hidden layers, expected at most " +
                                std::to_string(kMaxHiddenLayers));
  }
  for (int h : hidden) {
    if (h < 1) throw std::invalid_argument(field + ": a hidden layer has no neurons");
    if (h > kMaxHiddenNeurons) {
      throw std::invalid_argument(field + ": a layer of " + std::to_string(h) +
                                  " neurons, expected 1 .. " + std::to_string(kMaxHiddenNeurons));
    }
  }
}

}  // namespace

MlpRegressor::MlpRegressor(std::vector<std::string> feature_names,
                           std::vector<std::string> output_names, MlpOptions options)
    : Regressor(std::move(feature_names), std::move(output_names)), options_(std::move(options)) {
  CheckHiddenLayers(options_.hidden, "mlp_tanh: hidden");
  if (options_.validation_fraction < 0 || options_.validation_fraction >= 0.5 ||
      options_.restarts < 1 || options_.max_iterations < 1 ||
      options_.max_validation_failures < 1 || options_.weight_decays.empty() ||
      options_.folds < 2) {
    throw std::invalid_argument(
        "mlp_tanh: validation_fraction in [0, 0.5), restarts, max_iterations and "
        "max_validation_failures >= 1, a non-empty weight_decay grid, folds >= 2");
  }
  for (double lambda : options_.weight_decays) {
    if (!(lambda >= 0)) throw std::invalid_argument("mlp_tanh: weight_decay must be >= 0");
  }
}

std::vector<int> MlpRegressor::layer_sizes() const {
  std::vector<int> sizes{num_features()};
  sizes.insert(sizes.end(), options_.hidden.begin(), options_.hidden.end());
  sizes.push_back(num_outputs());
  return sizes;
}

int MlpRegressor::num_parameters() const {
  const auto sizes = layer_sizes();
  int count = 0;
  for (std::size_t l = 1; l < sizes.size(); ++l) count += sizes[l] * (sizes[l - 1] + 1);
  return count;
}

Eigen::MatrixXd MlpRegressor::Forward(const Eigen::VectorXd& p, const Eigen::MatrixXd& inputs,
                                      Eigen::MatrixXd* jacobian) const {
  const auto sizes = layer_sizes();
  const std::size_t layers = sizes.size() - 1;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<Eigen::Map<const RowMajor>> weights;
  std::vector<Eigen::Map<const Eigen::VectorXd>> biases;
  std::vector<int> offsets;
  int at = 0;
  for (std::size_t l = 1; l <= layers; ++l) {
    offsets.push_back(at);
    weights.emplace_back(p.data() + at, sizes[l], sizes[l - 1]);
    at += sizes[l] * sizes[l - 1];
    biases.emplace_back(p.data() + at, sizes[l]);
    at += sizes[l];
  }
  // Activations per layer, samples as columns.
  std::vector<Eigen::MatrixXd> a(layers + 1);
  a[0] = inputs;
  for (std::size_t l = 0; l < layers; ++l) {
    Eigen::MatrixXd z = (weights[l] * a[l]).colwise() + biases[l];
    a[l + 1] = l + 1 < layers ? Eigen::MatrixXd(z.array().tanh()) : z;
  }
  if (jacobian) {
    const int k_out = num_outputs();
    jacobian->setZero(inputs.cols() * k_out, p.size());
    for (Eigen::Index s = 0; s < inputs.cols(); ++s) {
      // g = d(outputs)/d(z_l), k_out x sizes[l+1], from the linear output back.
      Eigen::MatrixXd g = Eigen::MatrixXd::Identity(k_out, k_out);
      for (std::size_t l = layers; l-- > 0;) {
        auto block = jacobian->middleRows(s * k_out, k_out);
        const int in = sizes[l];
        for (int i = 0; i < sizes[l + 1]; ++i) {
          block.middleCols(offsets[l] + i * in, in) = g.col(i) * a[l].col(s).transpose();
        }
        block.middleCols(offsets[l] + sizes[l + 1] * in, sizes[l + 1]) = g;
        if (l > 0) {
          g = (g * weights[l]).array().rowwise() * (1.0 - a[l].col(s).array().square()).transpose();
        }
      }
    }
  }
  return a[layers];
}

void MlpRegressor::Fit(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs) {
  CheckTrainingData(features, outputs);
  const bool cross_validate = options_.weight_decays.size() > 1;
  if (cross_validate && features.rows() < options_.folds) {
    throw std::invalid_argument("mlp_tanh: " + std::to_string(features.rows()) +
                                " training samples are too few for " +
                                std::to_string(options_.folds) + "-fold cross-validation");
  }
  const int cv_restarts = cross_validate ? static_cast<int>(options_.weight_decays.size()) *
                                               options_.folds * options_.restarts
                                         : 0;
  FitProgressCounter progress(options_.progress, cv_restarts + options_.restarts);
  double lambda = options_.weight_decays.front(), cv_mse = 0;
  if (cross_validate) {
    const std::vector<double> errors = CrossValidationErrors(features, outputs, progress);
    cv_mse = std::numeric_limits<double>::infinity();
    for (std::size_t d = 0; d < errors.size(); ++d) {
      if (errors[d] < cv_mse) {  // the first of equal errors: the order of the grid
        cv_mse = errors[d];
        lambda = options_.weight_decays[d];
      }
    }
  }
  FitWith(features, outputs, lambda, options_.jobs, progress);
  report_.weight_decay = lambda;
  report_.cv_mse = cv_mse;
}

// Mean squared error over the held-out folds, in the output scaling of the
// whole training data (so every output counts alike). Every (decay, fold)
// pair is one task; its restarts run one after another in it.
std::vector<double> MlpRegressor::CrossValidationErrors(const Eigen::MatrixXd& features,
                                                        const Eigen::MatrixXd& outputs,
                                                        FitProgressCounter& progress) const {
  const Eigen::Index n = features.rows();
  std::mt19937 rng(options_.seed);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  const Eigen::VectorXd scale = ColumnScaling::MinMax(outputs).scale;
  const int folds = options_.folds;
  const auto decays = static_cast<int>(options_.weight_decays.size());
  std::vector<double> fold_sums(static_cast<std::size_t>(decays * folds), 0.0);
  ParallelFor(decays * folds, options_.jobs, [&](int task) {
    const int d = task / folds, k = task % folds;
    std::vector<Eigen::Index> train, held;
    for (std::size_t i = 0; i < order.size(); ++i) {
      (static_cast<int>(i) % folds == k ? held : train).push_back(order[i]);
    }
    MlpOptions fold_options = options_;
    fold_options.weight_decays = {options_.weight_decays[static_cast<std::size_t>(d)]};
    MlpRegressor net(feature_names(), output_names(), fold_options);
    net.FitWith(features(train, Eigen::all), outputs(train, Eigen::all),
                fold_options.weight_decays.front(), 1, progress);
    Eigen::VectorXd prediction(outputs.cols());
    double sum = 0;
    for (Eigen::Index r : held) {
      net.Predict(features.row(r).transpose(), prediction);
      sum += (prediction - outputs.row(r).transpose()).cwiseProduct(scale).squaredNorm();
    }
    fold_sums[static_cast<std::size_t>(task)] = sum;
  });
  std::vector<double> errors(static_cast<std::size_t>(decays), 0.0);
  for (int d = 0; d < decays; ++d) {
    for (int k = 0; k < folds; ++k) errors[d] += fold_sums[static_cast<std::size_t>(d * folds + k)];
    errors[d] /= static_cast<double>(outputs.size());
  }
  return errors;
}

void MlpRegressor::FitWith(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs,
                           double weight_decay, int jobs, FitProgressCounter& progress) {
  const Eigen::Index n = features.rows();
  input_scaling_ = ColumnScaling::MinMax(features);
  output_scaling_ = ColumnScaling::MinMax(outputs);
  const Eigen::MatrixXd x = input_scaling_.Apply(features).transpose();
  const Eigen::MatrixXd y = output_scaling_.Apply(outputs).transpose();

  std::mt19937 rng(options_.seed);
  // The validation part: a seeded choice, never all of the data.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  const auto n_val = static_cast<std::size_t>(std::floor(options_.validation_fraction * n));
  std::vector<Eigen::Index> val(order.begin(), order.begin() + n_val);
  std::vector<Eigen::Index> train(order.begin() + n_val, order.end());
  std::sort(val.begin(), val.end());
  std::sort(train.begin(), train.end());
  const Eigen::MatrixXd x_train = x(Eigen::all, train), y_train = y(Eigen::all, train);
  const Eigen::MatrixXd x_val = x(Eigen::all, val), y_val = y(Eigen::all, val);

  // Every restart's start is drawn here, in order, so the fit does not depend
  // on which thread runs which restart. Weights uniform in +-1/sqrt(fan-in),
  // biases likewise.
  const auto sizes = layer_sizes();
  std::vector<Eigen::VectorXd> starts(static_cast<std::size_t>(options_.restarts));
  for (Eigen::VectorXd& p : starts) {
    p.resize(num_parameters());
    int at = 0;
    for (std::size_t l = 1; l < sizes.size(); ++l) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(sizes[l - 1]));
      for (int k = 0; k < sizes[l] * (sizes[l - 1] + 1); ++k) p[at++] = bound * Uniform(rng);
    }
  }
  const auto score = [&](const Eigen::VectorXd& p) {
    return n_val ? MeanSquared(Forward(p, x_val), y_val)
                 : MeanSquared(Forward(p, x_train), y_train);
  };
  MlpLevenbergMarquardtOptions lm;
  lm.max_iterations = options_.max_iterations;
  lm.max_validation_failures = options_.max_validation_failures;
  std::vector<MlpLevenbergMarquardtResult> runs(starts.size());
  ParallelFor(options_.restarts, jobs, [&](int restart) {
    MlpLeastSquares problem(sizes, x_train, y_train, weight_decay);
    runs[static_cast<std::size_t>(restart)] =
        problem.Minimize(starts[static_cast<std::size_t>(restart)], lm, score);
    progress.Finished();
  });
  // The lowest score wins; of equal ones the first restart.
  std::size_t best = 0;
  for (std::size_t r = 1; r < runs.size(); ++r) {
    if (runs[r].score < runs[best].score) best = r;
  }
  parameters_ = runs[best].parameters;
  report_.validation_mse = n_val ? runs[best].score : 0.0;
  report_.training_mse = MeanSquared(Forward(parameters_, x_train), y_train);
  report_.iterations = runs[best].iterations;
  report_.restart = static_cast<int>(best);
  feature_min_ = features.colwise().minCoeff().transpose();
  feature_max_ = features.colwise().maxCoeff().transpose();
}

void MlpRegressor::Predict(const Eigen::Ref<const Eigen::VectorXd>& feature,
                           Eigen::Ref<Eigen::VectorXd> output) const {
  CheckPredictSizes(feature.size(), output.size());
  if (parameters_.size() == 0) throw std::logic_error("mlp_tanh: predict before fit");
  const Eigen::VectorXd x = (feature - input_scaling_.offset).cwiseProduct(input_scaling_.scale);
  const Eigen::MatrixXd y = Forward(parameters_, x);
  output = y.col(0).cwiseQuotient(output_scaling_.scale) + output_scaling_.offset;
}

nlohmann::json MlpRegressor::ModelToJson() const {
  return {{"hidden", options_.hidden},
          {"activation", "tanh"},
          {"input_scaling", input_scaling_.ToJson()},
          {"output_scaling", output_scaling_.ToJson()},
          {"parameters",
           std::vector<double>(parameters_.data(), parameters_.data() + parameters_.size())},
          {"training",
           {{"training_mse", report_.training_mse},
            {"validation_mse", report_.validation_mse},
            {"iterations", report_.iterations},
            {"restart", report_.restart},
            {"weight_decay", report_.weight_decay},
            {"cv_mse", report_.cv_mse}}}};
}

void MlpRegressor::ModelFromJson(const nlohmann::json& model, const std::string& source) {
  const std::string where = source + ": mlp_tanh model";
  try {
    if (model.at("activation").get<std::string>() != "tanh") {
      throw std::invalid_argument("activation must be \"tanh\"");
    }
    // Read wide, so a size past an int is refused rather than wrapped.
    const auto hidden = model.at("hidden").get<std::vector<long long>>();
    for (long long h : hidden) {
      if (h < 1) throw std::invalid_argument("hidden: a hidden layer has no neurons");
      if (h > kMaxHiddenNeurons) {
        throw std::invalid_argument("hidden: a layer of " + std::to_string(h) +
                                    " neurons, expected 1 .. " + std::to_string(kMaxHiddenNeurons));
      }
    }
    options_.hidden.assign(hidden.begin(), hidden.end());
    CheckHiddenLayers(options_.hidden, "hidden");
    input_scaling_ = ColumnScaling::FromJson(model.at("input_scaling"), num_features(),
                                             where + " input_scaling");
    output_scaling_ = ColumnScaling::FromJson(model.at("output_scaling"), num_outputs(),
                                              where + " output_scaling");
    const auto p = model.at("parameters").get<std::vector<double>>();
    if (static_cast<int>(p.size()) != num_parameters()) {
      throw std::invalid_argument("parameters has " + std::to_string(p.size()) +
                                  " values, the layers need " + std::to_string(num_parameters()));
    }
    parameters_ = Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
    CheckModelValues(parameters_, "parameters");
    if (model.contains("training")) {
      const auto& t = model.at("training");
      report_.training_mse = t.value("training_mse", 0.0);
      report_.validation_mse = t.value("validation_mse", 0.0);
      report_.iterations = t.value("iterations", 0);
      report_.restart = t.value("restart", 0);
      report_.weight_decay = t.value("weight_decay", 0.0);
      report_.cv_mse = t.value("cv_mse", 0.0);
    }
  } catch (...) {
    RethrowAsModelError(source);
  }
}

}  // namespace marlo::learning
