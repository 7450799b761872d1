// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The mission map in the local frame (x east, y north): shows a MapScene and turns mouse and keyboard
// gestures into intents — dragging a waypoint emits waypointMoved(id, x, y), double-click on empty ground
// waypointAddRequested(x, y), Delete waypointRemoveRequested(id). It never changes the scenario: the owner
// answers an intent by calling setScene() again. Wheel zooms about the cursor, dragging the ground pans.
// Under the mission: the metric grid, over offline map tiles when a tile folder is set (TileLayer).
// Predicted tracks are drawn simplified (Douglas-Peucker) to a third of a pixel at the current zoom, kept
// until the zoom changes by half, so that repainting while dragging costs the simplified points only.
// Until the user zooms or pans, a scene that outgrows the view (a track arriving) refits it. GUI thread only.
#include <QWidget>
#include <optional>
#include <vector>

#include "display_units.h"
#include "fence_editor.h"
#include "io/geodesy.h"
#include "map_painter.h"
#include "map_scene.h"
#include "map_transform.h"
#include "tile_layer.h"

namespace pdm::gui {

class MapView : public QWidget {
  Q_OBJECT

 public:
  explicit MapView(QWidget* parent = nullptr);

  void setScene(const MapScene& scene);
  [[nodiscard]] const MapScene& scene() const { return scene_; }
  void setUnits(const DisplayUnits& units);
  [[nodiscard]] int selectedWaypoint() const { return selected_id_; }
  [[nodiscard]] const MapTransform& transform() const { return transform_; }
  // The offline map background: a slippy-tile folder ({z}/{x}/{y}.png) drawn under the mission, placed
  // through the scene's home; "" for the plain metric grid.
  void setTileDirectory(const QString& directory);
  [[nodiscard]] const TileLayer& tileLayer() const { return tiles_; }
  // The View menu's toggle: the scene's predicted tracks over the straight legs, or the straight legs only.
  void setTracksVisible(bool visible);
  [[nodiscard]] bool tracksVisible() const { return show_tracks_; }
  // The polyline drawn for scene().tracks[index] at the current zoom (world metres), for tests.
  [[nodiscard]] QVector<QPointF> drawnTrack(std::size_t index) const;
  // Shows the world around `centre_m` at `pixels_per_m` (as if the user had zoomed and panned there).
  void setViewport(QPointF centre_m, double pixels_per_m);
  // Widget pixel of a world point (for tests and tooltips).
  [[nodiscard]] QPointF toScreen(double x_m, double y_m) const { return transform_.toScreen({x_m, y_m}); }
  // WGS84 position of a widget pixel (through the scene's home), nullopt when the scene has no home.
  [[nodiscard]] std::optional<GeodeticPoint> geodeticAt(QPointF pos) const;
  // Id of the waypoint drawn at `pos`, 0 when none.
  [[nodiscard]] int waypointAt(QPointF pos) const;
  [[nodiscard]] QSize sizeHint() const override { return {900, 700}; }
  // The fence tool (widgets/fence_editor.h): with a tool chosen it takes the gestures it can use first;
  // the scene's geofence and rally points are handed to it on every setScene().
  [[nodiscard]] FenceEditor* fenceEditor() { return &fence_; }

 public slots:
  void setSelectedWaypoint(int id);
  void fitToMission();
  void zoomIn();
  void zoomOut();

 signals:
  void waypointSelected(int id);
  void waypointMoved(int id, double x_m, double y_m);
  void waypointAddRequested(double x_m, double y_m);
  void waypointRemoveRequested(int id);
  void waypointActivated(int id);  // double-clicked: show its details
  void cursorMoved(double x_m, double y_m);
  // After cursorMoved, when the scene has a home: the same point in WGS84 degrees.
  void cursorGeodeticMoved(double lat_deg, double lon_deg);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  enum class Gesture { None, Pressed, DraggingWaypoint, Panning, Fence };
  void selectWaypoint(int id);
  void cancelGesture();
  [[nodiscard]] QRectF missionBounds() const;
  // The scene with its tracks simplified for the current zoom (shares the point data: cheap to copy).
  [[nodiscard]] MapScene sceneToPaint() const;

  MapScene scene_;
  FenceEditor fence_;
  std::optional<LocalFrame> frame_;  // from scene_.home
  MapTransform transform_;
  MapPainter painter_;
  TileLayer tiles_;
  DisplayUnits units_;
  int selected_id_ = 0;
  bool show_tracks_ = true;
  // scene_.tracks simplified at simplified_scale_ (pixels per metre); refreshed when the zoom moves away.
  mutable std::vector<QVector<QPointF>> simplified_tracks_;
  mutable double simplified_scale_ = 0.0;
  bool fitted_ = false;     // fitted once to a non-empty scene
  bool user_view_ = false;  // the user zoomed or panned since the last fit

  Gesture gesture_ = Gesture::None;
  int drag_id_ = 0;
  QPointF press_pos_;
  QPointF last_pos_;
  QPointF drag_world_;
};

}  // namespace pdm::gui
