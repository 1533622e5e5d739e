#include "learning/mlp_least_squares.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace marlo::learning {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The hidden layers' outputs for every sample, and their Jacobian by the
// hidden parameters, at the point the solver is about to evaluate.
class HiddenLayers final : public ceres::EvaluationCallback {
 public:
  HiddenLayers(std::vector<int> sizes, const Eigen::MatrixXd& inputs, const double* parameters)
      : sizes_(std::move(sizes)), inputs_(inputs), parameters_(parameters) {
    for (std::size_t l = 1; l + 1 < sizes_.size(); ++l) {
      num_parameters_ += sizes_[l] * (sizes_[l - 1] + 1);
    }
  }
  int num_parameters() const { return num_parameters_; }
  int width() const { return sizes_[sizes_.size() - 2]; }
  // Last hidden layer of sample s; its Jacobian, width() x num_parameters().
  auto activation(int s) const { return activations_.col(s); }
  auto jacobian(int s) const { return jacobians_.middleCols(s * num_parameters_, num_parameters_); }

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    if (new_evaluation_point || activations_.size() == 0) {
      Compute(false);
      have_jacobians_ = false;
    }
    if (evaluate_jacobians && !have_jacobians_) {
      Compute(true);
      have_jacobians_ = true;
    }
  }

 private:
  void Compute(bool with_jacobians) {
    const std::size_t hidden = sizes_.size() - 2;  // hidden layers
    std::vector<Eigen::Map<const RowMajor>> weights;
    std::vector<Eigen::Map<const Eigen::VectorXd>> biases;
    std::vector<int> offsets;
    int at = 0;
    for (std::size_t l = 1; l <= hidden; ++l) {
      offsets.push_back(at);
      weights.emplace_back(parameters_ + at, sizes_[l], sizes_[l - 1]);
      at += sizes_[l] * sizes_[l - 1];
      biases.emplace_back(parameters_ + at, sizes_[l]);
      at += sizes_[l];
    }
    std::vector<Eigen::MatrixXd> a(hidden + 1);
    a[0] = inputs_;
    for (std::size_t l = 0; l < hidden; ++l) {
      a[l + 1] = ((weights[l] * a[l]).colwise() + biases[l]).array().tanh().matrix();
    }
    activations_ = a[hidden];
    if (!with_jacobians) return;
    const int h = width();
    jacobians_.setZero(h, num_parameters_ * inputs_.cols());
    for (Eigen::Index s = 0; s < inputs_.cols(); ++s) {
      auto block = jacobians_.middleCols(s * num_parameters_, num_parameters_);
      // g = d(last hidden output)/d(a_{l+1}), from the identity back.
      Eigen::MatrixXd g = Eigen::MatrixXd::Identity(h, h);
      for (std::size_t l = hidden; l-- > 0;) {
        // Through tanh: d/dz = g diag(1 - a^2).
        g = g.array().rowwise() * (1.0 - a[l + 1].col(s).array().square()).transpose();
        const int in = sizes_[l];
        for (int i = 0; i < sizes_[l + 1]; ++i) {
          block.middleCols(offsets[l] + i * in, in) = g.col(i) * a[l].col(s).transpose();
        }
        block.middleCols(offsets[l] + sizes_[l + 1] * in, sizes_[l + 1]) = g;
        if (l > 0) g = g * weights[l];
      }
    }
  }

  std::vector<int> sizes_;
  const Eigen::MatrixXd& inputs_;
  const double* parameters_;
  int num_parameters_ = 0;
  Eigen::MatrixXd activations_;  // width x samples
  Eigen::MatrixXd jacobians_;    // width x (parameters x samples), one block per sample
  bool have_jacobians_ = false;
};

// net_o(x_s) - y_os = W_o . a(x_s) + b_o - y_os; parameter blocks: the hidden
// layers, the output row [W_o, b_o].
class OutputResidual final : public ceres::CostFunction {
 public:
  OutputResidual(const HiddenLayers& hidden, int sample, double target)
      : hidden_(hidden), sample_(sample), target_(target) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(hidden.num_parameters());
    mutable_parameter_block_sizes()->push_back(hidden.width() + 1);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int h = hidden_.width();
    const Eigen::Map<const Eigen::VectorXd> row(parameters[1], h);
    const auto a = hidden_.activation(sample_);
    residuals[0] = row.dot(a) + parameters[1][h] - target_;
    if (jacobians) {
      if (jacobians[0]) {
        Eigen::Map<Eigen::RowVectorXd>(jacobians[0], hidden_.num_parameters()) =
            row.transpose() * hidden_.jacobian(sample_);
      }
      if (jacobians[1]) {
        Eigen::Map<Eigen::VectorXd>(jacobians[1], h) = a;
        jacobians[1][h] = 1.0;
      }
    }
    return true;
  }

 private:
  const HiddenLayers& hidden_;
  int sample_;
  double target_;
};

