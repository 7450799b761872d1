// SPDX-License-Identifier: GPL-3.0-or-later
#include "fence_scene.h"

#include <QCoreApplication>
#include <QStringList>
#include <cmath>

namespace pdm::station {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("FenceScene", text);
}

QString fieldName(const LandingNoReturn& f) {
  return f.name.empty() ? tr("rally point %1").arg(f.id) : QString::fromStdString(f.name);
}

}  // namespace

QString missionClock(double t_s) {
  const long s = std::lround(t_s);
  return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

void addFenceDetails(gui::MapScene& scene, const std::vector<std::vector<int>>& routes,
                     const std::vector<RoutePrediction>& predictions, int chosen) {
  for (std::size_t i = 0; i < routes.size() && i < predictions.size(); ++i) {
    const RoutePrediction& p = predictions[i];
    if (!p.detours.empty()) {
      gui::MapScene::RouteDetours d;
      d.route = routes[i];
      for (const std::vector<Waypoint>& leg : p.detours) {
        d.detours.emplace_back();
        for (const Waypoint& via : leg) d.detours.back().push_back(QPointF(via.x_m, via.y_m));
      }
      scene.route_detours.push_back(std::move(d));
    }
    if (static_cast<int>(i) != chosen) continue;
    for (const LandingNoReturn& f : p.rally_no_return)
      if (f.point.kind == PointOfNoReturn::Kind::At)
        scene.rally_no_return.push_back({QPointF(f.point.x_m, f.point.y_m),
                                         tr("%1 until %2").arg(fieldName(f), missionClock(f.point.t_s))});
  }
}

QString rallyNoReturnNote(const RoutePrediction& p) {
  QStringList fields;
  for (const LandingNoReturn& f : p.rally_no_return) {
    switch (f.point.kind) {
      case PointOfNoReturn::Kind::At:
        fields << tr("%1 reachable until %2").arg(fieldName(f), missionClock(f.point.t_s));
        break;
      case PointOfNoReturn::Kind::Always:
        fields << tr("%1 reachable all along").arg(fieldName(f));
        break;
      case PointOfNoReturn::Kind::Never:
        break;
    }
  }
  if (fields.isEmpty()) return {};
  const QString home = p.no_return.kind == PointOfNoReturn::Kind::Never ? tr("no return home, but ")
                       : p.no_return.kind == PointOfNoReturn::Kind::At
                           ? tr("home until %1; ").arg(missionClock(p.no_return.t_s))
                           : QString();
  return home + fields.join(QStringLiteral(", "));
}

}  // namespace pdm::station
