// SPDX-License-Identifier: GPL-3.0-or-later
// The plot widget and the panels built on the registry and on plan results: series by name, the 70 C
// limit line drawn where it belongs, curves for each selected route with arrival markers, forms built from
// the declared parameters, the candidate list and its selection.
#include <QFile>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "candidate_list.h"
#include "curve_panel.h"
#include "mission/replanning_problem.h"
#include "planner_panel.h"
#include "planner_param_form.h"
#include "planning/planner_registry.h"
#include "route_palette.h"
#include "route_prediction.h"
#include "time_series_plot.h"
#include "widget_test_support.h"

using pdm::gui::CurvePanel;
using pdm::gui::TimeSeriesPlot;

class PlotsTest : public QObject {
  Q_OBJECT

  std::shared_ptr<const pdm::ReplanningProblem> problem_ =
      pdm::buildReplanningProblem(pdm::test::loadBundled("paper-10wp.json"));

 private slots:
  void plotKeepsNamedSeriesMarkersAndLimit() {
    TimeSeriesPlot plot;
    plot.addSeries("a", {0, 1, 2}, {3, 4, 5});
    pdm::gui::SeriesStyle s;
    s.scatter = true;
    s.error_bars = {0.1, 0.2};
    plot.addSeries("b", {0, 1}, {1, 2, 3}, s);  // the shorter vector decides
    plot.addVerticalMarker(1.5, "wp");
    plot.setLimitLine(70.0, "limit");
    QCOMPARE(plot.seriesNames(), (QStringList{"a", "b"}));
    QCOMPARE(plot.seriesPointCount("a"), 3);
    QCOMPARE(plot.seriesPointCount("b"), 2);
    QCOMPARE(plot.seriesPointCount("c"), -1);
    QCOMPARE(plot.markerPositions(), (QVector<double>{1.5}));
    QCOMPARE(plot.limitLine(), std::optional<double>(70.0));
    plot.clear();
    QCOMPARE(plot.seriesCount(), 0);
    QVERIFY(!plot.limitLine());
    QVERIFY(plot.markerPositions().isEmpty());
  }

  void limitLineIsDrawnAtItsValue() {
    TimeSeriesPlot plot;
    plot.resize(800, 400);
    pdm::gui::SeriesStyle blue;
    blue.color = QColor(0, 114, 178);
    plot.addSeries("motor", {0, 100, 200, 300}, {45, 55, 66, 69}, blue);
    plot.setLimitLine(70.0, "70 C");
    plot.rescale();
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replotNow();
    const QImage image = plot.renderToImage(plot.size());
    pdm::test::keepScreenshot(image, "plot_limit_line");
    const QPointF left = plot.toPixel(10, 70), right = plot.toPixel(290, 70);
    const QColor red(214, 39, 40);
    const double on_line =
        pdm::test::rowCoverage(image, qRound(left.y()), qRound(left.x()), qRound(right.x()), red);
    QVERIFY2(on_line > 0.4, qPrintable(QString("limit colour covers %1 of its row").arg(on_line)));
    const double below = pdm::test::rowCoverage(image, qRound(plot.toPixel(10, 50).y()), qRound(left.x()),
                                                qRound(right.x()), red);
    QVERIFY(below < 0.05);
    // The series passes through its data points.
    QVERIFY(pdm::test::hasColourNear(image, plot.toPixel(100, 55), QColor(0, 114, 178), 2));
  }

  void savesPngAndPdfOffscreen() {
    TimeSeriesPlot plot;
    plot.addSeries("x", {0, 1}, {0, 1});
    QTemporaryDir dir;
    QVERIFY(plot.savePng(dir.filePath("p.png"), 640, 360));
    QVERIFY(plot.savePdf(dir.filePath("p.pdf"), 640, 360));
    QCOMPARE(QImage(dir.filePath("p.png")).size(), QSize(640, 360));
    QVERIFY(QFile(dir.filePath("p.pdf")).size() > 500);
    QCOMPARE(plot.renderToImage(QSize(300, 200)).size(), QSize(300, 200));
  }

