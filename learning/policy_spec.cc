#include "learning/policy_spec.h"

#include <yaml-cpp/yaml.h>

#include <set>

#include "gait/yaml_spec_reader.h"

namespace marlo::learning {
namespace {

std::vector<double> Numbers(const gait::YamlSpecReader& r, const YAML::Node& n,
                            const std::string& path, double lo, double hi) {
  if (!n.IsSequence() || n.size() == 0) r.Fail(path, "expected a non-empty list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(r.Number(n[i], path + "[" + std::to_string(i) + "]", lo, hi));
  }
  return out;
}

std::vector<std::string> Texts(const gait::YamlSpecReader& r, const YAML::Node& n,
                               const std::string& path) {
  if (!n.IsSequence() || n.size() == 0) r.Fail(path, "expected a non-empty list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(r.Text(n[i], path + "[" + std::to_string(i) + "]"));
  }
  return out;
}

void ReadSvr(const gait::YamlSpecReader& r, const YAML::Node& n, SvrOptions& o) {
  r.OnlyKeys(n, "svr", {"c", "gamma", "epsilon", "folds", "seed"});
  if (n["c"]) o.c_values = Numbers(r, n["c"], "svr.c", 1e-6, 1e9);
  if (n["gamma"]) o.gamma_values = Numbers(r, n["gamma"], "svr.gamma", 1e-9, 1e6);
  if (n["epsilon"]) o.epsilon_values = Numbers(r, n["epsilon"], "svr.epsilon", 0, 10);
  if (n["folds"]) o.folds = r.Integer(n["folds"], "svr.folds", 2, 100);
  if (n["seed"]) o.seed = static_cast<std::uint32_t>(r.Integer(n["seed"], "svr.seed", 0, 1 << 30));
}

void ReadMlp(const gait::YamlSpecReader& r, const YAML::Node& n, MlpOptions& o) {
  r.OnlyKeys(n, "mlp",
             {"hidden", "max_iterations", "validation_fraction", "max_validation_failures",
              "restarts", "seed", "weight_decay", "folds"});
  if (n["hidden"]) {
    o.hidden.clear();
    for (double h : Numbers(r, n["hidden"], "mlp.hidden", 1, 1000)) {
      if (h != static_cast<int>(h)) r.Fail("mlp.hidden", "expected whole numbers of neurons");
      o.hidden.push_back(static_cast<int>(h));
    }
  }
  if (n["max_iterations"]) {
    o.max_iterations = r.Integer(n["max_iterations"], "mlp.max_iterations", 1, 100000);
  }
  if (n["validation_fraction"]) {
    o.validation_fraction = r.Number(n["validation_fraction"], "mlp.validation_fraction", 0, 0.49);
  }
  if (n["max_validation_failures"]) {
    o.max_validation_failures =
        r.Integer(n["max_validation_failures"], "mlp.max_validation_failures", 1, 1000);
  }
  if (n["restarts"]) o.restarts = r.Integer(n["restarts"], "mlp.restarts", 1, 1000);
  if (n["seed"]) o.seed = static_cast<std::uint32_t>(r.Integer(n["seed"], "mlp.seed", 0, 1 << 30));
  if (n["weight_decay"]) {
    o.weight_decays =
        n["weight_decay"].IsSequence()
            ? Numbers(r, n["weight_decay"], "mlp.weight_decay", 0, 1000)
            : std::vector<double>{r.Number(n["weight_decay"], "mlp.weight_decay", 0, 1000)};
  }
  if (n["folds"]) o.folds = r.Integer(n["folds"], "mlp.folds", 2, 100);
}

// `section.libraries`, each resolved against the spec's folder unless absolute.
std::vector<std::filesystem::path> Libraries(const gait::YamlSpecReader& r,
                                             const YAML::Node& section, const std::string& name,
                                             const std::filesystem::path& file) {
  const std::string key = name + ".libraries";
  std::vector<std::filesystem::path> out;
  for (const std::string& library : Texts(r, r.Required(section, "libraries", key), key)) {
    const std::filesystem::path p(library);
    out.push_back(p.is_absolute() ? p : file.parent_path() / p);
  }
  return out;
}

}  // namespace

PolicySpec LoadPolicySpec(const std::filesystem::path& file) {
  gait::YamlSpecReader r(file);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw gait::SpecError(file.string() + ": cannot read the file");
  } catch (const YAML::Exception& e) {
    throw gait::SpecError(file.string() + ": not valid YAML: " + e.what());
  }
  r.OnlyKeys(root, "", {"name", "method", "features", "training", "testing", "svr", "mlp"});
  PolicySpec spec;
  spec.source = file;
  spec.name = r.Text(r.Required(root, "name", "name"), "name");
  spec.method = r.Text(r.Required(root, "method", "method"), "method");
  static const std::set<std::string> methods = {"linear_interpolation", "bilinear_interpolation",
                                                "svr_rbf", "mlp_tanh"};
  if (!methods.count(spec.method)) {
    r.Fail("method",
           "expected linear_interpolation, bilinear_interpolation, svr_rbf or "
           "mlp_tanh, found '" +
               spec.method + "'");
  }
  spec.features = Texts(r, r.Required(root, "features", "features"), "features");
  for (std::size_t i = 0; i < spec.features.size(); ++i) {
    try {
      FeatureValue({}, spec.features[i]);
    } catch (const std::invalid_argument& e) {
      r.Fail("features[" + std::to_string(i) + "]", e.what());
    }
  }
  if (spec.method == "linear_interpolation" && spec.features.size() != 1) {
    r.Fail("features", "linear_interpolation takes exactly one feature");
  }
  if (spec.method == "bilinear_interpolation" && spec.features.size() != 2) {
    r.Fail("features", "bilinear_interpolation takes exactly two features");
  }
  const YAML::Node training = r.Required(root, "training", "training");
  r.OnlyKeys(training, "training", {"libraries", "kinds", "terrain_height", "speed_range"});
  spec.libraries = Libraries(r, training, "training", file);
  if (training["kinds"]) {
    spec.filter.kinds.clear();
    const auto kinds = Texts(r, training["kinds"], "training.kinds");
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      try {
        spec.filter.kinds.push_back(gait::GaitKindFromString(kinds[i]));
      } catch (const std::invalid_argument& e) {
        r.Fail("training.kinds[" + std::to_string(i) + "]", e.what());
      }
    }
  }
  if (training["terrain_height"]) {
    spec.filter.terrain_height =
        r.Number(training["terrain_height"], "training.terrain_height", -0.5, 0.5);
  }
  if (training["speed_range"]) {
    const auto range = Numbers(r, training["speed_range"], "training.speed_range", -5, 5);
    if (range.size() != 2 || range[0] > range[1]) {
      r.Fail("training.speed_range", "expected [min, max] with min <= max");
    }
    spec.filter.speed_range = std::make_pair(range[0], range[1]);
  }
  if (root["testing"]) {
    const YAML::Node testing = root["testing"];
    r.OnlyKeys(testing, "testing", {"libraries"});
    spec.testing_libraries = Libraries(r, testing, "testing", file);
  }
  if (root["svr"]) ReadSvr(r, root["svr"], spec.svr);
  if (root["mlp"]) ReadMlp(r, root["mlp"], spec.mlp);
  return spec;
}

}  // namespace marlo::learning
