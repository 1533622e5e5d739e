#include "learning/policy_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "gait/spec_error.h"
#include "learning/policy_dataset.h"
#include "learning/policy_spec.h"

namespace marlo::learning {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class PolicyFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(MARLO_BINARY_DIR) / "test_tmp" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path library() const {
    return fs::path(MARLO_SOURCE_DIR) / "models/gaits/train_periodic.jsonl";
  }
  fs::path dir_;
};

TEST_F(PolicyFileTest, TrainsFromTheShippedLibraryAndRoundTrips) {
  const fs::path spec_file = Write("speed.yaml",
                                   "name: speed_li\n"
                                   "method: linear_interpolation\n"
                                   "features: [commanded_speed]\n"
                                   "training:\n"
                                   "  libraries: [" +
                                       library().string() +
                                       "]\n"
                                       "  kinds: [periodic]\n"
                                       "  terrain_height: 0.0\n");
  const PolicySpec spec = LoadPolicySpec(spec_file);
  const PolicyFile policy = TrainPolicy(spec);
  EXPECT_EQ(policy.training_features.rows(), 13);  // -1.2 .. 1.2 by 0.2 at h = 0
  const PolicyData data = SelectPolicyData(spec.libraries, spec.features, spec.filter);
  // Interpolation reproduces its knots.
  for (Eigen::Index i = 0; i < data.features.rows(); ++i) {
    EXPECT_EQ(policy.regressor->Predict(Eigen::VectorXd(data.features.row(i).transpose())),
              Eigen::VectorXd(data.alpha.row(i).transpose()));
  }
  WritePolicyFile(dir_ / "speed.json", policy);
  const PolicyFile reloaded = ReadPolicyFile(dir_ / "speed.json");
  EXPECT_EQ(reloaded.name, "speed_li");
  EXPECT_EQ(reloaded.training_features, policy.training_features);
  ASSERT_TRUE(reloaded.filter.terrain_height.has_value());
  const Eigen::VectorXd f = Eigen::VectorXd::Constant(1, 0.37);
  EXPECT_EQ(reloaded.regressor->Predict(f), policy.regressor->Predict(f));
}

TEST_F(PolicyFileTest, SpeedRangeSelectsAndRoundTrips) {
  const PolicySpec spec = LoadPolicySpec(Write("s.yaml",
                                               "name: fwd\nmethod: linear_interpolation\n"
                                               "features: [commanded_speed]\n"
                                               "training:\n  libraries: [" +
                                                   library().string() +
                                                   "]\n  terrain_height: 0.0\n"
                                                   "  speed_range: [0.0, 0.6]\n"));
  const PolicyFile policy = TrainPolicy(spec);
  EXPECT_EQ(policy.training_features.rows(), 4);  // 0, 0.2, 0.4, 0.6
  WritePolicyFile(dir_ / "fwd.json", policy);
  const PolicyFile reloaded = ReadPolicyFile(dir_ / "fwd.json");
  ASSERT_TRUE(reloaded.filter.speed_range.has_value());
  EXPECT_EQ(reloaded.filter.speed_range->second, 0.6);
  EXPECT_THAT(
      [&] {
        LoadPolicySpec(Write("b.yaml",
                             "name: a\nmethod: mlp_tanh\nfeatures: [commanded_speed]\n"
                             "training: {libraries: [x.jsonl], speed_range: [1, 0]}\n"));
      },
      ThrowsMessage<gait::SpecError>(HasSubstr("'training.speed_range': expected [min, max]")));
}

