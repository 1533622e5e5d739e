#include "plants/model/models_folder.h"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

#ifndef MARLO_SOURCE_DIR
#define MARLO_SOURCE_DIR "."
#endif
// The installed models relative to the installed library's folder, e.g.
// "../share/marlo/models" (set by plants/model/CMakeLists.txt).
#ifndef MARLO_INSTALLED_MODELS_FROM_LIBDIR
#define MARLO_INSTALLED_MODELS_FROM_LIBDIR "../share/marlo/models"
#endif

namespace marlo::plants {

namespace fs = std::filesystem;

fs::path ShippedModelsFolder() {
  if (const char* dir = std::getenv("MARLO_MODELS_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  // The file this function was loaded from: the installed shared library
  // (or, linked statically, the program).
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ShippedModelsFolder), &info) != 0 &&
      info.dli_fname != nullptr) {
    std::error_code error;
    const fs::path self = fs::canonical(info.dli_fname, error);
    if (!error) {
      const fs::path installed =
          (self.parent_path() / MARLO_INSTALLED_MODELS_FROM_LIBDIR).lexically_normal();
      if (fs::is_directory(installed / "marlo", error)) return installed;
    }
  }
  return fs::path(MARLO_SOURCE_DIR) / "models";
}

}  // namespace marlo::plants
