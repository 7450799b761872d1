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
  // The Fly mode's replay: the aircraft where the telemetry puts it, pointing along its heading (degrees
  // from north, clockwise); and the legend's names of the flown track, the candidates and the chosen route
  // when they mean something else there (empty: the planning names).
  std::optional<QPointF> vehicle;
  double vehicle_heading_deg = 0.0;
  QString flown_label, candidate_label, chosen_label;

  [[nodiscard]] const Waypoint* find(int id) const {
    for (const Waypoint& w : waypoints)
      if (w.id == id) return &w;
    return nullptr;
  }
  // The polyline of a route after the fault: fault point (or home), then each waypoint.
  [[nodiscard]] QVector<QPointF> routeAfterFault(const std::vector<int>& ids) const {
    QVector<QPointF> points;
    if (route_origin)
      points << *route_origin;
    else if (fault_point)
      points << *fault_point;
    else if (const Waypoint* home = find(1))
      points << QPointF(home->x_m, home->y_m);
    for (int id : ids)
      if (const Waypoint* w = find(id)) points << QPointF(w->x_m, w->y_m);
    return points;
  }
};

}  // namespace pdm::gui
