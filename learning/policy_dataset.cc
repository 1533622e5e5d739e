#include "learning/policy_dataset.h"

#include <cmath>
#include <stdexcept>

#include "gait/gait_library.h"

namespace marlo::learning {

double FeatureValue(const gait::GaitFeatures& f, const std::string& name) {
  if (name == "stance_leg_angle") return f.stance_leg_angle;
  if (name == "stance_leg_rate") return f.stance_leg_rate;
  if (name == "previous_step_speed") return f.previous_step_speed;
  if (name == "commanded_speed") return f.commanded_speed;
  if (name == "terrain_height") return f.terrain_height;
  throw std::invalid_argument("unknown feature '" + name +
                              "' (known: stance_leg_angle, stance_leg_rate, previous_step_speed, "
                              "commanded_speed, terrain_height)");
}

PolicyData SelectPolicyData(const std::vector<std::filesystem::path>& libraries,
                            const std::vector<std::string>& feature_names,
                            const RecordFilter& filter) {
  if (feature_names.empty()) throw std::invalid_argument("a policy needs at least one feature");
  for (const auto& name : feature_names) FeatureValue({}, name);  // validates the names
  std::vector<const gait::GaitRecord*> chosen;
  std::vector<std::size_t> chosen_library;
  std::vector<gait::GaitLibrary> loaded;
  loaded.reserve(libraries.size());
  std::string names;
  for (const auto& path : libraries) {
    loaded.push_back(gait::LoadGaitLibrary(path));
    names += (names.empty() ? "" : ", ") + path.string();
  }
  for (std::size_t l = 0; l < loaded.size(); ++l) {
    for (const auto& r : loaded[l].records) {
      if (r.status != gait::kStatusSolved) continue;
      bool kind_ok = false;
      for (auto k : filter.kinds) kind_ok = kind_ok || k == r.kind;
      if (!kind_ok) continue;
      if (filter.terrain_height &&
          std::abs(r.features.terrain_height - *filter.terrain_height) > 1e-9) {
        continue;
      }
      if (filter.speed_range && (r.features.commanded_speed < filter.speed_range->first - 1e-9 ||
                                 r.features.commanded_speed > filter.speed_range->second + 1e-9)) {
        continue;
      }
      chosen.push_back(&r);
      chosen_library.push_back(l);
    }
  }
  if (chosen.empty()) {
    throw std::invalid_argument(names + ": no solved record passes the filter");
  }
  PolicyData data;
  data.feature_names = feature_names;
  const auto n = static_cast<Eigen::Index>(chosen.size());
  const auto d = static_cast<Eigen::Index>(feature_names.size());
  data.features.resize(n, d);
  data.alpha.resize(n, gait::kAlphaSize);
  for (Eigen::Index i = 0; i < n; ++i) {
    const gait::GaitRecord& r = *chosen[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < d; ++j) {
      data.features(i, j) = FeatureValue(r.features, feature_names[static_cast<std::size_t>(j)]);
    }
    data.alpha.row(i) = r.alpha.transpose();
    data.ids.push_back(r.id);
  }
  data.library = std::move(chosen_library);
  return data;
}

std::vector<bool> CoincidingRows(const Eigen::MatrixXd& data, const Eigen::MatrixXd& reference) {
  std::vector<bool> out(static_cast<std::size_t>(data.rows()), false);
  if (data.cols() != reference.cols()) return out;
  for (Eigen::Index i = 0; i < data.rows(); ++i) {
    for (Eigen::Index k = 0; k < reference.rows(); ++k) {
      if ((data.row(i) - reference.row(k)).cwiseAbs().maxCoeff() <= 1e-9) {
        out[static_cast<std::size_t>(i)] = true;
        break;
      }
    }
  }
  return out;
}

}  // namespace marlo::learning
