#include "learning/mlp_regressor.h"

#include <unsupported/Eigen/LevenbergMarquardt>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <stdexcept>

namespace marlo::learning {
namespace {

// Uniform in [-1, 1) from the raw generator: std::uniform_real_distribution
// is not specified bit for bit across standard libraries.
double Uniform(std::mt19937& rng) {
  return 2.0 * (static_cast<double>(rng()) / 4294967296.0) - 1.0;
}

// Residuals r = net(x) - y over the training samples, for Eigen's LM, and
// with weight decay lambda the rows sqrt(lambda) p below them, so LM
// minimizes |r|^2 + lambda |p|^2.
struct TrainingProblem : Eigen::DenseFunctor<double> {
  TrainingProblem(const MlpRegressor& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& y,
                  int num_parameters, double weight_decay)
      : DenseFunctor(num_parameters,
                     static_cast<int>(y.size()) + (weight_decay > 0 ? num_parameters : 0)),
        net(net),
        x(x),
        y(y),
        decay_root(std::sqrt(weight_decay)) {}
  int operator()(const InputType& p, ValueType& residual) const {
    const Eigen::MatrixXd out = net.Forward(p, x);  // outputs x samples
    residual.resize(values());
    residual.head(y.size()) = Eigen::Map<const Eigen::VectorXd>(out.data(), out.size()) -
                              Eigen::Map<const Eigen::VectorXd>(y.data(), y.size());
    if (decay_root > 0) residual.tail(p.size()) = decay_root * p;
    return 0;
  }
  int df(const InputType& p, JacobianType& jacobian) const {
    if (decay_root == 0) {
      net.Forward(p, x, &jacobian);
      return 0;
    }
    Eigen::MatrixXd data_jacobian;
    net.Forward(p, x, &data_jacobian);
    jacobian.setZero(values(), p.size());
    jacobian.topRows(y.size()) = data_jacobian;
    jacobian.bottomRows(p.size()).diagonal().setConstant(decay_root);
    return 0;
  }
  const MlpRegressor& net;
  const Eigen::MatrixXd& x;  // inputs x samples
  const Eigen::MatrixXd& y;  // outputs x samples
  double decay_root;
};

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
  double lambda = options_.weight_decays.front(), cv_mse = 0;
  if (options_.weight_decays.size() > 1) {
    if (features.rows() < options_.folds) {
      throw std::invalid_argument("mlp_tanh: " + std::to_string(features.rows()) +
                                  " training samples are too few for " +
                                  std::to_string(options_.folds) + "-fold cross-validation");
    }
    cv_mse = std::numeric_limits<double>::infinity();
    for (double candidate : options_.weight_decays) {
      const double error = CrossValidationError(features, outputs, candidate);
      if (error < cv_mse) {
        cv_mse = error;
        lambda = candidate;
      }
    }
  }
  FitWith(features, outputs, lambda);
  report_.weight_decay = lambda;
  report_.cv_mse = cv_mse;
}

// Mean squared error over the held-out folds, in the output scaling of the
// whole training data (so every output counts alike).
double MlpRegressor::CrossValidationError(const Eigen::MatrixXd& features,
                                          const Eigen::MatrixXd& outputs,
                                          double weight_decay) const {
  const Eigen::Index n = features.rows();
  std::mt19937 rng(options_.seed);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  const Eigen::VectorXd scale = ColumnScaling::MinMax(outputs).scale;
  MlpOptions fold_options = options_;
  fold_options.weight_decays = {weight_decay};
  double sum = 0;
  for (int k = 0; k < options_.folds; ++k) {
    std::vector<Eigen::Index> train, held;
    for (std::size_t i = 0; i < order.size(); ++i) {
      (static_cast<int>(i) % options_.folds == k ? held : train).push_back(order[i]);
    }
    MlpRegressor net(feature_names(), output_names(), fold_options);
    net.FitWith(features(train, Eigen::all), outputs(train, Eigen::all), weight_decay);
    Eigen::VectorXd prediction(outputs.cols());
    for (Eigen::Index r : held) {
      net.Predict(features.row(r).transpose(), prediction);
      sum += (prediction - outputs.row(r).transpose()).cwiseProduct(scale).squaredNorm();
    }
  }
  return sum / static_cast<double>(outputs.size());
}

void MlpRegressor::FitWith(const Eigen::MatrixXd& features, const Eigen::MatrixXd& outputs,
                           double weight_decay) {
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

  const auto sizes = layer_sizes();
  double best_score = std::numeric_limits<double>::infinity();
  for (int restart = 0; restart < options_.restarts; ++restart) {
    // Weights uniform in +-1/sqrt(fan-in), biases likewise.
    Eigen::VectorXd p(num_parameters());
    int at = 0;
    for (std::size_t l = 1; l < sizes.size(); ++l) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(sizes[l - 1]));
      for (int k = 0; k < sizes[l] * (sizes[l - 1] + 1); ++k) p[at++] = bound * Uniform(rng);
    }
    TrainingProblem problem(*this, x_train, y_train, num_parameters(), weight_decay);
    Eigen::LevenbergMarquardt<TrainingProblem> lm(problem);
    lm.setMaxfev(100 * options_.max_iterations);
    lm.setFtol(1e-14);
    lm.setXtol(1e-14);
    Eigen::VectorXd best_p = p;
    double best_val =
        n_val ? MeanSquared(Forward(p, x_val), y_val) : MeanSquared(Forward(p, x_train), y_train);
    int failures = 0, iterations = 0, best_iteration = 0;
    auto status = lm.minimizeInit(p);
    while (status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters &&
           iterations < options_.max_iterations) {
      status = lm.minimizeOneStep(p);
      ++iterations;
      const double score =
          n_val ? MeanSquared(Forward(p, x_val), y_val) : MeanSquared(Forward(p, x_train), y_train);
      if (score < best_val) {
        best_val = score;
        best_p = p;
        best_iteration = iterations;
        failures = 0;
      } else if (++failures >= options_.max_validation_failures) {
        break;
      }
      if (status != Eigen::LevenbergMarquardtSpace::Running) break;
    }
    if (best_val < best_score) {
      best_score = best_val;
      parameters_ = best_p;
      report_.validation_mse = n_val ? best_val : 0.0;
      report_.training_mse = MeanSquared(Forward(best_p, x_train), y_train);
      report_.iterations = best_iteration;
      report_.restart = restart;
    }
  }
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
