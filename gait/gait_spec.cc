#include "gait/gait_spec.h"

#include "gait/yaml_spec_reader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace marlo::gait {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
using Json = nlohmann::ordered_json;

class SpecReader : public YamlSpecReader {
 public:
  using YamlSpecReader::YamlSpecReader;

  GridAxis Axis(const YAML::Node& n, const std::string& path, double limit) const {
    OnlyKeys(n, path, {"min", "max", "step"});
    GridAxis a;
    a.min = Number(Required(n, "min", path + ".min"), path + ".min", -limit, limit);
    a.max = Number(Required(n, "max", path + ".max"), path + ".max", -limit, limit);
    a.step = Number(Required(n, "step", path + ".step"), path + ".step", 1e-6, 2 * limit);
    if (a.max < a.min) Fail(path + ".max", "expected max >= min");
    const double count = (a.max - a.min) / a.step;
    if (std::abs(count - std::round(count)) > 1e-6) {
      Fail(path + ".step", "expected (max - min) / step to be a whole number");
    }
    return a;
  }

  void Optimizer(const YAML::Node& n, OptimizerOptions& o) const {
    OnlyKeys(n, "optimizer",
             {"rk4_steps", "derivatives", "backoff", "max_evaluations", "ftol_rel", "xtol_rel",
              "torso_pitch_weight"});
    if (n["rk4_steps"]) {
      o.rk4_steps = Integer(n["rk4_steps"], "optimizer.rk4_steps", 4, 1000);
      if (o.rk4_steps % 4) Fail("optimizer.rk4_steps", "expected a multiple of 4");
    }
    if (n["derivatives"]) {
      const std::string d = Text(n["derivatives"], "optimizer.derivatives");
      if (d == "forward") {
        o.derivatives = FiniteDifference::kForward;
      } else if (d == "central") {
        o.derivatives = FiniteDifference::kCentral;
      } else {
        Fail("optimizer.derivatives", "expected 'forward' or 'central', found '" + d + "'");
      }
    }
    if (n["backoff"]) o.backoff = Number(n["backoff"], "optimizer.backoff", 0, 0.2);
    if (n["max_evaluations"]) {
      o.max_evaluations = Integer(n["max_evaluations"], "optimizer.max_evaluations", 1, 100000);
    }
    if (n["ftol_rel"]) o.ftol_rel = Number(n["ftol_rel"], "optimizer.ftol_rel", 0, 1);
    if (n["xtol_rel"]) o.xtol_rel = Number(n["xtol_rel"], "optimizer.xtol_rel", 0, 1);
    if (n["torso_pitch_weight"]) {
      o.torso_pitch_weight =
          Number(n["torso_pitch_weight"], "optimizer.torso_pitch_weight", 0, 1e6);
    }
  }
};

// Grid values rounded to a nanometre / nm/s so that ids and features do not
// carry floating-point noise from min + i * step.
double Clean(double v) {
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0 ? 0.0 : r;
}

Json OptimizerJson(const OptimizerOptions& o) {
  Json j;
  j["rk4_steps"] = o.rk4_steps;
  j["derivatives"] = o.derivatives == FiniteDifference::kForward ? "forward" : "central";
  j["backoff"] = o.backoff;
  j["max_evaluations"] = o.max_evaluations;
  j["ftol_rel"] = o.ftol_rel;
  j["xtol_rel"] = o.xtol_rel;
  // Written only when used, so that libraries built before the term existed
  // keep their canonical spec (resume and merge compare it).
  if (o.torso_pitch_weight != 0) j["torso_pitch_weight"] = o.torso_pitch_weight;
  return j;
}

}  // namespace

std::vector<double> GridAxis::Values() const {
  std::vector<double> v;
  const int n = static_cast<int>(std::round((max - min) / step));
  for (int i = 0; i <= n; ++i) v.push_back(Clean(min + i * step));
  return v;
}

std::string PeriodicGaitId(double speed, double terrain_height) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "periodic/v%+.3f/h%+.3f", Clean(speed) + 0.0,
                Clean(terrain_height) + 0.0);
  return buf;
}

