// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Draws the geofence and the rally points of a MapScene (docs/station.md, "Geofences and rally points"):
// exclusion zones shaded red and hatched with their margin as a lighter band, the ground outside an
// inclusion zone greyed with its boundary in green, rally points as flags (the one the chosen route lands
// at marked so), the chosen route's points of no return toward them, and over everything the fence tool's
// handles: the selected zone's vertices, a circle's centre and radius handles, the polygon being drawn.
// Stateless; GUI thread.
#include <QPainter>

#include "fence_editor.h"
#include "map_scene.h"
#include "map_transform.h"

namespace pdm::gui {

class FencePainter {
 public:
  static inline const QColor kExclusion{213, 40, 0};
  static inline const QColor kInclusion{0, 140, 70};
  static inline const QColor kRally{204, 121, 167};

  // Under the routes.
  static void drawZones(QPainter& p, const MapScene& scene, const MapTransform& t);
  // Over the waypoints.
  static void drawRallyPoints(QPainter& p, const MapScene& scene, const MapTransform& t);
  // The tool's handles and sketch, over everything.
  static void drawEditing(QPainter& p, const FenceEditor& editor, const MapTransform& t);
};

}  // namespace pdm::gui
