// A program outside the project that uses the installed framework and the
// installed models.
#include <iostream>

#include "plants/model/marlo_kinematics.h"
#include "plants/model/models_folder.h"
#include "plants/model/urdf_loader.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/constant_vector_source.h"
#include "systems/primitives/gain.h"

int main() {
  using namespace marlo::systems;
  DiagramBuilder builder("consumer");
  auto* source = builder.AddSystem<ConstantVectorSource>("source", Eigen::VectorXd::Constant(1, 2));
  auto* gain = builder.AddSystem<Gain>("gain", 3.0, 1);
  builder.Connect(source->get_output_port(0), gain->get_input_port(0));
  builder.ExportOutput(gain->get_output_port(0), "y");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  std::cout << "y = " << diagram->get_output_port(0).Eval(*context)[0] << "\n";

  const auto models = marlo::plants::ShippedModelsFolder();
  const auto robot =
      marlo::plants::LoadRobotDescription(models / marlo::plants::kMarloUrdfInModels);
  std::cout << "models = " << models.string() << "\n"
            << "links = " << robot.links.size() << "\n"
            << "targets = " << MARLO_EXPORTED_TARGETS << "\n";
  return 0;
}
