// SPDX-License-Identifier: GPL-3.0-or-later
#include "library_versions.h"

#include <sundials/sundials_config.h>

#include <Eigen/Core>

namespace pdm::station {

std::string sundialsVersion() {
  return SUNDIALS_VERSION;
}

std::string eigenVersion() {
  return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION);
}

}  // namespace pdm::station
