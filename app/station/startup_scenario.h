// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the desktop opens when it is started without a SCENARIO (and nothing is recovered): the newest file
// of Open Recent that still exists, so a restart goes on where the user was; else the bundled example
// (default_scenario.h), which FileController::openExample opens untitled so that it is never overwritten.
// GUI thread only.
#include <QString>

namespace pdm::station {

class RecentFiles;

struct StartupScenario {
  QString path;          // empty: nothing to open (no recent file, no example found)
  bool example = false;  // the bundled example rather than a file of the user's
};

[[nodiscard]] StartupScenario startupScenario(const RecentFiles* recent);

}  // namespace pdm::station
