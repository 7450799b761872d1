// SPDX-License-Identifier: GPL-3.0-or-later
#include "fly_view.h"

#include <QSplitter>
#include <QVBoxLayout>
#include <QVector>
#include <algorithm>
#include <cmath>

#include "failure_text.h"
#include "fly_controller.h"
#include "fly_panel.h"
#include "map_view.h"
#include "time_series_plot.h"

namespace pdm::station {
namespace {

const QColor kVoltage(0, 114, 178);
const QColor kMotor1(230, 159, 0);
const QColor kMotor2(213, 94, 0);
const QColor kBatteryTemp(86, 180, 233);
const QColor kNow(40, 40, 40);
const QColor kReplan(0, 158, 115);
const QColor kDetection(213, 40, 0);
constexpr int kBandAlpha = 50;

// How the flight ended, in words: "landed at a rally point", "motor too hot", ... ("home" for home).
QString outcomeText(const MissionOutcome& o) {
  if (o.kind == MissionOutcome::Kind::Rally) return gui::failureReasonText(QStringLiteral("rally"));
  return o.kind == MissionOutcome::Kind::Home ? gui::failureReasonText(FailureReason::None)
                                              : gui::failureReasonText(o.failure);
}

QVector<double> slice(const std::vector<double>& v, std::size_t from, std::size_t to) {
  return QVector<double>(v.begin() + static_cast<std::ptrdiff_t>(from),
                         v.begin() + static_cast<std::ptrdiff_t>(to));
}

struct Quantity {
  BandQuantity band;
  double TelemetrySample::*observed;
  QColor color;
  QString name;
};

// Each band from its decision to the next decision made by T (the last one to its end), then the
// observation up to T over it.
void plotQuantities(gui::TimeSeriesPlot* plot, const FlightReplay& replay, double t_s,
                    const std::vector<Quantity>& quantities) {
  plot->clearSeries();
  plot->clearMarkers();
  const auto& bands = replay.flight().bands;
  const int active = replay.bandIndexAt(t_s);
  for (int k = 0; k <= active; ++k) {
    const BandedCurves& c = *bands[static_cast<std::size_t>(k)].curves;
    const double until = k < active ? bands[static_cast<std::size_t>(k) + 1].t_s : INFINITY;
    std::size_t end = 0;
    while (end < c.t_s.size() && c.t_s[end] <= until) ++end;
    if (end < 2) continue;
    const QVector<double> x = slice(c.t_s, 0, end);
    for (const Quantity& q : quantities) {
      const Band& b = c.band(q.band);
      QColor fill = q.color;
      fill.setAlpha(kBandAlpha);
      plot->addBand(x, slice(b.p5, 0, end), slice(b.p95, 0, end), fill);
      gui::SeriesStyle median;
      median.color = q.color;
      median.width_px = 0.9;
      median.dashed = true;
      median.in_legend = false;
      plot->addSeries(q.name + QObject::tr(" median %1").arg(k), x, slice(b.p50, 0, end), median);
    }
  }
  const int last = replay.sampleIndexAt(t_s);
  const auto& telemetry = replay.flight().telemetry;
  for (const Quantity& q : quantities) {
    QVector<double> x, y;
    for (int i = 0; i <= last; ++i) {
      x << telemetry[static_cast<std::size_t>(i)].t_s;
      y << telemetry[static_cast<std::size_t>(i)].*q.observed;
    }
    gui::SeriesStyle style;
    style.color = q.color;
    style.width_px = 1.4;
    plot->addSeries(q.name + QObject::tr(" observed"), x, y, style);
  }
  gui::SeriesStyle band_key;
  band_key.color = QColor(150, 150, 150, 110);
  band_key.width_px = 7.0;
  plot->addLegendEntry(QObject::tr("DM's 5–95 %"), band_key);
  for (const ReplanRecord& r : replay.replansBy(t_s))
    plot->addVerticalMarker(
        r.t_s, r.reason == ReplanReason::Deviation ? QObject::tr("deviation") : QObject::tr("replan"),
        kReplan);
  for (const DetectionRecord& d : replay.flight().detections)
    if (d.t_s <= t_s)
      plot->addVerticalMarker(d.t_s, QString(), kDetection);  // unlabelled: the replan's follows
  plot->addVerticalMarker(t_s, QObject::tr("now"), kNow);
  plot->rescale();
  plot->setXRange(0.0, std::max(1.0, replay.durationS() * 1.03));  // room for the "now" label at the end
}

}  // namespace

FlyView::FlyView(Document* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), controller_(std::make_unique<FlyController>()) {
  panel_ = new gui::FlyPanel(this);
  panel_->setObjectName(QStringLiteral("flyPanel"));
  panel_->setMinimumWidth(300);
  panel_->setMaximumWidth(380);
  map_ = new gui::MapView(this);
  map_->setObjectName(QStringLiteral("flyMap"));
  auto* plots = new QSplitter(Qt::Vertical, this);
  voltage_ = new gui::TimeSeriesPlot(plots);
  voltage_->setObjectName(QStringLiteral("flyVoltagePlot"));
  voltage_->setTitle(tr("Battery voltage: observed, DM's band"));
  voltage_->setAxisLabels(tr("mission time (s)"), tr("terminal voltage (V)"));
  temps_ = new gui::TimeSeriesPlot(plots);
  temps_->setObjectName(QStringLiteral("flyTemperaturePlot"));
  temps_->setTitle(tr("Temperatures: observed, DM's bands"));
  temps_->setAxisLabels(tr("mission time (s)"), tr("temperature (°C)"));
  for (gui::TimeSeriesPlot* p : {voltage_, temps_}) p->setSideMargins(60, 20);
  plots->addWidget(voltage_);
  plots->addWidget(temps_);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(panel_);
  split->addWidget(map_);
  split->addWidget(plots);
  split->setStretchFactor(1, 1);
  split->setStretchFactor(2, 1);
  split->setSizes({300, 560, 540});
  // The tab must not widen the main window (its planning tabs need less): below this the splitter clips.
  setMinimumSize(400, 300);
  // The time bar spans the whole tab under the map and the plots: a 15-minute flight gets more than a pixel
  // per second of slider at the window's 1400 pixels, the panel's 300 would give a third of that.
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 4);
  layout->addWidget(split, 1);
  layout->addWidget(panel_->takeTimeBar());

