// SPDX-License-Identifier: GPL-3.0-or-later
#include "pdm/version.h"

namespace pdm::api {

// PDM_PROJECT_VERSION: set for this file alone by core/CMakeLists.txt.
const char* version() noexcept {
  return PDM_PROJECT_VERSION;
}

}  // namespace pdm::api
