#include "systems/primitives/vector_log_sink.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/analysis/simulator.h"
#include "systems/framework/atomic_file.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/piecewise_linear_source.h"

namespace marlo::systems {
namespace {

TEST(VectorLogSinkTest, RecordsPeriodicallyAndWritesNamedCsv) {
  DiagramBuilder builder("logged");
  auto* source = builder.AddSystem<PiecewiseLinearSource>(
      "ramp", std::vector<double>{0, 1},
      std::vector<Eigen::VectorXd>{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2)});
  auto* sink = builder.AddSystem<VectorLogSink>("log", 2, 0.25, std::vector<std::string>{"x", "y"});
  builder.Connect(source->get_output_port(0), sink->get_input_port(0));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  const Context& context = diagram->GetSubsystemContext(*sink, simulator.get_context());
  const VectorLog& log = sink->GetLog(context);
  ASSERT_EQ(log.size(), 5u);
  EXPECT_EQ(log.times[2], 0.5);
  EXPECT_EQ(log.values[2], Eigen::Vector2d(0.5, 1.0));
  const auto path = std::filesystem::temp_directory_path() / "marlo_log_sink_test.csv";
  sink->WriteCsv(context, path);
  EXPECT_EQ(ReadFile(path), "time,x,y\n0,0,0\n0.25,0.25,0.5\n0.5,0.5,1\n0.75,0.75,1.5\n1,1,2\n");
  std::filesystem::remove(path);
  sink->Clear(context);
  EXPECT_EQ(sink->GetLog(context).size(), 0u);
  EXPECT_THAT([] { VectorLogSink bad("bad", 2, 0.1, {"only"}); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("1 column names for a vector of size 2")));
}

// Streamed: each sample is handed on once final, the log keeps only the last,
// and FinishStream hands that one on too; per-step publishing revisits an
// instant (initialization, then the first step), which is handed on once.
TEST(VectorLogSinkTest, StreamsFinalSamplesAndKeepsOnlyTheLast) {
  for (double period : {0.25, 0.0}) {
    DiagramBuilder builder("logged");
    auto* source = builder.AddSystem<PiecewiseLinearSource>(
        "ramp", std::vector<double>{0, 1},
        std::vector<Eigen::VectorXd>{Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)});
    auto* sink = builder.AddSystem<VectorLogSink>("log", 1, period);
    builder.Connect(source->get_output_port(0), sink->get_input_port(0));
    auto diagram = builder.Build();
    Simulator simulator(*diagram);
    const Context& context = diagram->GetSubsystemContext(*sink, simulator.get_context());
    std::vector<double> times;
    sink->StreamSamples(
        context,
        [&](double t, const Eigen::VectorXd& value) {
          EXPECT_NEAR(value[0], t, 1e-12);
          times.push_back(t);
        },
        /*keep_samples=*/false);
    simulator.AdvanceTo(1.0);
    EXPECT_EQ(sink->GetLog(context).size(), 1u) << period;
    sink->FinishStream(context);
    ASSERT_FALSE(times.empty());
    EXPECT_EQ(times.front(), 0.0);
    EXPECT_EQ(times.back(), 1.0);
    for (std::size_t k = 1; k < times.size(); ++k) EXPECT_GT(times[k], times[k - 1]);
    if (period > 0) {
      EXPECT_EQ(times, (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
    }
    sink->FinishStream(context);  // the stream has ended: nothing more
    EXPECT_EQ(times.back(), 1.0);
  }
}

}  // namespace
}  // namespace marlo::systems
