#include "learning/policy_file.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "learning/bilinear_interpolator.h"
#include "learning/linear_interpolator.h"
#include "systems/framework/atomic_file.h"

namespace marlo::learning {
namespace {

std::vector<std::string> AlphaNameList() {
  const auto names = gait::AlphaNames();
  return {names.begin(), names.end()};
}

std::unique_ptr<Regressor> MakeRegressor(const PolicySpec& spec) {
  const auto& f = spec.features;
  if (spec.method == "linear_interpolation") {
    return std::make_unique<LinearInterpolator>(f.at(0), AlphaNameList());
  }
  if (spec.method == "bilinear_interpolation") {
    return std::make_unique<BilinearInterpolator>(f.at(0), f.at(1), AlphaNameList());
  }
  if (spec.method == "svr_rbf") return std::make_unique<SvrRegressor>(f, AlphaNameList(), spec.svr);
  if (spec.method == "mlp_tanh")
    return std::make_unique<MlpRegressor>(f, AlphaNameList(), spec.mlp);
  throw std::invalid_argument(spec.source.string() + ": unknown method '" + spec.method + "'");
}

}  // namespace

PolicyFile TrainPolicy(const PolicySpec& spec) {
  const PolicyData data = SelectPolicyData(spec.libraries, spec.features, spec.filter);
  PolicyFile policy;
  policy.name = spec.name;
  policy.method = spec.method;
  policy.spec = spec.source;
  for (const auto& l : spec.libraries) policy.libraries.push_back(l.string());
  policy.filter = spec.filter;
  for (std::size_t i = 0; i < spec.testing_libraries.size(); ++i) {
    const std::filesystem::path& l = spec.testing_libraries[i];
    if (!std::filesystem::is_regular_file(l)) {
      throw std::invalid_argument(spec.source.string() + ": testing.libraries[" +
                                  std::to_string(i) + "]: no such file '" + l.string() + "'");
    }
    policy.testing_libraries.push_back(std::filesystem::absolute(l).lexically_normal());
  }
  policy.training_features = data.features;
  auto regressor = MakeRegressor(spec);
  const auto start = std::chrono::steady_clock::now();
  try {
    regressor->Fit(data.features, data.alpha);
  } catch (const std::exception& e) {
    throw std::invalid_argument(spec.source.string() + ": fitting '" + spec.name +
                                "' failed: " + e.what());
  }
  policy.fit_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  policy.regressor = std::move(regressor);
  return policy;
}

void WritePolicyFile(const std::filesystem::path& path, const PolicyFile& p) {
  if (!p.regressor) throw std::invalid_argument(path.string() + ": no regressor to write");
  nlohmann::json kinds = nlohmann::json::array();
  for (auto k : p.filter.kinds) kinds.push_back(std::string(gait::ToString(k)));
  nlohmann::json features = nlohmann::json::array();
  for (Eigen::Index i = 0; i < p.training_features.rows(); ++i) {
    features.push_back(std::vector<double>(p.training_features.cols()));
    for (Eigen::Index j = 0; j < p.training_features.cols(); ++j) {
      features.back()[j] = p.training_features(i, j);
    }
  }
  nlohmann::json json = {
      {"format", "marlo-gait-policy"},
      {"version", kPolicyFileVersion},
      {"name", p.name},
      {"method", p.method},
      {"training",
       {{"spec", p.spec.string()},
        {"libraries", p.libraries},
        {"kinds", kinds},
        {"terrain_height",
         p.filter.terrain_height ? nlohmann::json(*p.filter.terrain_height) : nlohmann::json()},
        {"speed_range", p.filter.speed_range ? nlohmann::json({p.filter.speed_range->first,
                                                               p.filter.speed_range->second})
                                             : nlohmann::json()},
        {"samples", p.training_features.rows()},
        {"features", features},
        {"fit_seconds", p.fit_seconds}}},
      {"regressor", p.regressor->ToJson()}};
  if (!p.testing_libraries.empty()) {
    const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
    std::vector<std::string> testing;
    for (const auto& l : p.testing_libraries) {
      testing.push_back(std::filesystem::absolute(l).lexically_relative(folder).string());
    }
    json["testing"] = {{"libraries", testing}};
  }
  systems::WriteFileAtomically(path, json.dump(1) + "\n");
}

PolicyFile ReadPolicyFile(const std::filesystem::path& path) {
  const std::string where = path.string();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(systems::ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(where + ": not valid JSON: " + e.what());
  }
  if (!json.is_object() || json.value("format", "") != "marlo-gait-policy") {
    throw std::invalid_argument(where + ": field 'format' must be \"marlo-gait-policy\"");
  }
  if (json.value("version", 0) != kPolicyFileVersion) {
    throw std::invalid_argument(where + ": field 'version' must be " +
                                std::to_string(kPolicyFileVersion) + ", got " +
                                json.value("version", nlohmann::json(nullptr)).dump());
  }
  if (!json.contains("regressor")) {
    throw std::invalid_argument(where + ": field 'regressor' is missing");
  }
  PolicyFile p;
  p.regressor = Regressor::FromJson(json.at("regressor"), where);
  // A gait policy maps the step features to the 30 alpha coefficients in
  // their order: every reader (marlo-sim, marlo-learn test) refuses the rest.
  const std::vector<std::string>& features = p.regressor->feature_names();
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (std::find(gait::kFeatureNames.begin(), gait::kFeatureNames.end(), features[i]) ==
        gait::kFeatureNames.end()) {
      std::string known;
      for (const char* name : gait::kFeatureNames)
        known += (known.empty() ? "" : ", ") + std::string(name);
      throw std::invalid_argument(where + ": regressor.features[" + std::to_string(i) +
                                  "]: unknown feature '" + features[i] + "' (known: " + known +
                                  ")");
    }
  }
  if (p.regressor->output_names() != AlphaNameList()) {
    const auto& outputs = p.regressor->output_names();
    const auto expected = AlphaNameList();
    std::size_t k = 0;
    while (k < outputs.size() && k < expected.size() && outputs[k] == expected[k]) ++k;
    throw std::invalid_argument(
        where +
        ": regressor.outputs: expected the 30 alpha coefficients alpha_theta_0 .. "
        "alpha_qKA_sw_5 in order; " +
        (k < outputs.size() ? "entry " + std::to_string(k) + " is '" + outputs[k] + "'" +
                                  (k < expected.size() ? ", expected '" + expected[k] + "'" : "")
                            : "found " + std::to_string(outputs.size())));
  }
  p.name = json.value("name", "");
  p.method = json.value("method", p.regressor->kind());
  if (json.contains("training")) {
    try {
      const auto& t = json.at("training");
      p.spec = t.value("spec", "");
      p.libraries = t.value("libraries", std::vector<std::string>{});
      p.filter.kinds.clear();
      for (const auto& k : t.value("kinds", std::vector<std::string>{"periodic"})) {
        p.filter.kinds.push_back(gait::GaitKindFromString(k));
      }
      if (t.contains("terrain_height") && !t.at("terrain_height").is_null()) {
        p.filter.terrain_height = t.at("terrain_height").get<double>();
      }
      if (t.contains("speed_range") && !t.at("speed_range").is_null()) {
        const auto range = t.at("speed_range").get<std::vector<double>>();
        if (range.size() != 2) throw std::invalid_argument("speed_range needs [min, max]");
        p.filter.speed_range = std::make_pair(range[0], range[1]);
      }
      const auto rows = t.value("features", std::vector<std::vector<double>>{});
      p.training_features.resize(static_cast<Eigen::Index>(rows.size()),
                                 p.regressor->num_features());
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (static_cast<int>(rows[i].size()) != p.regressor->num_features()) {
          throw std::invalid_argument("a row of training.features has the wrong size");
        }
        for (int j = 0; j < p.regressor->num_features(); ++j) {
          p.training_features(static_cast<Eigen::Index>(i), j) =
              rows[i][static_cast<std::size_t>(j)];
        }
      }
      p.fit_seconds = t.value("fit_seconds", 0.0);
    } catch (const std::exception& e) {
      throw std::invalid_argument(where + ": field 'training': " + e.what());
    }
  }
  if (json.contains("testing")) {
    try {
      const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
      for (const auto& l : json.at("testing").at("libraries").get<std::vector<std::string>>()) {
        const std::filesystem::path file(l);
        p.testing_libraries.push_back(
            (file.is_absolute() ? file : folder / file).lexically_normal());
      }
    } catch (const std::exception& e) {
      throw std::invalid_argument(where + ": field 'testing': " + e.what());
    }
  }
  return p;
}

}  // namespace marlo::learning
