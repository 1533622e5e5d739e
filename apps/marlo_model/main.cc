// marlo-model inspect FILE.urdf [--package-path DIR]... [--root welded|floating]
// [--states N] [--seed S]: what the loader makes of a robot description (links,
// joints, degrees of freedom, mass, centre of mass, loops, actuators,
// warnings) and how closely the two engines agree on it. Exits 1 with the
// loader's (or an engine's) message when the robot does not load.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "apps/marlo_model/model_inspection.h"

int main(int argc, char** argv) {
  CLI::App app{"Robot descriptions for the MARLO plants and engines"};
  app.require_subcommand(1);
  CLI::App* inspect = app.add_subcommand(
      "inspect", "report a URDF's links, joints, mass and the engines' agreement");
  std::filesystem::path urdf;
  std::vector<std::filesystem::path> package_path;
  marlo::apps::InspectionOptions options;
  inspect->add_option("urdf", urdf, "the robot description (URDF)")->required();
  inspect
      ->add_option("--package-path", package_path,
                   "a folder for package://NAME/... meshes (DIR/NAME/..., or DIR/... when DIR is "
                   "the package); repeatable, looked in before ROS_PACKAGE_PATH")
      ->allow_extra_args(false);
  const std::map<std::string, marlo::plants::RootMobility> roots{
      {"welded", marlo::plants::RootMobility::kWelded},
      {"floating", marlo::plants::RootMobility::kFloating}};
  inspect->add_option("--root", options.root, "how the root link is held: welded or floating")
      ->transform(CLI::CheckedTransformer(roots, CLI::ignore_case))
      ->default_str("welded");
  inspect->add_option("--states", options.states, "random states the engines are compared at")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  inspect->add_option("--seed", options.seed, "seed of the random states")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  options.load.package_path = package_path;
  try {
    std::cout << marlo::apps::FormatInspection(marlo::apps::InspectModel(urdf, options));
  } catch (const std::exception& error) {
    std::cerr << "marlo-model: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