// sqrt(lambda) times a parameter block: the weight decay.
class DecayResidual final : public ceres::CostFunction {
 public:
  DecayResidual(int size, double root) : root_(root) {
    set_num_residuals(size);
    mutable_parameter_block_sizes()->push_back(size);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int n = num_residuals();
    for (int i = 0; i < n; ++i) residuals[i] = root_ * parameters[0][i];
    if (jacobians && jacobians[0]) {
      Eigen::Map<RowMajor>(jacobians[0], n, n) = root_ * Eigen::MatrixXd::Identity(n, n);
    }
    return true;
  }

 private:
  double root_;
};

ceres::Problem::Options ProblemOptions(ceres::EvaluationCallback* callback) {
  // A step whose damped system is not positive definite is rejected and the
  // damping raised: Ceres's normal course, which it logs as a warning. Only
  // errors are worth a line of a fit's output.
  static std::once_flag quiet;
  std::call_once(quiet, [] { FLAGS_minloglevel = std::max(FLAGS_minloglevel, 2); });
  ceres::Problem::Options o;
  o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  o.evaluation_callback = callback;
  return o;
}

// Early stopping on the caller's score, checked after every accepted step.
class EarlyStopping final : public ceres::IterationCallback {
 public:
  EarlyStopping(std::function<Eigen::VectorXd()> parameters,
                const std::function<double(const Eigen::VectorXd&)>& score,
                const MlpLevenbergMarquardtOptions& options, MlpLevenbergMarquardtResult* best)
      : parameters_(std::move(parameters)), score_(score), options_(options), best_(best) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration == 0 || !summary.step_is_successful) return ceres::SOLVER_CONTINUE;
    ++steps_;
    Eigen::VectorXd p = parameters_();
    const double s = score_(p);
    if (s < best_->score) {
      best_->score = s;
      best_->parameters = std::move(p);
      best_->iterations = steps_;
      failures_ = 0;
    } else if (++failures_ >= options_.max_validation_failures) {
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return steps_ >= options_.max_iterations ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                             : ceres::SOLVER_CONTINUE;
  }

 private:
  std::function<Eigen::VectorXd()> parameters_;
  const std::function<double(const Eigen::VectorXd&)>& score_;
  const MlpLevenbergMarquardtOptions& options_;
  MlpLevenbergMarquardtResult* best_;
  int steps_ = 0, failures_ = 0;
};

}  // namespace

struct MlpLeastSquares::Impl {
  Impl(std::vector<int> layer_sizes, const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
       double weight_decay)
      : sizes(std::move(layer_sizes)),
        hidden_parameters(Eigen::VectorXd::Zero(HiddenCount(sizes))),
        hidden(sizes, inputs, hidden_parameters.data()),
        problem(ProblemOptions(&hidden)) {
    const int k = sizes.back(), h = hidden.width();
    if (inputs.rows() != sizes.front() || targets.rows() != k || inputs.cols() != targets.cols()) {
      throw std::invalid_argument("mlp_tanh: training data of the wrong size for the layers");
    }
    output_rows = Eigen::MatrixXd::Zero(h + 1, k);
    problem.AddParameterBlock(hidden_parameters.data(), hidden.num_parameters());
    for (int o = 0; o < k; ++o) problem.AddParameterBlock(output_rows.col(o).data(), h + 1);
    residuals.reserve(static_cast<std::size_t>(targets.size()));
    for (Eigen::Index s = 0; s < targets.cols(); ++s) {
      for (int o = 0; o < k; ++o) {
        residuals.push_back(
            std::make_unique<OutputResidual>(hidden, static_cast<int>(s), targets(o, s)));
        problem.AddResidualBlock(residuals.back().get(), nullptr, hidden_parameters.data(),
                                 output_rows.col(o).data());
      }
    }
    if (weight_decay > 0) {
      const double root = std::sqrt(weight_decay);
      decays.push_back(std::make_unique<DecayResidual>(hidden.num_parameters(), root));
      problem.AddResidualBlock(decays.back().get(), nullptr, hidden_parameters.data());
      decays.push_back(std::make_unique<DecayResidual>(h + 1, root));
      for (int o = 0; o < k; ++o) {
        problem.AddResidualBlock(decays.back().get(), nullptr, output_rows.col(o).data());
      }
    }
  }
  static int HiddenCount(const std::vector<int>& sizes) {
    int n = 0;
    for (std::size_t l = 1; l + 1 < sizes.size(); ++l) n += sizes[l] * (sizes[l - 1] + 1);
    return n;
  }
  void Set(const Eigen::VectorXd& p) {
    const int n = hidden.num_parameters(), k = sizes.back(), h = hidden.width();
    if (p.size() != n + k * (h + 1)) {
      throw std::invalid_argument("mlp_tanh: parameters of the wrong size for the layers");
    }
    hidden_parameters = p.head(n);
    output_rows.topRows(h) = Eigen::Map<const RowMajor>(p.data() + n, k, h).transpose();
    output_rows.row(h) = p.segment(n + k * h, k).transpose();
  }
  Eigen::VectorXd Get() const {
    const int n = hidden.num_parameters(), k = sizes.back(), h = hidden.width();
    Eigen::VectorXd p(n + k * (h + 1));
    p.head(n) = hidden_parameters;
    Eigen::Map<RowMajor>(p.data() + n, k, h) = output_rows.topRows(h).transpose();
    p.segment(n + k * h, k) = output_rows.row(h).transpose();
    return p;
  }
  // Column in p's layout of the solver's column j (blocks: hidden, then the
  // output rows [W_o, b_o]).
  int ParameterIndex(int j) const {
    const int n = hidden.num_parameters(), k = sizes.back(), h = hidden.width();
    if (j < n) return j;
    const int o = (j - n) / (h + 1), i = (j - n) % (h + 1);
    return i < h ? n + o * h + i : n + k * h + o;
  }

