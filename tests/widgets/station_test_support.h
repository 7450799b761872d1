// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared by the QtTest suites that drive the whole station window: open a bundled scenario and plan it to
// the end, so a test starts from a chosen route. Kept apart from widget_test_support.h so that the widget
// suites do not compile against the station's headers.
#include <QTest>

#include "file_controller.h"
#include "main_window.h"
#include "mission_presenter.h"
#include "plan_request.h"
#include "planner_panel.h"
#include "widget_test_support.h"

namespace pdm::test {

// Opens paper-10wp and plans it with the exact planner, without a time limit, on the test's thread.
inline void openAndPlan(station::MainWindow& w) {
  QVERIFY(w.files()->openFile(scenarioPath("paper-10wp.json")));
  w.presenter()->refreshBaselineNow();
  w.plannerPanel()->setCurrentPlanner("exact");  // the request carries the form of the chosen planner
  gui::PlanRequest request = w.plannerPanel()->request();
  request.time_limit_s = 0;
  const auto outcome = w.presenter()->planNow(request);
  QVERIFY(outcome->ok());
  QVERIFY(outcome->result.has_solution);
}

}  // namespace pdm::test