  plot_timer_.setSingleShot(true);
  plot_timer_.setInterval(kPlotRefreshMs);
  connect(&plot_timer_, &QTimer::timeout, this, [this] { updatePlots(controller_->time()); });

  FlyController* c = controller_.get();
  connect(panel_, &gui::FlyPanel::flyRequested, this, &FlyView::fly);
  connect(panel_, &gui::FlyPanel::playToggled, c, &FlyController::togglePlay);
  connect(panel_, &gui::FlyPanel::stepRequested, c, &FlyController::step);
  connect(panel_, &gui::FlyPanel::speedChanged, c, &FlyController::setSpeed);
  connect(panel_, &gui::FlyPanel::seekRequested, c, &FlyController::seek);
  c->setSpeed(panel_->speed());
  connect(panel_, &gui::FlyPanel::cancelRequested, c, &FlyController::cancel);
  connect(c, &FlyController::flightStarted, this, [this] {
    panel_->setFlying(true);
    panel_->clearFlight(tr("Flying the mission with seed %1 (off the GUI thread)…").arg(controller_->seed()));
  });
  connect(c, &FlyController::flightFailed, this, [this](const QString& problem) {
    panel_->setFlying(false);
    panel_->clearFlight(tr("The loop cannot fly this mission: %1").arg(problem));
  });
  connect(c, &FlyController::flightCancelled, this, [this] {
    panel_->setFlying(false);
    if (!controller_->replay()) {
      panel_->clearFlight(tr("Flight cancelled. Press Fly to rehearse the mission."));
      return;
    }
    panel_->setSeed(controller_->seed());
    showFlight();  // the previous flight, as it was
  });
  connect(c, &FlyController::flightReady, this, [this] {
    panel_->setFlying(false);
    flown_ = requested_;
    showFlight();
  });
  connect(c, &FlyController::timeChanged, this, &FlyView::showTime);
  connect(c, &FlyController::playingChanged, panel_, &gui::FlyPanel::setPlaying);
  // Before the first flight the map shows the mission that Fly would rehearse.
  connect(doc_, &Document::changed, this, [this] {
    if (!controller_->replay()) showMission();
  });
  showMission();
}

void FlyView::showMission() {
  const Scenario& sc = doc_->scenario();
  gui::MapScene scene;
  scene.waypoints = sc.waypoints;
  scene.initial_route = sc.initial_route;
  scene.home = sc.home;
  // The route the truth vehicle sets off on: the initial route, drawn as the route flown now is.
  if (sc.initial_route.size() >= 2)
    scene.chosen_route.assign(sc.initial_route.begin() + 1, sc.initial_route.end());
  scene.chosen_label = tr("to be flown (press Fly)");
  map_->setScene(scene);  // the view fits itself to the mission until the user zooms or pans
}

FlyView::~FlyView() = default;

void FlyView::fly(std::uint64_t seed) {
  panel_->setSeed(seed);
  requested_ = doc_->scenario();
  controller_->start(requested_, seed);
}