  std::vector<int> sizes;
  Eigen::VectorXd hidden_parameters;
  Eigen::MatrixXd output_rows;  // (width + 1) x outputs: column o is [W_o, b_o]
  HiddenLayers hidden;
  ceres::Problem problem;
  std::vector<std::unique_ptr<ceres::CostFunction>> residuals, decays;
};

MlpLeastSquares::MlpLeastSquares(std::vector<int> layer_sizes, const Eigen::MatrixXd& inputs,
                                 const Eigen::MatrixXd& targets, double weight_decay)
    : impl_(std::make_unique<Impl>(std::move(layer_sizes), inputs, targets, weight_decay)) {
  if (impl_->sizes.size() < 3) throw std::invalid_argument("mlp_tanh: needs a hidden layer");
}

MlpLeastSquares::~MlpLeastSquares() = default;

void MlpLeastSquares::Evaluate(const Eigen::VectorXd& parameters, Eigen::VectorXd* residuals,
                               Eigen::MatrixXd* jacobian) {
  impl_->Set(parameters);
  std::vector<double> r;
  ceres::CRSMatrix crs;
  impl_->problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, &r, nullptr,
                          jacobian ? &crs : nullptr);
  if (residuals) *residuals = Eigen::Map<const Eigen::VectorXd>(r.data(), std::ssize(r));
  if (jacobian) {
    jacobian->setZero(crs.num_rows, crs.num_cols);
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int at = crs.rows[row]; at < crs.rows[row + 1]; ++at) {
        (*jacobian)(row, impl_->ParameterIndex(crs.cols[at])) = crs.values[at];
      }
    }
  }
}

MlpLevenbergMarquardtResult MlpLeastSquares::Minimize(
    const Eigen::VectorXd& initial, const MlpLevenbergMarquardtOptions& options,
    const std::function<double(const Eigen::VectorXd&)>& score) {
  impl_->Set(initial);
  MlpLevenbergMarquardtResult best{initial, score(initial), 0};
  EarlyStopping stopping([this] { return impl_->Get(); }, score, options, &best);

  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_SCHUR;
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (int c = 0; c < impl_->output_rows.cols(); ++c) {
    ordering->AddElementToGroup(impl_->output_rows.col(c).data(), 0);
  }
  ordering->AddElementToGroup(impl_->hidden_parameters.data(), 1);
  o.linear_solver_ordering = ordering;
  o.num_threads = 1;  // the restarts run in parallel instead
  // Only early stopping and the step count end a run, as in trainlm with
  // its goal and gradient bound at zero.
  o.max_num_iterations = 20 * options.max_iterations;
  o.function_tolerance = 1e-15;
  o.gradient_tolerance = 1e-15;
  o.parameter_tolerance = 1e-15;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.update_state_every_iteration = true;
  o.callbacks.push_back(&stopping);
  ceres::Solver::Summary summary;
  ceres::Solve(o, &impl_->problem, &summary);
  return best;
}

}  // namespace marlo::learning
