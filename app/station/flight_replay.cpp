// SPDX-License-Identifier: GPL-3.0-or-later
#include "flight_replay.h"

#include <QObject>
#include <QStringList>
#include <algorithm>

#include "failure_text.h"

namespace pdm::station {
namespace {

constexpr double kTimeEps = 1e-9;

QString routeText(const std::vector<int>& route) {
  QStringList ids;
  for (const int id : route) ids << QString::number(id);
  return ids.join(QStringLiteral(" → "));
}

QString seconds(double t_s) {
  return QString::number(t_s, 'f', t_s < 100.0 ? 1 : 0) + QStringLiteral(" s");
}

QString fixed(double v, int digits) {
  return QString::number(v, 'f', digits);
}

// One overload per event type: what the timeline says of it.
QString eventText(const FaultOnsetEvent& e) {
  return QObject::tr("truth: motor %1 fault, efficiency %2").arg(e.motor).arg(fixed(e.efficiency, 2));
}

QString eventText(const DetectionEvent& e) {
  return QObject::tr("DX: fault detected on motor %1, efficiency ≈ %2%3")
      .arg(e.motor)
      .arg(fixed(e.efficiency_estimate, 2))
      .arg(e.false_alarm ? QObject::tr(" (false alarm)") : QString());
}

QString eventText(const DeviationEvent& e) {
  return QObject::tr("DM: %1 left its band (%2)").arg(QString::fromStdString(e.quantity), fixed(e.value, 3));
}

QString eventText(const ReplanEvent& e) {
  return QObject::tr("DM: replan (%1): %2, predicted reward %3")
      .arg(QLatin1String(replanReasonName(e.reason)), routeText(e.route), fixed(e.predicted_reward, 1));
}

QString eventText(const RouteCommandedEvent& e) {
  return QObject::tr("route commanded: %1").arg(routeText(e.route));
}

QString eventText(const WaypointReachedEvent& e) {
  return QObject::tr("waypoint %1 reached").arg(e.id);
}

QString eventText(const LandedEvent&) {
  return QObject::tr("landed at home");
}

QString eventText(const FailureEvent& e) {
  return QObject::tr("failure: %1").arg(gui::failureReasonText(e.reason));
}

}  // namespace

TimelineEvent timelineEvent(const FlightEvent& event) {
  const double t_s = eventTime(event);
  const QString text = std::visit([](const auto& e) { return eventText(e); }, event);
  return {event, t_s, seconds(t_s) + QStringLiteral("  ") + text};
}

FlightReplay::FlightReplay(std::shared_ptr<const FlightResult> flight, std::vector<int> initial_route)
    : flight_(std::move(flight)), initial_route_(std::move(initial_route)) {
  for (const FlightEvent& e : flight_->events) events_.push_back(timelineEvent(e));
  std::stable_sort(events_.begin(), events_.end(),
                   [](const TimelineEvent& a, const TimelineEvent& b) { return a.t_s < b.t_s; });
}

double FlightReplay::durationS() const {
  double d = flight_->duration_s;
  if (!flight_->telemetry.empty()) d = std::max(d, flight_->telemetry.back().t_s);
  return d;
}

double FlightReplay::sampleIntervalS() const {
  const auto& t = flight_->telemetry;
  return t.size() >= 2 ? t[1].t_s - t[0].t_s : 1.0;
}

int FlightReplay::sampleIndexAt(double t_s) const {
  const auto& t = flight_->telemetry;
  const auto it = std::upper_bound(t.begin(), t.end(), t_s + kTimeEps,
                                   [](double v, const TelemetrySample& s) { return v < s.t_s; });
  return static_cast<int>(it - t.begin()) - 1;
}

double FlightReplay::nextSampleTime(double t_s) const {
  const auto& t = flight_->telemetry;
  const int i = sampleIndexAt(t_s);
  if (i + 1 < static_cast<int>(t.size())) return t[static_cast<std::size_t>(i + 1)].t_s;
  return std::max(t_s, durationS());
}

std::vector<ReplanRecord> FlightReplay::replansBy(double t_s) const {
  std::vector<ReplanRecord> out;
  for (const ReplanRecord& r : flight_->replans)
    if (r.t_s <= t_s + kTimeEps) out.push_back(r);
  return out;
}

std::vector<int> FlightReplay::activeRoute(double t_s) const {
  const auto decided = replansBy(t_s);
  return decided.empty() ? initial_route_ : decided.back().route;
}

int FlightReplay::bandIndexAt(double t_s) const {
  int found = -1;
  const auto& bands = flight_->bands;
  for (std::size_t i = 0; i < bands.size(); ++i)
    if (bands[i].t_s <= t_s + kTimeEps || i == 0) found = static_cast<int>(i);  // take-off's covers t = 0
  return found;
}

int FlightReplay::eventCountBy(double t_s) const {
  return static_cast<int>(std::count_if(events_.begin(), events_.end(),
                                        [t_s](const TimelineEvent& e) { return e.t_s <= t_s + kTimeEps; }));
}

}  // namespace pdm::station