bool FlyView::flyNow(std::uint64_t seed) {
  panel_->setSeed(seed);
  requested_ = doc_->scenario();
  return controller_->flyNow(requested_, seed);  // flightReady() makes it flown_
}

void FlyView::showFlight() {
  const Scenario& sc = flown_;
  base_ = gui::MapScene{};
  base_.waypoints = sc.waypoints;
  base_.initial_route = sc.initial_route;
  base_.home = sc.home;
  base_.flown_label = tr("flown (telemetry)");
  base_.candidate_label = tr("superseded routes");
  base_.chosen_label = tr("route flown now");
  const FlightReplay& r = *controller_->replay();
  const FlightResult& f = r.flight();
  std::vector<gui::TimelineEntry> events;
  for (const TimelineEvent& e : r.events()) events.push_back({e.t_s, e.text});
  // In words, with the time of a failure: "motor too hot at 12:40".
  const QString ending = f.home()
                             ? tr("home at %1").arg(gui::missionClock(f.duration_s))
                             : tr("%1 at %2").arg(outcomeText(f.outcome), gui::missionClock(f.duration_s));
  QString outcome = tr("Seed %1: %2, reward %3, %4 replanning(s)")
                        .arg(f.seed)
                        .arg(ending)
                        .arg(f.reward, 0, 'g', 4)
                        .arg(f.replans.size());
  if (f.detection_delay_s)
    outcome += tr(", fault detected %1 s after onset").arg(*f.detection_delay_s, 0, 'f', 1);
  panel_->setFlight(r.durationS(), events, outcome);
  plotted_t_s_ = -1.0;
  refreshNow();
}

void FlyView::showTime(double t_s) {
  if (!controller_->replay()) return;
  panel_->setTime(t_s);
  updateMap(t_s);
  if (!controller_->playing()) {
    updatePlots(t_s);
  } else if (!plot_timer_.isActive()) {
    plot_timer_.start();
  }
}

void FlyView::refreshNow() {
  if (!controller_->replay()) return;
  const double t = controller_->time();
  panel_->setTime(t);
  updateMap(t);
  updatePlots(t);
}

void FlyView::updateMap(double t_s) {
  const FlightReplay& r = *controller_->replay();
  const auto& telemetry = r.flight().telemetry;
  gui::MapScene scene = base_;
  const int last = r.sampleIndexAt(t_s);
  for (int i = 0; i <= last; ++i) {
    const TelemetrySample& z = telemetry[static_cast<std::size_t>(i)];
    scene.flown_track << QPointF(z.x_m, z.y_m);
  }
  if (last >= 0) {
    scene.vehicle = scene.flown_track.back();
    scene.vehicle_heading_deg = telemetry[static_cast<std::size_t>(last)].heading_deg;
  }
  const auto decided = r.replansBy(t_s);
  scene.chosen_route = r.activeRoute(t_s);
  for (std::size_t k = 0; k + 1 < decided.size(); ++k) scene.candidate_routes.push_back(decided[k].route);
  if (!decided.empty()) {
    const int at = r.sampleIndexAt(decided.back().t_s);
    if (at >= 0) {
      const TelemetrySample& z = telemetry[static_cast<std::size_t>(at)];
      scene.route_origin = QPointF(z.x_m, z.y_m);
    }
    for (const DetectionRecord& d : r.flight().detections)
      if (d.t_s <= t_s && !scene.fault_point) {
        const int i = r.sampleIndexAt(d.t_s);
        if (i >= 0)
          scene.fault_point =
              QPointF(telemetry[static_cast<std::size_t>(i)].x_m, telemetry[static_cast<std::size_t>(i)].y_m);
      }
  }
  for (const TimelineEvent& e : r.events())
    if (const auto* reached = std::get_if<WaypointReachedEvent>(&e.event); reached && e.t_s <= t_s)
      scene.visited.push_back(reached->id);
  map_->setScene(scene);
}

void FlyView::updatePlots(double t_s) {
  if (!controller_->replay() || t_s == plotted_t_s_) return;
  plotted_t_s_ = t_s;
  const FlightReplay& r = *controller_->replay();
  plotQuantities(voltage_, r, t_s,
                 {{BandQuantity::Voltage, &TelemetrySample::voltage_v, kVoltage, tr("voltage")}});
  plotQuantities(
      temps_, r, t_s,
      {{BandQuantity::Motor1Temp, &TelemetrySample::motor1_temp_c, kMotor1, tr("motor 1")},
       {BandQuantity::Motor2Temp, &TelemetrySample::motor2_temp_c, kMotor2, tr("motor 2")},
       {BandQuantity::BatteryTemp, &TelemetrySample::battery_temp_c, kBatteryTemp, tr("battery")}});
}

}  // namespace pdm::station
