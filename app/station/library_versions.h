// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Versions of the third-party libraries compiled into the station, for the About dialog. The core offers no
// version query, so the SUNDIALS and Eigen numbers come from their headers here. Qt-free, stateless.
#include <string>

namespace pdm::station {

[[nodiscard]] std::string sundialsVersion();
[[nodiscard]] std::string eigenVersion();

}  // namespace pdm::station
