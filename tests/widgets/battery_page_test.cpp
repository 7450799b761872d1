// SPDX-License-Identifier: GPL-3.0-or-later
// The Battery tab: a fit off the GUI thread with progress and cancel, measured against fitted curves, an
// aging forecast, and the pack's health set into the mission as one undo step that the planner flies.
#include <QLabel>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>

#include "battery_fit_runner.h"
#include "battery_page.h"
#include "document.h"
#include "mission/replanning_problem.h"
#include "time_series_plot.h"
#include "widget_test_support.h"

using namespace pdm::station;

namespace {

const QString kData = QStringLiteral(PDM_SOURCE_DIR "/tests/data/battery/");

}  // namespace

class BatteryPageTest : public QObject {
  Q_OBJECT

  pdm::Scenario original_ = pdm::test::loadBundled("paper-10wp.json");

 private slots:
  void fitsOffTheGuiThreadWithProgress() {
    Document doc;
    doc.reset(original_, {});
    BatteryPage page(&doc);
    page.setInteractive(false);
    QVERIFY(page.loadDischarges({kData + "b0005_cycle1.csv"}));
    QSignalSpy progress(page.runner(), &BatteryFitRunner::progress);
    QSignalSpy done(&page, &BatteryPage::fitFinished);
    QVERIFY(page.startFit());
    QVERIFY(page.runner()->isRunning());
    QVERIFY(!page.startFit());  // one at a time
    QVERIFY(done.wait(120000));
    QVERIFY(progress.count() >= 3);
    QVERIFY(page.fit());
    QVERIFY(page.fit()->converged);
    QVERIFY(page.fit()->rmse_mv < 5.0);
    QCOMPARE(page.resultTable()->rowCount(), 7);
    QCOMPARE(page.resultTable()->item(0, 0)->text(), QString("qMax"));
    // Measured points and fitted line, and the residuals.
    QCOMPARE(page.voltagePlot()->seriesCount(), 2);
    QCOMPARE(page.residualPlot()->seriesCount(), 1);
    QCOMPARE(page.voltagePlot()->seriesPointCount("b0005_cycle1.csv"), 173);
    QCOMPARE(doc.undoStack()->count(), 0);  // a fit does not change the mission
  }

  void cancelKeepsTheBestPointSoFar() {
    Document doc;
    doc.reset(original_, {});
    BatteryPage page(&doc);
    page.setInteractive(false);
    QVERIFY(page.loadDischarges({kData + "b0005_cycle1.csv", kData + "b0005_cycle2.csv"}));
    QSignalSpy progress(page.runner(), &BatteryFitRunner::progress);
    QSignalSpy done(&page, &BatteryPage::fitFinished);
    QVERIFY(page.startFit());
    QVERIFY(progress.wait(60000));
    page.cancelFit();
    QVERIFY(done.wait(60000));
    QVERIFY(page.fit());
    QVERIFY(page.fit()->stopped);
    QCOMPARE(page.fit()->files.size(), std::size_t{2});
    QVERIFY(!page.runner()->isRunning());
  }

  void setsThePacksHealthAsOneUndoStep() {
    Document doc;
    doc.reset(original_, {});
    BatteryPage page(&doc);
    page.setInteractive(false);
    QVERIFY(page.loadHistory(kData + "b0005_capacity.csv"));
    QVERIFY(page.forecast());
    QVERIFY(page.forecast()->eol_p50.has_value());
    QVERIFY(page.fadePlot()->bandCount() == 1);
    // The pack at the history's last cycle: its measured capacity over the first cycle's.
    QVERIFY(page.healthFromForecast());
    QVERIFY(std::abs(page.capacityFraction() - 1.3250793286429356 / 1.8564874208181574) < 1e-3);
    QCOMPARE(page.forecast()->train, 168);  // a loaded history trains on every row unless told otherwise
    // Forty cycles on: the forecast's median, below today's.
    page.findChild<QSpinBox*>("packCycle")->setValue(208);
    QVERIFY(page.healthFromForecast());
    QVERIFY(page.capacityFraction() < 1.3250793286429356 / 1.8564874208181574);
    QSignalSpy changed(&doc, &Document::changed);
    page.setHealthFields(0.8, 1.3);
    QVERIFY(page.applyHealth());
    QCOMPARE(changed.count(), 1);
    QCOMPARE(doc.undoStack()->count(), 1);
    QVERIFY(doc.scenario().battery_health.has_value());
    QCOMPARE(doc.scenario().battery_health->capacity_fraction, 0.8);
    QCOMPARE(doc.scenario().battery_health->resistance_factor, 1.3);
    // The planner's problem is built from the document: it flies the aged pack.
    const auto problem = pdm::buildReplanningProblem(doc.scenario());
    QCOMPARE(problem->model->params().capacity_fraction, 0.8);
    QVERIFY(page.findChild<QLabel*>("healthLabel")->text().contains("80.0 %"));
    doc.undoStack()->undo();
    QCOMPARE(doc.scenario(), original_);
    QVERIFY(page.findChild<QLabel*>("healthLabel")->text().contains("as built"));
    doc.undoStack()->redo();
    QVERIFY(page.clearHealth());
    QVERIFY(!doc.scenario().battery_health.has_value());
  }

  void refusesBadFiles() {
    Document doc;
    doc.reset(original_, {});
    BatteryPage page(&doc);
    page.setInteractive(false);
    QSignalSpy messages(&page, &BatteryPage::message);
    QVERIFY(!page.loadDischarges({kData + "b0005_capacity.csv"}));  // a history is not a discharge
    QVERIFY(messages.last().first().toString().contains("b0005_capacity.csv"));
    QVERIFY(!page.startFit());
    QVERIFY(!page.loadHistory(kData + "README.md"));
    QVERIFY(!page.healthFromForecast());
  }

  void screenshot() {
    Document doc;
    doc.reset(original_, {});
    BatteryPage page(&doc);
    page.setInteractive(false);
    page.resize(1400, 900);
    QVERIFY(page.loadDischarges({kData + "b0005_cycle1.csv", kData + "b0005_cycle2.csv"}));
    QVERIFY(page.fitNow());
    QVERIFY(page.loadHistory(kData + "b0005_capacity.csv"));
    page.show();
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    const QImage image = page.grab().toImage();
    QVERIFY(!image.isNull());
    pdm::test::keepScreenshot(image, "battery_page");
  }
};

PDM_WIDGET_TEST_MAIN(BatteryPageTest)
#include "battery_page_test.moc"
