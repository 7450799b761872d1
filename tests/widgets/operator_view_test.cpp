// SPDX-License-Identifier: GPL-3.0-or-later
// The operator's view in the widgets: the predicted track follows the simulated x, y within a pixel at the
// default zoom and is simplified once per zoom, not per repaint; the View toggle hides it; the point of no
// return is marked; the candidate list and the leg table say what the predictions say; several routes share
// a one-row legend per plot; a shaded band lies under the series.
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include "candidate_list.h"
#include "curve_panel.h"
#include "leg_table.h"
#include "map_tracks.h"
#include "map_view.h"
#include "mission/replanning_problem.h"
#include "polyline_simplifier.h"
#include "route_palette.h"
#include "route_prediction.h"
#include "time_series_plot.h"
#include "widget_test_support.h"

using pdm::gui::CurvePanel;
using pdm::gui::MapView;
using pdm::gui::TimeSeriesPlot;

class OperatorViewTest : public QObject {
  Q_OBJECT

  std::shared_ptr<const pdm::ReplanningProblem> problem_ =
      pdm::buildReplanningProblem(pdm::test::loadBundled("paper-10wp.json"));
  const std::vector<int> route_ = {4, 8, 9, 7, 1};  // the exact planner's answer

  pdm::station::RoutePrediction chosen() const {
    pdm::Candidate c;
    c.route = route_;
    return pdm::station::predictCandidate(*problem_, c);
  }

  pdm::gui::MapScene scene(const pdm::station::RoutePrediction& chosen,
                           const pdm::station::RoutePrediction* initial = nullptr) const {
    pdm::gui::MapScene s;
    s.waypoints = problem_->scenario.waypoints;
    s.initial_route = problem_->scenario.initial_route;
    for (const auto& t : problem_->pre_fault.samples) s.flown_track << QPointF(t.x_m, t.y_m);
    s.fault_point = QPointF(problem_->start.x_m, problem_->start.y_m);
    s.visited = problem_->start.visited;
    s.chosen_route = route_;
    s.chosen_color = pdm::gui::routeColor(1);
    if (initial)
      s.tracks.push_back(
          pdm::station::predictedTrack(*initial, problem_->start.t_s, pdm::gui::routeColor(0), false));
    s.tracks.push_back(
        pdm::station::predictedTrack(chosen, problem_->start.t_s, pdm::gui::routeColor(1), true));
    return s;
  }

  void show(MapView& view, const pdm::gui::MapScene& s) {
    view.resize(900, 700);
    view.setScene(s);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
  }

  // Screen points of the track that nothing else covers: markers, labels' usual places, the legend.
  QVector<QPointF> uncovered(const MapView& view, const pdm::gui::MapTrack& track) const {
    QVector<QPointF> out;
    for (const QPointF& w : track.points) {
      const QPointF p = view.toScreen(w.x(), w.y());
      bool covered = p.x() < 210 && p.y() > view.height() - 130;                        // the legend
      covered = covered || (p.x() > view.width() - 140 && p.y() > view.height() - 50);  // the scale bar
      for (const pdm::Waypoint& wp : view.scene().waypoints)
        covered = covered || QLineF(p, view.toScreen(wp.x_m, wp.y_m)).length() < 14.0;
      if (view.scene().fault_point)
        covered =
            covered ||
            QLineF(p, view.toScreen(view.scene().fault_point->x(), view.scene().fault_point->y())).length() <
                12;
      if (track.no_return)
        covered =
            covered || QLineF(p, view.toScreen(track.no_return->x(), track.no_return->y())).length() < 60;
      if (!covered) out << p;
    }
    return out;
  }

