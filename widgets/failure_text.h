// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a failure means, in the words a planner reads ("motor too hot at 3:12") instead of the file names of
// docs/formats.md ("motor_temperature"), which the command line and the files keep. Mission times as
// m:ss (h:mm:ss from an hour). Pure functions; any thread.
#include <QString>

#include "sim/failure_reason.h"

namespace pdm::gui {

// "motor too hot", "battery empty", "not enough thrust", ...; "home" for FailureReason::None.
[[nodiscard]] QString failureReasonText(FailureReason reason);
// The same for a reason's file name ("motor_temperature"); an unknown name is returned as it is.
[[nodiscard]] QString failureReasonText(const QString& name);
// "3:12" for 192.4 s, "1:02:03" for 3723 s.
[[nodiscard]] QString missionClock(double t_s);
// "motor too hot at 3:12".
[[nodiscard]] QString failureText(FailureReason reason, double t_s);

}  // namespace pdm::gui
