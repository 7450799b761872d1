// SPDX-License-Identifier: GPL-3.0-or-later
// The station under uncertainty (issue 10, item 7): a preset from the Uncertainty panel is one undo step; a
// risk-aware plan predicts every shown route on the evaluation samples, off the GUI thread, and shows
// P(failure) with its bound, the 5-95 % bands, the median and the alive fraction, and where samples failed;
// the point of no return at the plan's risk for the initial route and the answer; the figures are the core's Monte-Carlo prediction's (common random numbers: the same for any thread
// count); a cancelled prediction leaves no partial bands.
#include <QComboBox>
#include <QTableWidget>
#include <QTest>
#include <string_view>

#include "candidate_list.h"
#include "curve_panel.h"
#include "map_view.h"
#include "station_test_support.h"
#include "time_series_plot.h"
#include "uncertain_prediction.h"
#include "uncertainty/monte_carlo_predictor.h"
#include "uncertainty_panel.h"

using namespace pdm::station;

namespace {

constexpr int kSamples = 60;  // few, so the suite stays quick; the assertions are exact, not statistical

int column(const QTableWidget* t, const QString& header) {
  for (int c = 0; c < t->columnCount(); ++c)
    if (t->horizontalHeaderItem(c)->text() == header) return c;
  return -1;
}

}  // namespace

class StationUncertaintyTest : public QObject {
  Q_OBJECT

 private slots:
  void aPresetIsOneUndoStepAndShowsTheColumns() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp.json")));
    const pdm::Scenario before = w.document()->scenario();
    QTableWidget* table = w.candidateList()->table();
    const int p_fail = column(table, "P(fail)");
    QVERIFY(p_fail >= 0);
    QVERIFY(table->isColumnHidden(p_fail));

    QComboBox* preset = w.uncertaintyPanel()->presetCombo();
    const int windy = preset->findData(static_cast<int>(pdm::UncertaintyPreset::WindyDay));
    QVERIFY(windy >= 0);
    emit preset->activated(windy);
    const pdm::Scenario& after = w.document()->scenario();
    QVERIFY(after.simulation.mode == pdm::SimulationMode::Stochastic);
    QVERIFY(after.uncertainty.has_value());
    QVERIFY(after.environment && after.environment->wind);
    QCOMPARE(after.environment->wind->speed_mps, 8.0);
    QCOMPARE(after.waypoints, before.waypoints);  // nothing else changed
    QVERIFY(!table->isColumnHidden(p_fail));