 private slots:
  void simplifiedPolylineKeepsEveryPointWithinTheTolerance() {
    QVector<QPointF> arc;
    for (int i = 0; i <= 400; ++i) arc << QPointF(280 * std::cos(i * 0.01), 280 * std::sin(i * 0.01));
    for (int i = 1; i <= 100; ++i) arc << QPointF(280 * std::cos(4.0) + i * 3.0, 280 * std::sin(4.0));
    for (double tol : {0.05, 0.5, 5.0}) {
      const QVector<QPointF> s = pdm::gui::simplifyPolyline(arc, tol);
      QVERIFY(s.size() < arc.size());
      QCOMPARE(s.front(), arc.front());
      QCOMPARE(s.back(), arc.back());
      for (const QPointF& p : arc) QVERIFY(pdm::gui::distanceToPolyline(p, s) <= tol + 1e-9);
    }
    QCOMPARE(pdm::gui::simplifyPolyline(arc, 5.0).size() < pdm::gui::simplifyPolyline(arc, 0.05).size(),
             true);
  }

  void trackFollowsTheSimulatedPositionsWithinAPixel() {
    const auto predicted = chosen();
    MapView view;
    show(view, scene(predicted));
    const pdm::gui::MapTrack& track = view.scene().tracks.front();
    QVERIFY(track.points.size() > 100);
    // The points are the prediction's own samples, from the fault on.
    QCOMPARE(track.points.front(), QPointF(problem_->start.x_m, problem_->start.y_m));
    QCOMPARE(track.points.back(),
             QPointF(predicted.trajectory.samples.back().x_m, predicted.trajectory.samples.back().y_m));

    const QVector<QPointF> drawn = view.drawnTrack(0);
    QVERIFY2(drawn.size() < track.points.size(), "the track is simplified");
    QPolygonF drawn_px;
    for (const QPointF& w : drawn) drawn_px << view.toScreen(w.x(), w.y());
    double worst = 0.0;
    for (const QPointF& w : track.points)
      worst = std::max(worst, pdm::gui::distanceToPolyline(view.toScreen(w.x(), w.y()), drawn_px));
    QVERIFY2(worst < 1.0, qPrintable(QString("a sample is %1 px off the drawn track").arg(worst)));

    const QImage image = view.grab().toImage();
    pdm::test::keepScreenshot(image, "map_predicted_track");
    const QVector<QPointF> visible = uncovered(view, track);
    int hits = 0;
    for (const QPointF& p : visible) hits += pdm::test::hasColourNear(image, p, track.color, 1) ? 1 : 0;
    QVERIFY2(hits >= visible.size() * 97 / 100,
             qPrintable(QString("%1 of %2 samples have the track's colour within a pixel")
                            .arg(hits)
                            .arg(visible.size())));
  }

  void simplifiesOncePerZoomNotPerRepaint() {
    MapView view;
    show(view, scene(chosen()));
    const QVector<QPointF> before = view.drawnTrack(0);
    pdm::test::drag(&view, QPointF(450, 30), QPointF(520, 90));  // pan: the same zoom
    QVERIFY(view.drawnTrack(0).constData() == before.constData());
    view.zoomIn();
    view.zoomIn();
    view.zoomIn();
    QVERIFY(view.drawnTrack(0).size() > before.size());
  }

  void theViewToggleHidesTheTrackAndKeepsTheStraightLegs() {
    MapView view;
    show(view, scene(chosen()));
    const pdm::gui::MapTrack track = view.scene().tracks.front();
    // Samples of the track far from every straight leg of the chosen route.
    const QVector<QPointF> legs = view.scene().routeAfterFault(route_);
    QPolygonF legs_px;
    for (const QPointF& w : legs) legs_px << view.toScreen(w.x(), w.y());
    QVector<QPointF> off_legs;
    for (const QPointF& p : uncovered(view, track))
      if (pdm::gui::distanceToPolyline(p, legs_px) > 12.0) off_legs << p;
    QVERIFY2(off_legs.size() >= 5, qPrintable(QString::number(off_legs.size())));
    auto hits = [&](const QImage& image) {
      int n = 0;
      for (const QPointF& p : off_legs) n += pdm::test::hasColourNear(image, p, track.color, 1) ? 1 : 0;
      return n;
    };
    const int shown = hits(view.grab().toImage());
    view.setTracksVisible(false);
    QVERIFY(!view.tracksVisible());
    const QImage hidden_image = view.grab().toImage();
    pdm::test::keepScreenshot(hidden_image, "map_tracks_hidden");
    QVERIFY2(shown >= off_legs.size() * 9 / 10,
             qPrintable(QString("%1 of %2").arg(shown).arg(off_legs.size())));
    QCOMPARE(hits(hidden_image), 0);
    // Without tracks the chosen route is the thick line again: its leg midpoints are in its colour.
    for (int i = 1; i < legs_px.size(); ++i)
      QVERIFY(pdm::test::hasColourNear(hidden_image, (legs_px[i - 1] + legs_px[i]) / 2,
                                       pdm::gui::routeColor(1), 2));
  }

