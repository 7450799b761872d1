// SPDX-License-Identifier: GPL-3.0-or-later
// The plot widget and the panels built on the registry and on plan results: series by name, the 70 C
// limit line drawn where it belongs, curves for each selected route with arrival markers, forms built from
// the declared parameters, the candidate list and its selection.
#include <QFile>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "candidate_list.h"
#include "curve_panel.h"
#include "failure_text.h"
#include "mission/replanning_problem.h"
#include "planner_panel.h"
#include "planner_param_form.h"
#include "planning/planner_registry.h"
#include "ranking_note.h"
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

  // Three routes: every route's arrivals after the fault are marked in its colour, what they share (the
  // flight before the fault, the fault itself) once; after a real layout no label covers another or a marker
  // line.
  void curvesOfThreeRoutesMarkEveryRoutesArrivalsWithLabelsClearOfEachOther() {
    const auto a = pdm::station::predictTrajectory(*problem_, {4, 8, 9, 7, 1});
    const auto b = pdm::station::predictTrajectory(*problem_, {4, 8, 7, 1});
    const auto initial = pdm::station::predictInitialRoute(*problem_);
    CurvePanel panel;
    panel.resize(1100, 800);
    panel.setCurves({{"#1", pdm::gui::routeColor(1), a},
                     {"#2", pdm::gui::routeColor(2), b},
                     {"initial", pdm::gui::routeColor(0), initial.trajectory}});
    TimeSeriesPlot* plot = panel.plot(CurvePanel::kIndexPlot);
    const QVector<double> x = plot->markerPositions();
    const QVector<QColor> colors = plot->markerColors();
    const double fault_t = problem_->start.t_s;
    auto markedIn = [&](double t, const QColor& c) {
      for (int i = 0; i < x.size(); ++i)
        if (std::abs(x[i] - t) < 1e-9 && colors[i] == c) return true;
      return false;
    };
    const std::vector<std::pair<const pdm::Trajectory*, QColor>> routes{
        {&a, pdm::gui::routeColor(1)},
        {&b, pdm::gui::routeColor(2)},
        {&initial.trajectory, pdm::gui::routeColor(0)}};
    auto sharedByAnother = [&](const pdm::Trajectory* self, const pdm::TrajectoryEvent& e) {
      for (const auto& [other, color] : routes)
        if (other != self)
          for (const auto& o : other->events)
            if (o.type == e.type && o.id == e.id && std::abs(o.t_s - e.t_s) < 1e-6) return true;
      return false;
    };
    int own = 0, shared = 0;
    for (const auto& [trajectory, color] : routes)
      for (const auto& e : trajectory->events) {
        if (e.type != pdm::TrajectoryEvent::Type::WaypointReached) continue;
        QVERIFY2(x.contains(e.t_s), qPrintable(QString("no marker at %1 s").arg(e.t_s)));
        if (sharedByAnother(trajectory, e)) {
          QVERIFY(markedIn(e.t_s, QColor(120, 120, 120)));
          QCOMPARE(std::count(x.begin(), x.end(), e.t_s), 1);  // once, not once per route
          ++shared;
        } else {
          QVERIFY2(markedIn(e.t_s, color),
                   qPrintable(QString("arrival at %1 s not in its colour").arg(e.t_s)));
          ++own;
        }
      }
    QVERIFY(shared >= 2);  // waypoint 2 before the fault; 4 and 8, which #1 and #2 reach at the same time
    QVERIFY2(own >= 5, qPrintable(QString("%1 arrivals in their route's colour").arg(own)));
    // The flight before the fault and the fault itself once each.
    QCOMPARE(std::count_if(x.begin(), x.end(), [&](double t) { return t <= fault_t + 1e-9; }),
             std::count_if(a.events.begin(), a.events.end(),
                           [&](const pdm::TrajectoryEvent& e) { return e.t_s <= fault_t + 1e-9; }));
    QVERIFY(plot->markerLabels().contains(pdm::gui::failureReasonText(initial.summary.failure)));

    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    plot->replotNow();
    pdm::test::keepScreenshot(panel.grab().toImage(), "curves_three_routes_markers");
    const QVector<QRectF> boxes = plot->markerLabelRects();
    const QRect area = plot->plotAreaRect();
    int labelled = 0;
    for (int i = 0; i < boxes.size(); ++i) {
      if (boxes[i].isEmpty()) continue;
      ++labelled;
      for (int j = i + 1; j < boxes.size(); ++j)
        QVERIFY2(!boxes[i].intersects(boxes[j]),
                 qPrintable(QString("labels '%1' and '%2' overlap")
                                .arg(plot->markerLabels()[i], plot->markerLabels()[j])));
      for (int j = 0; j < x.size(); ++j) {
        const double line_x = plot->toPixel(x[j], 0).x();
        QVERIFY2(
            !(boxes[i].left() < line_x - 0.5 && boxes[i].right() > line_x + 0.5),
            qPrintable(
                QString("label '%1' crosses the marker at %2 s").arg(plot->markerLabels()[i]).arg(x[j])));
      }
      QVERIFY(area.adjusted(-1, -1, 1, 1).contains(boxes[i].toAlignedRect()));
    }
    QVERIFY(labelled >= 10);
  }

  // The Margin column is the planner's margin; the tool tips say which rule ranked each route.
  void candidateListShowsTheMarginAndWhyEachRouteRanksWhereItDoes() {
    pdm::Candidate a, b, c;
    a.route = {4, 8, 1};
    b.route = {8, 4, 1};
    c.route = {7, 1};
    for (pdm::Candidate* k : {&a, &b, &c}) k->feasible = true;
    a.reward = b.reward = 377;
    c.reward = 352;
    a.margin = 0.19;
    b.margin = 0.12;
    c.margin = 0.5;
    pdm::gui::CandidateList list;
    list.setCandidates(std::nullopt, {a, b, c});
    QTableWidget* t = list.table();
    int margin = -1;
    for (int col = 0; col < t->columnCount(); ++col)
      if (t->horizontalHeaderItem(col)->text() == "Margin") margin = col;
    QCOMPARE(margin, 2);  // beside the reward: the two keys of the ranking
    QCOMPARE(t->item(1, margin)->text(), QStringLiteral("0.190"));
    QCOMPARE(list.rankingNote(2),
             QStringLiteral("#2: same reward as #1; ranked lower: smaller margin 0.12 < 0.19"));
    QCOMPARE(t->item(2, 0)->toolTip(), list.rankingNote(2));
    QCOMPARE(list.rankingNote(1),
             QStringLiteral("#1: same reward as #2; ranked first: larger margin 0.19 > 0.12"));
    QCOMPARE(list.rankingNote(3), QStringLiteral("#3: lower reward: 352 < 377 of #2"));
    // bt and pf keep the first route found: #1 may have the smaller margin.
    list.setCandidates(std::nullopt, {b, a, c}, pdm::TieRule::FirstFound, "bt");
    QCOMPARE(list.rankingNote(1), QStringLiteral("#1: first found (bt keeps the paper's rule)"));
    QVERIFY2(
        list.rankingNote(2).contains("which was found first") && list.rankingNote(2).contains("0.19 > 0.12"),
        qPrintable(list.rankingNote(2)));
    // Under risk: fewer failed planning samples come before the margin.
    a.failures = 3;
    b.failures = 1;
    list.setCandidates(std::nullopt, {b, a});
    QVERIFY2(list.rankingNote(2).contains("more failed planning samples 3 > 1"),
             qPrintable(list.rankingNote(2)));
    // Margins that agree to the column's three decimals are told apart with more.
    QCOMPARE(pdm::gui::distinctMargins(0.31072, 0.31068),
             (std::pair<QString, QString>{"0.31072", "0.31068"}));
    QCOMPARE(pdm::gui::distinctMargins(0.19, 0.12), (std::pair<QString, QString>{"0.19", "0.12"}));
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
    QCOMPARE(list.table()->item(0, 3)->text(), QStringLiteral("not enough thrust at 0:00"));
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
