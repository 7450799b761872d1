// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the map shows, as plain data copied from the document and the latest plan: waypoints, the initial
// route, the track flown up to the fault, the fault point, candidate routes and the chosen route (ids after
// the fault, flown from the fault point), and the predicted ground tracks of the selected routes with their
// points of no return. Local frame: x east, y north, metres from home.
#include <QColor>
#include <QPointF>
#include <QString>
#include <QVector>
#include <optional>
#include <vector>

#include "map_track.h"
#include "mission/scenario.h"
#include "sim/waypoint.h"

namespace pdm::gui {

struct MapScene {
  std::vector<Waypoint> waypoints;
  std::vector<int> initial_route;
  QVector<QPointF> flown_track;        // take-off to the fault (the predicted pre-fault flight)
  std::optional<QPointF> fault_point;  // where the fault is diagnosed; routes after it start here
  std::optional<QPointF> route_origin;  // where routes after the fault start instead (the Fly mode's replan)
  std::vector<std::vector<int>> candidate_routes;
  std::vector<int> chosen_route;
  QColor chosen_color = QColor(0, 158, 115);
  std::vector<int> visited;  // reached before the fault
  std::vector<MapTrack> tracks;  // predicted after the fault: the chosen route and each selected one
  std::optional<GeoHome> home;  // the anchor of the local frame; without it no lat/lon and no map tiles
  bool altitudes = true;  // the waypoints' labels give their altitude (false: a kinematic scenario's points)
  // The Fly mode's replay: the aircraft where the telemetry puts it, pointing along its heading (degrees
  // from north, clockwise); and the legend's names of the flown track, the candidates and the chosen route
  // when they mean something else there (empty: the planning names).
  std::optional<QPointF> vehicle;
  double vehicle_heading_deg = 0.0;
  QString flown_label, candidate_label, chosen_label;
  // The geofence and the rally points (docs/station.md, "Geofences and rally points"), and per route that
  // detours around a zone the detour points of each of its legs (the leg into route[i] flies detours[i]).
  std::optional<Geofence> geofence;
  std::vector<RallyPoint> rally_points;
  struct RouteDetours {
    std::vector<int> route;
    std::vector<std::vector<QPointF>> detours;
  };
  std::vector<RouteDetours> route_detours;
  // The chosen route's points of no return toward the rally points ("Field B reachable until 5:40").
  struct LandingNoReturn {
    QPointF point;
    QString label;
  };
  std::vector<LandingNoReturn> rally_no_return;

  [[nodiscard]] const Waypoint* find(int id) const {
    for (const Waypoint& w : waypoints)
      if (w.id == id) return &w;
    return nullptr;
  }
  [[nodiscard]] const RallyPoint* findRally(int id) const {
    for (const RallyPoint& r : rally_points)
      if (r.id == id) return &r;
    return nullptr;
  }
  // The polyline of a route after the fault: fault point (or home), then each waypoint (or the rally point
  // it ends at), through the detour points of a route that detours.
  [[nodiscard]] QVector<QPointF> routeAfterFault(const std::vector<int>& ids) const {
    QVector<QPointF> points;
    if (route_origin)
      points << *route_origin;
    else if (fault_point)
      points << *fault_point;
    else if (const Waypoint* home = find(1))
      points << QPointF(home->x_m, home->y_m);
    const RouteDetours* d = nullptr;
    for (const RouteDetours& r : route_detours)
      if (r.route == ids) d = &r;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (d && i < d->detours.size())
        for (const QPointF& via : d->detours[i]) points << via;
      if (const Waypoint* w = find(ids[i]))
        points << QPointF(w->x_m, w->y_m);
      else if (const RallyPoint* r = findRally(ids[i]))
        points << QPointF(r->x_m, r->y_m);
    }
    return points;
  }
};

}  // namespace pdm::gui