  void thePointOfNoReturnIsMarked() {
    const auto initial = pdm::station::predictInitialRoute(*problem_);
    QCOMPARE(initial.no_return.kind, pdm::PointOfNoReturn::Kind::At);
    MapView view;
    show(view, scene(chosen(), &initial));
    const pdm::gui::MapTrack& track = view.scene().tracks.front();
    QVERIFY(track.no_return.has_value());
    QCOMPARE(track.no_return_t_s, initial.no_return.t_s);
    const QImage image = view.grab().toImage();
    pdm::test::keepScreenshot(image, "map_no_return");
    QVERIFY(pdm::test::hasColourNear(image, view.toScreen(track.no_return->x(), track.no_return->y()),
                                     track.color, 2));
  }

  void candidateListShowsThePointOfNoReturn() {
    pdm::gui::CandidateList list;
    pdm::Candidate initial, a, b;
    initial.route = {3, 4, 1};
    a.route = {4, 1};
    a.feasible = true;
    b.route = {5, 1};
    b.feasible = true;
    list.setCandidates(initial, {a, b});
    pdm::PointOfNoReturn at;
    at.kind = pdm::PointOfNoReturn::Kind::At;
    at.t_s = 412.4;
    pdm::PointOfNoReturn always;
    always.kind = pdm::PointOfNoReturn::Kind::Always;
    list.setNoReturn(0, at);
    list.setNoReturn(1, always);
    list.setNoReturn(2, pdm::PointOfNoReturn{});
    list.setNoReturn(7, at);  // no such row: ignored
    QTableWidget* t = list.table();
    int column = -1;  // found by its header: the P(failure) columns follow it
    for (int c = 0; c < t->columnCount(); ++c)
      if (t->horizontalHeaderItem(c)->text() == "No return (s)") column = c;
    QVERIFY(column >= 0);
    QCOMPARE(t->horizontalHeaderItem(column)->text(), QString("No return (s)"));
    QVERIFY(!t->horizontalHeaderItem(column)->toolTip().isEmpty());
    QCOMPARE(t->item(0, column)->text(), QString("412"));
    QCOMPARE(t->item(1, column)->text(), QString("always"));
    QCOMPARE(t->item(2, column)->text(), QString("never"));
  }

  void legTableShowsOneRowPerLegAndItsTotals() {
    const auto predicted = chosen();
    pdm::gui::LegTable legs;
    legs.setLegs("#1 · 4 → 8 → 9 → 7 → 1", pdm::gui::routeColor(1), predicted.legs);
    QCOMPARE(legs.rowCount(), static_cast<int>(route_.size()));
    QTableWidget* t = legs.table();
    QCOMPARE(t->item(0, pdm::gui::LegTable::kFrom)->text(), QString("fault"));
    QCOMPARE(t->item(1, pdm::gui::LegTable::kFrom)->text(), QString("4"));
    QCOMPARE(t->item(4, pdm::gui::LegTable::kTo)->text(), QString("1"));
    double energy = 0.0;
    for (int row = 0; row < legs.rowCount(); ++row)
      energy += t->item(row, pdm::gui::LegTable::kEnergy)->data(Qt::UserRole).toDouble();
    double expected = 0.0;
    for (const pdm::LegRow& r : predicted.legs) expected += r.energy_wh;
    QVERIFY(std::abs(energy - expected) < 1e-9);
    QVERIFY2(legs.summary().contains(QString::number(expected, 'f', 1)), qPrintable(legs.summary()));
    // The initial route fails on its last leg: that row says so and has no arrival.
    const auto initial = pdm::station::predictInitialRoute(*problem_);
    legs.setLegs("initial", pdm::gui::routeColor(0), initial.legs);
    const int last = legs.rowCount() - 1;
    QCOMPARE(t->item(last, pdm::gui::LegTable::kSoc)->text(), QString("fails"));
    QVERIFY(t->item(last, pdm::gui::LegTable::kSoc)->toolTip().contains("thrust"));
    QVERIFY(legs.summary().contains("fails: not enough thrust"));
    legs.clear();
    QCOMPARE(legs.rowCount(), 0);
  }

