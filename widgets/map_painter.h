// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Draws a MapScene through a MapTransform: metre grid with labels, scale bar, north arrow, runway at home,
// waypoints with id/reward/altitude labels, the initial route, the flown track, the fault point, candidate
// routes and the chosen route, each in its own style; with predicted tracks shown, the tracks in their
// routes' colours over the straight legs, which stay as faint guides; the points of no return; in the Fly
// mode the aircraft. Draws the
// track points it is given (the map view simplifies them first). Stateless apart from its options; GUI
// thread.
#include <QColor>
#include <QPainter>

#include "display_units.h"
#include "map_scene.h"
#include "map_transform.h"

namespace pdm::gui {

class MapPainter {
 public:
  struct Options {
    int selected_id = 0;  // 0: none
    DisplayUnits units;
    bool show_legend = true;
    bool show_tracks = true;  // the scene's predicted tracks (the points of no return are drawn either way)
    // The caller filled the background and drew map tiles: no fill, and a fainter grid over them.
    bool over_tiles = false;
  };

  static inline const QColor kBackground{247, 247, 242};
  static inline const QColor kGrid{222, 222, 214};
  static inline const QColor kInitialRoute{150, 150, 150};
  static inline const QColor kCandidateRoute{125, 125, 190};
  static inline const QColor kFlownTrack{55, 55, 55};
  static inline const QColor kFault{213, 40, 0};
  static inline const QColor kWaypoint{0, 114, 178};
  static inline const QColor kVisitedWaypoint{150, 150, 150};
  static inline const QColor kVehicle{230, 159, 0};
  static constexpr double kWaypointRadiusPx = 9.0;
  static constexpr double kTrackWidthPx = 2.4, kChosenTrackWidthPx = 3.4;
  static constexpr int kGuideAlpha = 105;  // the straight legs under the tracks
  static constexpr double kFailureCrossHalfPx = 4.0, kFailureCrossWidthPx = 2.0;
  // The colour of the crosses where a route's samples failed: darker than its track, on a white halo.
  [[nodiscard]] static QColor failureCrossColor(const QColor& route);

  void paint(QPainter& p, const MapScene& scene, const MapTransform& t, const Options& options) const;

 private:
  void drawGrid(QPainter& p, const MapTransform& t, const DisplayUnits& units, bool over_tiles) const;
  void drawRoute(QPainter& p, const QVector<QPointF>& world, const MapTransform& t, const QPen& pen,
                 bool arrows) const;
  void drawRunway(QPainter& p, const MapScene& scene, const MapTransform& t) const;
  void drawWaypoints(QPainter& p, const MapScene& scene, const MapTransform& t, const Options& o) const;
  void drawFault(QPainter& p, const MapScene& scene, const MapTransform& t) const;
  void drawVehicle(QPainter& p, const MapScene& scene, const MapTransform& t) const;
  void drawTracks(QPainter& p, const MapScene& scene, const MapTransform& t) const;
  void drawNoReturn(QPainter& p, const MapScene& scene, const MapTransform& t) const;
  void drawSampleFailures(QPainter& p, const MapScene& scene, const MapTransform& t) const;
  void drawScaleBar(QPainter& p, const MapTransform& t, const DisplayUnits& units) const;
  void drawNorthArrow(QPainter& p, const MapTransform& t) const;
  void drawLegend(QPainter& p, const MapScene& scene, const MapTransform& t, bool tracks) const;
};

}  // namespace pdm::gui
