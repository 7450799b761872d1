// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/uncertainty_settings.h"

#include <cmath>

namespace pdm {

int UncertaintySettings::allowedFailures(double risk, int count) {
  // The epsilon keeps risk * count = 5 from flooring to 4 when the product rounds to 4.999...
  return static_cast<int>(std::floor(risk * count + 1e-9));
}

}  // namespace pdm