  void curvePanelPlotsEachRouteWithArrivalMarkers() {
    const auto best = pdm::station::predictTrajectory(*problem_, {4, 8, 7, 9, 1});
    const auto initial = pdm::station::predictInitialRoute(*problem_);
    CurvePanel panel;
    panel.setCurves({{"#1", pdm::gui::routeColor(1), best}});
    QCOMPARE(panel.plot(CurvePanel::kBatteryPlot)->seriesNames(), (QStringList{"SoC", "voltage"}));
    QCOMPARE(panel.plot(CurvePanel::kTemperaturePlot)->seriesNames(),
             (QStringList{"motor 1", "motor 2", "battery"}));
    QCOMPARE(panel.plot(CurvePanel::kIndexPlot)->seriesNames(),
             (QStringList{"energy index", "health index"}));
    QCOMPARE(panel.plot(CurvePanel::kBatteryPlot)->seriesPointCount("SoC"),
             static_cast<int>(best.samples.size()));
    QCOMPARE(panel.plot(CurvePanel::kTemperaturePlot)->limitLine(), std::optional<double>(70.0));
    QVector<double> arrivals;
    for (const auto& e : best.events)
      if (e.type == pdm::TrajectoryEvent::Type::WaypointReached) arrivals << e.t_s;
    QVERIFY(arrivals.size() >= 6);  // 2 before the fault, then 4, 8, 7, 9, home
    for (double t : arrivals) QVERIFY(panel.plot(CurvePanel::kIndexPlot)->markerPositions().contains(t));

    panel.setCurves(
        {{"initial", pdm::gui::routeColor(0), initial.trajectory}, {"#1", pdm::gui::routeColor(1), best}});
    QCOMPARE(panel.plot(CurvePanel::kTemperaturePlot)->seriesCount(), 6);
    QVERIFY(panel.plot(CurvePanel::kBatteryPlot)->seriesNames().contains("#1 SoC"));
    QVERIFY(panel.plot(CurvePanel::kBatteryPlot)->seriesNames().contains("initial voltage"));
    panel.clear();
    QCOMPARE(panel.plot(CurvePanel::kIndexPlot)->seriesCount(), 0);
  }

  void plannerFormsComeFromTheRegistryAndItsDefaultsAreAccepted() {
    const pdm::PlannerRegistry registry = pdm::makePlannerRegistry();
    pdm::gui::PlannerPanel panel;
    panel.setPlanners(registry);
    QCOMPARE(panel.plannerNames().size(), static_cast<qsizetype>(registry.planners().size()));
    QCOMPARE(panel.currentPlanner(), QString::fromStdString(registry.default_planner));
    for (const pdm::PlannerInfo& info : registry.planners()) {
      panel.setCurrentPlanner(QString::fromStdString(info.name));
      QCOMPARE(panel.form()->specs().size(), info.params.size());
      const pdm::gui::PlanRequest request = panel.request();
      QCOMPARE(request.planner, info.name);
      QCOMPARE(request.params.size(), info.params.size());
      pdm::PlannerParams params = registry.paramsFor(info.name);
      for (const auto& [name, value] : request.params) {
        QVERIFY(panel.form()->editorFor(name));
        try {
          params.set(name, value);
        } catch (const pdm::ConfigurationError& e) {
          QFAIL(e.what());
        }
      }
    }
    QSignalSpy run(&panel, &pdm::gui::PlannerPanel::runRequested);
    panel.requestRun();
    QCOMPARE(run.count(), 1);
    panel.setRunning(true);
    panel.requestRun();
    QCOMPARE(run.count(), 1);  // not while running
  }

  void candidateListShowsTheInitialRouteFirstAndEmitsSelection() {
    pdm::gui::CandidateList list;
    pdm::Candidate initial, a, b;
    initial.route = {3, 4, 5, 1};
    initial.failure = pdm::FailureReason::Thrust;
    a.route = {4, 8, 1};
    a.feasible = true;
    a.reward = 377;
    b.route = {7, 1};
    b.feasible = true;
    b.reward = 200;
    list.setCandidates(initial, {a, b});
    QCOMPARE(list.rowCount(), 3);
    QCOMPARE(list.candidateAt(0)->route, initial.route);
    QCOMPARE(list.candidateAt(2)->reward, 200.0);
    QVERIFY(list.table()->item(0, 2)->text().contains("thrust"));
    QCOMPARE(list.table()->item(1, 0)->text(), QStringLiteral("4 → 8 → 1"));
    QSignalSpy selection(&list, &pdm::gui::CandidateList::selectionChanged);
    list.selectRows({0, 2});
    QCOMPARE(selection.count(), 1);
    QCOMPARE(selection[0][0].value<QList<int>>(), (QList<int>{0, 2}));
    QCOMPARE(list.selectedRows(), (QList<int>{0, 2}));
  }
};

PDM_WIDGET_TEST_MAIN(PlotsTest)
#include "plots_test.moc"
