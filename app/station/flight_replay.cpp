// SPDX-License-Identifier: GPL-3.0-or-later
#include "flight_replay.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QObject>
#include <QStringList>
#include <algorithm>

#include "failure_text.h"

namespace pdm::station {
namespace {

constexpr double kTimeEps = 1e-9;

QString routeText(const QJsonArray& route) {
  QStringList ids;
  for (const QJsonValue& v : route) ids << QString::number(v.toInt());
  return ids.join(QStringLiteral(" → "));
}

QString seconds(double t_s) {
  return QString::number(t_s, 'f', t_s < 100.0 ? 1 : 0) + QStringLiteral(" s");
}

}  // namespace

FlightEvent flightEventFromLog(const std::string& line) {
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(line)).object();
  FlightEvent e;
  if (!o.contains(QStringLiteral("type")) || !o.contains(QStringLiteral("t_s"))) return e;
  e.type = o.value(QStringLiteral("type")).toString();
  e.t_s = o.value(QStringLiteral("t_s")).toDouble();
  const auto num = [&o](const char* key, int digits) {
    return QString::number(o.value(QLatin1String(key)).toDouble(), 'f', digits);
  };
  if (e.type == QLatin1String("fault_onset")) {
    e.text = QObject::tr("truth: motor %1 fault, efficiency %2")
                 .arg(o.value("motor").toInt())
                 .arg(num("efficiency", 2));
  } else if (e.type == QLatin1String("detection")) {
    e.text = QObject::tr("DX: fault detected on motor %1, efficiency ≈ %2%3")
                 .arg(o.value("motor").toInt())
                 .arg(num("efficiency_estimate", 2))
                 .arg(o.value("false_alarm").toBool() ? QObject::tr(" (false alarm)") : QString());
  } else if (e.type == QLatin1String("deviation")) {
    e.text = QObject::tr("DM: %1 left its band (%2)").arg(o.value("quantity").toString(), num("value", 3));
  } else if (e.type == QLatin1String("replan")) {
    e.text = QObject::tr("DM: replan (%1): %2, predicted reward %3")
                 .arg(o.value("reason").toString(), routeText(o.value("route").toArray()),
                      num("predicted_reward", 1));
  } else if (e.type == QLatin1String("route_commanded")) {
    e.text = QObject::tr("route commanded: %1").arg(routeText(o.value("route").toArray()));
  } else if (e.type == QLatin1String("waypoint_reached")) {
    e.id = o.value("id").toInt();
    e.text = QObject::tr("waypoint %1 reached").arg(e.id);
  } else if (e.type == QLatin1String("landed")) {
    e.text = QObject::tr("landed at home");
  } else if (e.type == QLatin1String("failure")) {
    e.text = QObject::tr("failure: %1").arg(gui::failureReasonText(o.value("reason").toString()));
  } else {
    e.text = e.type;
  }
  e.text = seconds(e.t_s) + QStringLiteral("  ") + e.text;
  return e;
}

FlightReplay::FlightReplay(std::shared_ptr<const FlightResult> flight, std::vector<int> initial_route)
    : flight_(std::move(flight)), initial_route_(std::move(initial_route)) {
  for (const std::string& line : flight_->log)
    if (FlightEvent e = flightEventFromLog(line); !e.type.isEmpty()) events_.push_back(std::move(e));
  std::stable_sort(events_.begin(), events_.end(),
                   [](const FlightEvent& a, const FlightEvent& b) { return a.t_s < b.t_s; });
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
                                        [t_s](const FlightEvent& e) { return e.t_s <= t_s + kTimeEps; }));
}

}  // namespace pdm::station
