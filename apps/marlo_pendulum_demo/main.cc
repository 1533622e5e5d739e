// marlo-pendulum-demo: the smallest complete diagram application. A damped
// pendulum swings up to a target angle under a 1 kHz PD controller; the run
// writes its CSV log, its diagram (DOT, and PNG where Graphviz is installed)
// and a JSON summary.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/marlo_pendulum_demo/damped_pendulum.h"
#include "systems/analysis/runge_kutta4_integrator.h"
#include "systems/analysis/simulator.h"
#include "systems/controllers/pd_controller.h"
#include "systems/framework/atomic_file.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/graphviz.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/multiplexer.h"
#include "systems/primitives/vector_log_sink.h"

using namespace marlo;
using namespace marlo::systems;

int main(int argc, char** argv) {
  CLI::App app{"Damped pendulum under a PD controller block: a complete diagram simulation"};
  std::string out_dir = "out/pendulum";
  double duration = 5.0, target = 2.0;
  app.add_option("--out", out_dir, "output folder")->capture_default_str();
  app.add_option("--duration", duration, "simulated seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--target", target, "target angle, rad")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    DiagramBuilder builder("pendulum_demo");
    auto* pendulum = builder.AddSystem<apps::DampedPendulum>(1.0, 0.5, 0.1);
    auto* pd = builder.AddSystem<PdController>("pd", Eigen::VectorXd::Constant(1, 40.0),
                                               Eigen::VectorXd::Constant(1, 4.0),
                                               Eigen::VectorXd::Constant(1, 8.0), 0.001);
    auto* setpoint =
        builder.AddSystem<ConstantVectorSource>("setpoint", Eigen::Vector2d(target, 0.0),
                                                std::vector<std::string>{"theta_d", "theta_dot_d"});
    auto* mux = builder.AddSystem<Multiplexer>("log_mux", std::vector<int>{2, 1});
    auto* log = builder.AddSystem<VectorLogSink>(
        "log", 3, 0.01, std::vector<std::string>{"theta", "theta_dot", "torque"});
    builder.Connect(pendulum->GetOutputPort("state"), pd->GetInputPort("state"));
    builder.Connect(setpoint->get_output_port(0), pd->GetInputPort("desired"));
    builder.Connect(pd->GetOutputPort("effort"), pendulum->GetInputPort("torque"));
    builder.Connect(pendulum->GetOutputPort("state"), mux->get_input_port(0));
    builder.Connect(pd->GetOutputPort("effort"), mux->get_input_port(1));
    builder.Connect(mux->get_output_port(0), log->get_input_port(0));
    auto diagram = builder.Build();

    Simulator simulator(*diagram);
    simulator.set_integrator(std::make_unique<RungeKutta4Integrator>(1e-3));
    simulator.AdvanceTo(duration);

    const Context& log_context = diagram->GetSubsystemContext(*log, simulator.get_context());
    log->WriteCsv(log_context, out_dir + "/log.csv");
    const int images = WriteGraphviz(*diagram, out_dir + "/diagram.dot", {"png"});
    const Eigen::VectorXd& final_state = pendulum->GetOutputPort("state").Eval(
        diagram->GetSubsystemContext(*pendulum, simulator.get_context()));
    const SimulatorStatistics& stats = simulator.statistics();
    nlohmann::json summary = {{"duration_s", duration},
                              {"target_rad", target},
                              {"final_theta_rad", final_state[0]},
                              {"final_error_rad", target - final_state[0]},
                              {"samples_logged", log->GetLog(log_context).size()},
                              {"steps", stats.steps},
                              {"discrete_updates", stats.discrete_updates},
                              {"realtime_factor", stats.realtime_factor()}};
    WriteFileAtomically(out_dir + "/summary.json", summary.dump(2) + "\n");
    std::cout << "wrote " << out_dir << "/log.csv, " << out_dir << "/diagram.dot"
              << (images ? " (+ .png)" : "") << ", " << out_dir << "/summary.json\n"
              << summary.dump() << "\n";
    // Gravity pulls the PD law short of the target (no integral action):
    // the steady error is m g l sin(theta) / kp.
    return std::isfinite(final_state[0]) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "marlo-pendulum-demo: " << e.what() << "\n";
    return 1;
  }
}
