// SPDX-License-Identifier: GPL-3.0-or-later
#include "startup_scenario.h"

#include "default_scenario.h"
#include "recent_files.h"

namespace pdm::station {

StartupScenario startupScenario(const RecentFiles* recent) {
  if (recent)
    if (const QString last = recent->lastExisting(); !last.isEmpty()) return {last, false};
  const QString example = findBundledScenario();
  return {example, !example.isEmpty()};
}

}  // namespace pdm::station