    w.document()->undoStack()->undo();
    QVERIFY(w.document()->scenario() == before);
    QVERIFY(table->isColumnHidden(p_fail));
    QCOMPARE(preset->currentData().toInt(), static_cast<int>(pdm::UncertaintyPreset::None));
  }

  void aRiskAwarePlanShowsTheCoresFailureProbabilityBandsAndFailures() {
    MainWindow w(MainWindow::Options{.interactive = false});
    QVERIFY(w.files()->openFile(pdm::test::scenarioPath("paper-10wp-uncertain.json")));
    w.presenter()->setPredictionSamples(kSamples);
    w.presenter()->refreshBaselineNow();
    w.plannerPanel()->setCurrentPlanner("beam");
    pdm::gui::PlanRequest request = w.plannerPanel()->request();
    QVERIFY(request.risk > 0.0);  // a stochastic mission plans risk-aware by default
    request.risk_samples = 50;
    request.time_limit_s = 0;
    const auto outcome = w.presenter()->planNow(request);
    QVERIFY(outcome->ok());
    QVERIFY(outcome->result.has_solution);
    QVERIFY(outcome->problem->chance != nullptr);
    QCOMPARE(static_cast<int>(outcome->problem->chance->samples.size()), 50);

    // Row 1's prediction is the core's Monte Carlo on the evaluation stream, here on one thread.
    const RoutePrediction* best = w.presenter()->predictionFor(1);
    QVERIFY(best && best->uncertain);
    pdm::MonteCarloOptions mc;
    mc.samples = kSamples;
    mc.seed = w.document()->scenario().simulation.seed;
    mc.stream = pdm::SampleStream::Evaluation;
    mc.threads = 1;
    auto nominal = w.presenter()->baseline()->problem;
    const pdm::MonteCarloResult core =
        pdm::predictMonteCarlo(nominal, *w.document()->scenario().uncertainty, best->summary.route, mc);
    QCOMPARE(best->uncertain->summary.failures, core.summary.failures);
    QCOMPARE(best->uncertain->summary.p_failure_upper, core.summary.p_failure_upper);
    QCOMPARE(static_cast<int>(best->uncertain->failures.size()), *core.summary.failures);

    QTableWidget* table = w.candidateList()->table();
    const QString shown = table->item(1, column(table, "P(fail)"))->text();
    QCOMPARE(shown, QString::number(100.0 * *core.summary.p_failure, 'f', 1) + " %");
    QVERIFY(!table->item(1, column(table, "P(fail) ≤"))->text().isEmpty());

    // The point of no return at the plan's risk for the initial route and the answer, not for the others.
    QVERIFY(best->uncertain->no_return_at_risk.has_value());
    QCOMPARE(best->uncertain->no_return_samples, std::min(kNoReturnSamples, kSamples));
    QVERIFY(table->item(1, column(table, "No return (s)"))->font().italic());
    QVERIFY(table->item(1, column(table, "No return (s)"))->toolTip().contains("at risk"));
    const RoutePrediction* second = w.presenter()->predictionFor(2);
    QVERIFY(second && second->uncertain && !second->uncertain->no_return_at_risk);
    QVERIFY(!table->item(2, column(table, "No return (s)"))->font().italic());

    // Rows 1 and 0 selected: a band per quantity and route, the medians, the alive fractions.
    w.candidateList()->selectRows({1, 0});
    auto* battery = w.curvePanel()->plot(pdm::gui::CurvePanel::kBatteryPlot);
    QCOMPARE(battery->bandCount(), 2 * 2);  // SoC and voltage, two routes
    auto* indices = w.curvePanel()->plot(pdm::gui::CurvePanel::kIndexPlot);
    QVERIFY(indices->seriesPointCount("#1 still flying") > 1);
    QVERIFY(indices->seriesPointCount("#1 energy index median") > 1);

    // The initial route fails in every sample (thrust at waypoint 4): its failures are marked on the map.
    const RoutePrediction* initial = w.presenter()->predictionFor(0);
    QVERIFY(initial && initial->uncertain);
    QCOMPARE(*initial->uncertain->summary.failures, kSamples);
    QVERIFY(initial->uncertain->no_return_at_risk.has_value());
    int marks = 0;
    for (const pdm::gui::MapTrack& t : w.mapView()->scene().tracks) marks += static_cast<int>(t.failures.size());
    QCOMPARE(marks, kSamples + *core.summary.failures);
  }

  void aCancelledPredictionLeavesNoBands() {
    const pdm::Scenario s = pdm::test::loadBundled("paper-10wp-uncertain.json");
    auto problem = pdm::buildReplanningProblem(s);
    UncertainOptions o;
    o.samples = kSamples;
    o.control.requestStop();
    QVERIFY(predictUncertain(problem, {4, 8, 9, 7, 1}, o) == nullptr);
    long last = 0;
    o.control = pdm::WorkControl([&](long done, long total, std::string_view) {
      QCOMPARE(total, static_cast<long>(kSamples));
      last = done;
    });
    const auto full = predictUncertain(problem, {4, 8, 9, 7, 1}, o);
    QVERIFY(full != nullptr);
    QCOMPARE(last, static_cast<long>(kSamples));
    QCOMPARE(full->summary.samples, kSamples);
  }
};

QTEST_MAIN(StationUncertaintyTest)
#include "station_uncertainty_test.moc"
