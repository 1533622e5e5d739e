// A program outside the project that uses the installed framework.
#include <iostream>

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
  return 0;
}