// A spec's testing set travels with the policy: stored relative to the policy
// file's folder, so a folder of policies and gait libraries can move.
TEST_F(PolicyFileTest, TestingLibrariesMoveWithThePolicyFolder) {
  fs::create_directories(dir_ / "tree/gaits");
  fs::create_directories(dir_ / "tree/policies");
  fs::copy_file(library(), dir_ / "tree/gaits/train.jsonl");
  fs::copy_file(fs::path(library()).replace_extension(".meta.json"),
                dir_ / "tree/gaits/train.meta.json");
  fs::copy_file(library(), dir_ / "tree/gaits/test.jsonl");  // only named, not read here
  std::ofstream(dir_ / "tree/policies/s.yaml")
      << "name: s\nmethod: linear_interpolation\nfeatures: [commanded_speed]\n"
         "training: {libraries: [../gaits/train.jsonl], terrain_height: 0.0}\n"
         "testing: {libraries: [../gaits/test.jsonl]}\n";
  const PolicyFile policy = TrainPolicy(LoadPolicySpec(dir_ / "tree/policies/s.yaml"));
  WritePolicyFile(dir_ / "tree/policies/s.json", policy);
  const auto json = nlohmann::json::parse(std::ifstream(dir_ / "tree/policies/s.json"));
  EXPECT_EQ(json["testing"]["libraries"], nlohmann::json({"../gaits/test.jsonl"}));
  fs::rename(dir_ / "tree", dir_ / "moved");
  const PolicyFile moved = ReadPolicyFile(dir_ / "moved/policies/s.json");
  ASSERT_EQ(moved.testing_libraries.size(), 1u);
  EXPECT_EQ(moved.testing_libraries[0], fs::absolute(dir_ / "moved/gaits/test.jsonl"));
  EXPECT_TRUE(fs::exists(moved.testing_libraries[0]));
  // Without a testing set the field is absent, as in files written before it.
  std::ofstream(dir_ / "moved/policies/n.yaml")
      << "name: n\nmethod: linear_interpolation\nfeatures: [commanded_speed]\n"
         "training: {libraries: [../gaits/train.jsonl], terrain_height: 0.0}\n";
  WritePolicyFile(dir_ / "n.json", TrainPolicy(LoadPolicySpec(dir_ / "moved/policies/n.yaml")));
  EXPECT_FALSE(nlohmann::json::parse(std::ifstream(dir_ / "n.json")).contains("testing"));
  EXPECT_TRUE(ReadPolicyFile(dir_ / "n.json").testing_libraries.empty());
}

