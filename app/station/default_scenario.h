// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where the bundled example scenario (paper-10wp.json) is: $PDM_SCENARIOS_DIR, next to an installed
// executable (../share/pdm-station/scenarios), the install prefix, or the source tree the program was built
// from (a compile definition). GUI thread (needs QCoreApplication for the executable's directory).
#include <QString>

namespace pdm::station {

// The first existing path, or "" when none is found.
[[nodiscard]] QString findBundledScenario(const QString& file_name = QStringLiteral("paper-10wp.json"));

// Whether `path` is a scenario of that bundled folder (the one findBundledScenario() finds): the station
// opens such a file as an example, untitled, so that Save never overwrites the bundled copy.
[[nodiscard]] bool isBundledScenario(const QString& path);

}  // namespace pdm::station
