#pragma once
// The folder of the shipped models (models/: the MARLO URDF, terrains,
// scenarios, gait libraries, policies), wherever the project runs from.

#include <filesystem>

namespace marlo::plants {

// In order: the MARLO_MODELS_DIR environment variable when set; the install
// prefix's share/marlo/models when this library is an installed one
// (found beside the library itself, so installed programs and consumers of
// the installed package alike find it); the source tree's models/ for a
// build tree.
std::filesystem::path ShippedModelsFolder();

}  // namespace marlo::plants