GaitSpec ParseGaitSpec(const std::string& yaml_text, const std::filesystem::path& source) {
  const SpecReader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw SpecError(source.string() + ": not YAML: " + e.what());
  }
  if (!root.IsMap()) throw SpecError(source.string() + ": expected a mapping at the top level");
  GaitSpec spec;
  spec.source = source;
  const std::string kind = r.Text(r.Required(root, "kind", "kind"), "kind");
  if (kind == "periodic_grid") {
    spec.kind = GaitSpec::Kind::kPeriodicGrid;
    r.OnlyKeys(root, "", {"kind", "speed", "terrain_height", "optimizer"});
    spec.speed = r.Axis(r.Required(root, "speed", "speed"), "speed", 3.0);
    spec.terrain_height =
        r.Axis(r.Required(root, "terrain_height", "terrain_height"), "terrain_height", 0.3);
  } else if (kind == "transition") {
    spec.kind = GaitSpec::Kind::kTransition;
    r.OnlyKeys(root, "",
               {"kind", "periodic_library", "steps", "terrain_height", "pairs", "perturbations",
                "optimizer"});
    spec.periodic_library_as_written =
        r.Text(r.Required(root, "periodic_library", "periodic_library"), "periodic_library");
    spec.periodic_library = source.parent_path() / spec.periodic_library_as_written;
    if (!std::filesystem::exists(spec.periodic_library)) {
      r.Fail("periodic_library", "file '" + spec.periodic_library.string() + "' does not exist");
    }
    if (root["steps"]) spec.steps = r.Integer(root["steps"], "steps", 1, 10);
    if (root["terrain_height"]) {
      spec.transition_height = r.Number(root["terrain_height"], "terrain_height", -0.3, 0.3);
    }
    const YAML::Node pairs = r.Required(root, "pairs", "pairs");
    if (!pairs.IsSequence() || pairs.size() == 0) r.Fail("pairs", "expected a list of [from, to]");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::string path = "pairs[" + std::to_string(i) + "]";
      if (!pairs[i].IsSequence() || pairs[i].size() != 2) r.Fail(path, "expected [from, to]");
      spec.pairs.emplace_back(Clean(r.Number(pairs[i][0], path + "[0]", -3, 3)),
                              Clean(r.Number(pairs[i][1], path + "[1]", -3, 3)));
    }
    if (root["perturbations"]) {
      const YAML::Node list = root["perturbations"];
      if (!list.IsSequence()) r.Fail("perturbations", "expected a list");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string path = "perturbations[" + std::to_string(i) + "]";
        r.OnlyKeys(list[i], path,
                   {"d_theta", "d_theta_rate", "d_stance_leg_rate", "d_swing_leg_rate"});
        StatePerturbation p;
        if (list[i]["d_theta"])
          p.d_theta = kDeg * r.Number(list[i]["d_theta"], path + ".d_theta", -30, 30);
        if (list[i]["d_theta_rate"]) {
          p.d_theta_rate =
              kDeg * r.Number(list[i]["d_theta_rate"], path + ".d_theta_rate", -200, 200);
        }
        if (list[i]["d_stance_leg_rate"]) {
          p.d_stance_leg_rate =
              kDeg * r.Number(list[i]["d_stance_leg_rate"], path + ".d_stance_leg_rate", -300, 300);
        }
        if (list[i]["d_swing_leg_rate"]) {
          p.d_swing_leg_rate =
              kDeg * r.Number(list[i]["d_swing_leg_rate"], path + ".d_swing_leg_rate", -300, 300);
        }
        spec.perturbations.push_back(p);
      }
    }
  } else {
    r.Fail("kind", "expected 'periodic_grid' or 'transition', found '" + kind + "'");
  }
  if (root["optimizer"]) r.Optimizer(root["optimizer"], spec.optimizer);
  return spec;
}

GaitSpec LoadGaitSpec(const std::filesystem::path& yaml_file) {
  std::ifstream in(yaml_file);
  if (!in) throw SpecError(yaml_file.string() + ": cannot open the spec file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseGaitSpec(text.str(), yaml_file);
}

std::string GaitSpec::ToJson() const {
  Json j;
  if (kind == Kind::kPeriodicGrid) {
    j["kind"] = "periodic_grid";
    j["speed"] = {{"min", speed.min}, {"max", speed.max}, {"step", speed.step}};
    j["terrain_height"] = {
        {"min", terrain_height.min}, {"max", terrain_height.max}, {"step", terrain_height.step}};
  } else {
    j["kind"] = "transition";
    j["periodic_library"] = periodic_library_as_written;
    j["steps"] = steps;
    j["terrain_height"] = transition_height;
    Json p = Json::array();
    for (const auto& [a, b] : pairs) p.push_back({a, b});
    j["pairs"] = p;
    Json q = Json::array();
    for (const StatePerturbation& s : perturbations) {
      q.push_back({{"d_theta", s.d_theta},
                   {"d_theta_rate", s.d_theta_rate},
                   {"d_stance_leg_rate", s.d_stance_leg_rate},
                   {"d_swing_leg_rate", s.d_swing_leg_rate}});
    }
    j["perturbations_rad"] = q;
  }
  j["optimizer"] = OptimizerJson(optimizer);
  return j.dump();
}

std::vector<GaitTask> ExpandTasks(const GaitSpec& spec) {
  std::vector<GaitTask> tasks;
  if (spec.kind == GaitSpec::Kind::kPeriodicGrid) {
    const std::vector<double> v = spec.speed.Values(), h = spec.terrain_height.Values();
    for (std::size_t i = 0; i < v.size(); ++i) {
      for (std::size_t j = 0; j < h.size(); ++j) {
        GaitTask t;
        t.index = static_cast<int>(tasks.size());
        t.kind = GaitKind::kPeriodic;
        t.speed = v[i];
        t.terrain_height = h[j];
        t.speed_index = static_cast<int>(i);
        t.height_index = static_cast<int>(j);
        t.id = PeriodicGaitId(v[i], h[j]);
        tasks.push_back(t);
      }
    }
    return tasks;
  }
  std::vector<StatePerturbation> starts = {StatePerturbation{}};
  for (const StatePerturbation& p : spec.perturbations) {
    if (!p.is_zero()) starts.push_back(p);
  }
  for (std::size_t k = 0; k < spec.pairs.size(); ++k) {
    for (std::size_t p = 0; p < starts.size(); ++p) {
      GaitTask t;
      t.index = static_cast<int>(tasks.size());
      t.kind = p == 0 ? GaitKind::kTransition : GaitKind::kPerturbed;
      t.from_speed = spec.pairs[k].first;
      t.to_speed = spec.pairs[k].second;
      t.terrain_height = spec.transition_height;
      t.perturbation_index = p == 0 ? -1 : static_cast<int>(p - 1);
      t.perturbation = starts[p];
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s/v%+.3f>v%+.3f/h%+.3f/p%02d",
                    p == 0 ? "transition" : "perturbed", t.from_speed + 0.0, t.to_speed + 0.0,
                    t.terrain_height + 0.0, static_cast<int>(p));
      t.id = buf;
      tasks.push_back(t);
    }
  }
  return tasks;
}

}  // namespace marlo::gait