  void severalRoutesShareAOneRowLegendPerPlot() {
    const auto one = chosen();
    const auto initial = pdm::station::predictInitialRoute(*problem_);
    CurvePanel panel;
    panel.resize(1000, 760);
    panel.setCurves({{"#1", pdm::gui::routeColor(1), one.trajectory},
                     {"#2", pdm::gui::routeColor(2), one.trajectory},
                     {"initial", pdm::gui::routeColor(0), initial.trajectory}});
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    TimeSeriesPlot* temps = panel.plot(CurvePanel::kTemperaturePlot);
    QCOMPARE(temps->seriesCount(), 9);  // every route's every quantity is plotted
    QCOMPARE(temps->legendNames(), (QStringList{"motor 1", "motor 2", "battery", "#1", "#2", "initial"}));
    for (int i = 0; i < CurvePanel::kPlotCount; ++i) {
      TimeSeriesPlot* plot = panel.plot(i);
      plot->replotNow();
      const QRect legend = plot->legendRect(), area = plot->plotAreaRect();
      QVERIFY2(legend.height() <= 24,
               qPrintable(QString("plot %1: legend %2 px tall").arg(i).arg(legend.height())));
      QVERIFY(legend.bottom() <= area.top());  // above the data, never over it
      QVERIFY2(
          area.height() > 0.6 * plot->height(),
          qPrintable(
              QString("plot %1: %2 of %3 px for the data").arg(i).arg(area.height()).arg(plot->height())));
    }
    pdm::test::keepScreenshot(panel.grab().toImage(), "curves_three_routes");
    // One route keeps a colour per quantity, each series named in the legend.
    panel.setCurves({{"#1", pdm::gui::routeColor(1), one.trajectory}});
    QCOMPARE(panel.plot(CurvePanel::kBatteryPlot)->legendNames(), (QStringList{"SoC", "voltage"}));
  }

  void aBandIsShadedUnderTheSeries() {
    TimeSeriesPlot plot;
    plot.resize(800, 400);
    const QColor blue(0, 114, 178);
    plot.addBand({0, 100, 200}, {40, 40, 40}, {60, 60, 60}, blue);
    pdm::gui::SeriesStyle median;
    median.color = blue;
    plot.addSeries("median", {0, 100, 200}, {50, 50, 50}, median);
    QCOMPARE(plot.bandCount(), 1);
    QCOMPARE(plot.seriesCount(), 1);
    QCOMPARE(plot.legendNames(), QStringList{"median"});
    plot.rescale();
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replotNow();
    const QRect area = plot.plotAreaRect();
    for (double y : {40.0, 60.0})
      QVERIFY(area.contains(plot.toPixel(100, y).toPoint()));  // rescale covers it
    plot.setYRange(0, 100);
    plot.replotNow();
    const QImage image = plot.renderToImage(plot.size());
    pdm::test::keepScreenshot(image, "plot_band");
    const QColor inside = image.pixelColor(plot.toPixel(100, 56).toPoint());
    QVERIFY2(inside.blue() > inside.red() + 30, qPrintable(inside.name()));
    const QColor outside = image.pixelColor(plot.toPixel(100, 73).toPoint());
    QVERIFY2(std::abs(outside.blue() - outside.red()) < 10, qPrintable(outside.name()));
    plot.clearSeries();
    QCOMPARE(plot.bandCount(), 0);
  }
};

PDM_WIDGET_TEST_MAIN(OperatorViewTest)
#include "operator_view_test.moc"
