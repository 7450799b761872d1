// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Core value types carried by signals (queued across threads by the planner runner, recorded by
// QSignalSpy in tests). Include where such a signal is connected; call registerCoreMetaTypes() once
// before the first queued connection.
#include <QMetaType>

#include "mission/motor_fault.h"
#include "plan_request.h"
#include "planning/plan_result.h"
#include "planning/progress_sink.h"
#include "waypoint_field.h"

Q_DECLARE_METATYPE(pdm::MotorFault)
Q_DECLARE_METATYPE(pdm::ProgressReport)
Q_DECLARE_METATYPE(pdm::PlanResult)
Q_DECLARE_METATYPE(pdm::gui::PlanRequest)
Q_DECLARE_METATYPE(pdm::gui::WaypointField)

namespace pdm::gui {

inline void registerCoreMetaTypes() {
  qRegisterMetaType<pdm::MotorFault>();
  qRegisterMetaType<pdm::ProgressReport>();
  qRegisterMetaType<pdm::PlanResult>();
  qRegisterMetaType<pdm::gui::PlanRequest>();
  qRegisterMetaType<pdm::gui::WaypointField>();
}

}  // namespace pdm::gui