TEST_F(PolicyFileTest, TestingLibraryErrorsNameTheKey) {
  const std::string head =
      "name: a\nmethod: linear_interpolation\nfeatures: [commanded_speed]\n"
      "training: {libraries: [" +
      library().string() + "], terrain_height: 0.0}\n";
  EXPECT_THAT([&] { LoadPolicySpec(Write("e.yaml", head + "testing: {libraries: []}\n")); },
              ThrowsMessage<gait::SpecError>(
                  HasSubstr("e.yaml: 'testing.libraries': expected a non-empty list")));
  EXPECT_THAT([&] { LoadPolicySpec(Write("k.yaml", head + "testing: {data: [x.jsonl]}\n")); },
              ThrowsMessage<gait::SpecError>(HasSubstr("k.yaml: 'testing.data': unknown key")));
  const PolicySpec missing =
      LoadPolicySpec(Write("m.yaml", head + "testing: {libraries: [nowhere.jsonl]}\n"));
  EXPECT_THAT([&] { TrainPolicy(missing); }, ThrowsMessage<std::invalid_argument>(HasSubstr(
                                                 "m.yaml: testing.libraries[0]: no such file")));
  // A policy file whose testing field is malformed names the field.
  WritePolicyFile(dir_ / "p.json", TrainPolicy(LoadPolicySpec(Write("p.yaml", head))));
  auto json = nlohmann::json::parse(std::ifstream(dir_ / "p.json"));
  json["testing"] = {{"libraries", 3}};
  std::ofstream(dir_ / "p.json") << json.dump();
  EXPECT_THAT([&] { ReadPolicyFile(dir_ / "p.json"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("p.json: field 'testing'")));
}

TEST_F(PolicyFileTest, RefusesAnotherFormatOrVersion) {
  EXPECT_THAT([&] { ReadPolicyFile(Write("a.json", R"({"format": "x"})")); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("a.json: field 'format' must be \"marlo-gait-policy\"")));
  EXPECT_THAT(
      [&] { ReadPolicyFile(Write("b.json", R"({"format": "marlo-gait-policy", "version": 7})")); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("b.json: field 'version' must be 1, got 7")));
  EXPECT_THAT([&] { ReadPolicyFile(Write("c.json", "{not json")); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("c.json: not valid JSON")));
  EXPECT_THAT(
      [&] {
        ReadPolicyFile(Write("d.json", R"({"format": "marlo-gait-policy", "version": 1,
          "regressor": {"kind": "random_forest", "features": ["v"], "outputs": ["a"]}})"));
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("unknown regressor kind 'random_forest'")));
}

TEST_F(PolicyFileTest, SpecErrorsNameTheKey) {
  const std::string good_training = "training: {libraries: [" + library().string() + "]}\n";
  auto error = [&](const std::string& text) {
    try {
      LoadPolicySpec(Write("s.yaml", text));
    } catch (const gait::SpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("name: a\nmethod: mlp_tanh\nfeatures: [commanded_speed]\n" + good_training +
                    "colour: red\n"),
              HasSubstr("s.yaml: 'colour': unknown key"));
  EXPECT_THAT(error("name: a\nmethod: forest\nfeatures: [commanded_speed]\n" + good_training),
              HasSubstr("'method': expected linear_interpolation"));
  EXPECT_THAT(error("name: a\nmethod: svr_rbf\nfeatures: [speed]\n" + good_training),
              HasSubstr("'features[0]': unknown feature 'speed'"));
  EXPECT_THAT(error("name: a\nmethod: bilinear_interpolation\nfeatures: [commanded_speed]\n" +
                    good_training),
              HasSubstr("'features': bilinear_interpolation takes exactly two features"));
  EXPECT_THAT(error("name: a\nmethod: mlp_tanh\nfeatures: [commanded_speed]\n" + good_training +
                    "mlp: {hidden: [10, 2.5]}\n"),
              HasSubstr("'mlp.hidden': expected whole numbers"));
  EXPECT_THAT(error("name: a\nmethod: mlp_tanh\nfeatures: [commanded_speed]\n" + good_training +
                    "mlp: {weight_decay: [0.01, -1]}\n"),
              HasSubstr("'mlp.weight_decay[1]'"));
  EXPECT_THAT(error("name: a\nmethod: mlp_tanh\nfeatures: [commanded_speed]\n" + good_training +
                    "mlp: {folds: 1}\n"),
              HasSubstr("'mlp.folds'"));
  const PolicySpec decayed =
      LoadPolicySpec(Write("w.yaml", "name: a\nmethod: mlp_tanh\nfeatures: [commanded_speed]\n" +
                                         good_training + "mlp: {weight_decay: 0.001, folds: 4}\n"));
  EXPECT_EQ(decayed.mlp.weight_decays, std::vector<double>{0.001});
  EXPECT_EQ(decayed.mlp.folds, 4);
  EXPECT_THAT(error("name: a\nmethod: mlp_tanh\nfeatures: [commanded_speed]\n"
                    "training: {libraries: [x.jsonl], kinds: [periodic, sideways]}\n"),
              HasSubstr("'training.kinds[1]'"));
  // A library that is not there: the training names the file.
  const PolicySpec spec =
      LoadPolicySpec(Write("m.yaml",
                           "name: a\nmethod: mlp_tanh\nfeatures: [commanded_speed]\n"
                           "training: {libraries: [missing.jsonl]}\n"));
  EXPECT_THAT([&] { TrainPolicy(spec); }, ThrowsMessage<std::runtime_error>(HasSubstr("missing")));
}

// A shipped policy with one change, written to the test folder and read.
class PolicyReaderTest : public PolicyFileTest {
 protected:
  std::string ErrorOf(const std::string& policy,
                      const std::function<void(nlohmann::json&)>& change) {
    std::ifstream in(fs::path(MARLO_SOURCE_DIR) / "models/policies" / policy);
    nlohmann::json json = nlohmann::json::parse(in);
    change(json);
    const fs::path file = Write("changed.json", json.dump());
    try {
      ReadPolicyFile(file);
    } catch (const std::invalid_argument& e) {
      const std::string text = e.what();
      return text.rfind(file.string(), 0) == 0 ? "FILE" + text.substr(file.string().size()) : text;
    }
    return "accepted";
  }
};

TEST_F(PolicyReaderTest, RefusesKnotsThatAreNotStrictlyIncreasing) {
  EXPECT_THAT(ErrorOf("speed_li.json",
                      [](nlohmann::json& j) {
                        auto& k = j["regressor"]["model"]["knots"];
                        std::swap(k[0], k[1]);
                      }),
              HasSubstr("FILE: linear_interpolation model: knots[1] = -1.200000 does not follow "
                        "-1.000000: knots must increase strictly (sorted, no duplicates)"));
  EXPECT_THAT(ErrorOf("speed_li.json",
                      [](nlohmann::json& j) {
                        auto& k = j["regressor"]["model"]["knots"];
                        k[1] = k[0];
                      }),
              HasSubstr("knots[1] = -1.200000 does not follow -1.200000"));
  EXPECT_THAT(ErrorOf("terrain_bili.json",
                      [](nlohmann::json& j) {
                        auto& k = j["regressor"]["model"]["grid1"];
                        std::swap(k[0], k[1]);
                      }),
              HasSubstr("FILE: bilinear_interpolation model: grid1[1] = "));
}

TEST_F(PolicyReaderTest, RefusesAFeatureMinAboveItsMax) {
  EXPECT_EQ(ErrorOf("speed_li.json",
                    [](nlohmann::json& j) {
                      j["regressor"]["feature_min"][0] = 2.0;
                      j["regressor"]["feature_max"][0] = 1.0;
                    }),
            "FILE: regressor field 'feature_min'/'feature_max' of feature 'commanded_speed': "
            "feature_min 2 is above feature_max 1");
}

TEST_F(PolicyReaderTest, RefusesANonPositiveGammaAndHugeWeights) {
  EXPECT_THAT(
      ErrorOf("speed_svr.json",
              [](nlohmann::json& j) { j["regressor"]["model"]["outputs"][3]["gamma"] = -0.5; }),
      HasSubstr("FILE: svr_rbf model: outputs[3].gamma: expected a number in (0, 1e9], "
                "found -0.500000"));
  EXPECT_THAT(ErrorOf("speed_nn.json",
                      [](nlohmann::json& j) { j["regressor"]["model"]["parameters"][7] = 1e308; }),
              HasSubstr("FILE: mlp_tanh model: parameters[7]: expected a finite number within "
                        "+-1e+09, found 1e+308"));
  EXPECT_THAT(
      ErrorOf("speed_li.json",
              [](nlohmann::json& j) { j["regressor"]["model"]["values"][2][5] = -1e300; }),
      HasSubstr("FILE: linear_interpolation model: values[2][5]: expected a finite number"));
}

TEST_F(PolicyReaderTest, RefusesHiddenLayersPastTheLimitWithoutOverflow) {
  EXPECT_THAT(ErrorOf("speed_nn.json",
                      [](nlohmann::json& j) {
                        j["regressor"]["model"]["hidden"] = {100000, 100000};
                      }),
              HasSubstr("FILE: mlp_tanh model: hidden: a layer of 100000 neurons, expected 1 .. "
                        "1000"));
  EXPECT_THAT(
      ErrorOf("speed_nn.json",
              [](nlohmann::json& j) { j["regressor"]["model"]["hidden"] = {10000000000LL}; }),
      HasSubstr("hidden: a layer of 10000000000 neurons"));
}

TEST_F(PolicyReaderTest, RefusesAnUnknownFeatureOrOutputsInAnotherOrder) {
  EXPECT_EQ(
      ErrorOf("speed_nn.json", [](nlohmann::json& j) { j["regressor"]["features"][0] = "colour"; }),
      "FILE: regressor.features[0]: unknown feature 'colour' (known: stance_leg_angle, "
      "stance_leg_rate, previous_step_speed, commanded_speed, terrain_height)");
  EXPECT_EQ(ErrorOf("speed_nn.json",
                    [](nlohmann::json& j) {
                      std::swap(j["regressor"]["outputs"][0], j["regressor"]["outputs"][1]);
                    }),
            "FILE: regressor.outputs: expected the 30 alpha coefficients alpha_theta_0 .. "
            "alpha_qKA_sw_5 in order; entry 0 is 'alpha_theta_1', expected 'alpha_theta_0'");
}

TEST_F(PolicyReaderTest, TheShippedPoliciesAreAccepted) {
  for (const char* name :
       {"speed_li.json", "speed_li_dense.json", "speed_nn.json", "speed_svr.json",
        "terrain_bili.json", "terrain_bili_dense.json", "terrain_nn.json", "terrain_svr.json",
        "transition_nn.json", "transition_svr.json", "unified_nn.json"}) {
    EXPECT_EQ(ErrorOf(name, [](nlohmann::json&) {}), "accepted") << name;
  }
}

}  // namespace
}  // namespace marlo::learning
