// SPDX-License-Identifier: GPL-3.0-or-later
#include "map_view.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

#include "fence_painter.h"
#include "polyline_simplifier.h"

namespace pdm::gui {
namespace {

constexpr double kDragThresholdPx = 4.0;
constexpr double kWheelStep = 1.2;
constexpr int kHomeId = 1;  // home is the origin of the local frame: never moved or removed here
// Track simplification: a third of a pixel at the zoom it was made for, redone once the zoom has changed by
// half, so a dropped sample is never more than half a pixel off the drawn line.
constexpr double kTrackTolerancePx = 1.0 / 3.0;
constexpr double kTrackRezoomFactor = 1.5;
constexpr double kFenceHandlePx = 7.0;  // how close a press must be to a fence handle

}  // namespace

MapView::MapView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(
      tr("Drag a waypoint to move it, double-click to add one, Delete to remove the selected one;\n"
         "drag the ground to pan, wheel to zoom"));
  connect(&fence_, &FenceEditor::changed, this, qOverload<>(&QWidget::update));
}

void MapView::setScene(const MapScene& scene) {
  scene_ = scene;
  simplified_tracks_.clear();
  simplified_scale_ = 0.0;
  frame_.reset();
  if (scene_.home) frame_.emplace(*scene_.home);
  std::vector<int> ids;
  for (const Waypoint& w : scene_.waypoints) ids.push_back(w.id);
  fence_.setFence(scene_.geofence, scene_.rally_points, ids);
  if (selected_id_ != 0 && !scene_.find(selected_id_)) selected_id_ = 0;
  if (!fitted_ && !scene_.waypoints.empty()) {
    fitToMission();
  } else if (fitted_ && !user_view_ && !scene_.waypoints.empty()) {
    // A track that arrived after the fit (the prediction runs in the background) may reach far beyond the
    // waypoints: a 280 m turn around a 200 m mission.
    transform_.setSize(size());
    if (!transform_.visibleWorld().contains(missionBounds())) fitToMission();
  }
  update();
}

void MapView::setTracksVisible(bool visible) {
  if (visible == show_tracks_) return;
  show_tracks_ = visible;
  update();
}

QVector<QPointF> MapView::drawnTrack(std::size_t index) const {
  const MapScene shown = sceneToPaint();
  return index < shown.tracks.size() ? shown.tracks[index].points : QVector<QPointF>{};
}

MapScene MapView::sceneToPaint() const {
  const double scale = transform_.scale();
  const bool stale = simplified_tracks_.size() != scene_.tracks.size() || simplified_scale_ <= 0.0 ||
                     scale > simplified_scale_ * kTrackRezoomFactor ||
                     scale < simplified_scale_ / kTrackRezoomFactor;
  if (stale) {
    simplified_tracks_.clear();
    for (const MapTrack& track : scene_.tracks)
      simplified_tracks_.push_back(simplifyPolyline(track.points, kTrackTolerancePx / scale));
    simplified_scale_ = scale;
  }
  MapScene shown = scene_;
  for (std::size_t i = 0; i < shown.tracks.size(); ++i) shown.tracks[i].points = simplified_tracks_[i];
  return shown;
}

QRectF MapView::missionBounds() const {
  QRectF box;
  auto add = [&box](QPointF p) {
    box = box.isNull() ? QRectF(p, QSizeF(1e-6, 1e-6)) : box.united(QRectF(p, QSizeF(1e-6, 1e-6)));
  };
  for (const Waypoint& w : scene_.waypoints) add({w.x_m, w.y_m});
  for (const QPointF& p : scene_.flown_track) add(p);
  if (show_tracks_)
    for (const MapTrack& track : scene_.tracks)
      for (const QPointF& p : track.points) add(p);
  return box;
}

void MapView::setUnits(const DisplayUnits& units) {
  units_ = units;
  update();
}

void MapView::setTileDirectory(const QString& directory) {
  tiles_.setDirectory(directory);
  update();
}

void MapView::setViewport(QPointF centre_m, double pixels_per_m) {
  transform_.setSize(size());
  transform_.setCentre(centre_m);
  transform_.setScale(pixels_per_m);
  fitted_ = true;
  user_view_ = true;
  update();
}

void MapView::setSelectedWaypoint(int id) {
  if (id == selected_id_) return;
  selected_id_ = scene_.find(id) ? id : 0;
  update();
}

void MapView::fitToMission() {
  QRectF box = missionBounds();
  if (box.isNull()) box = QRectF(-1000, -1000, 2000, 2000);
  transform_.setSize(size());
  // Extra room at the top for the labels written right of and above each waypoint.
  transform_.fit(box, 60.0);
  fitted_ = true;
  user_view_ = false;
  update();
}

void MapView::zoomIn() {
  transform_.zoomAt(QPointF(width() / 2.0, height() / 2.0), kWheelStep);
  user_view_ = true;
  update();
}

void MapView::zoomOut() {
  transform_.zoomAt(QPointF(width() / 2.0, height() / 2.0), 1.0 / kWheelStep);
  user_view_ = true;
  update();
}

std::optional<GeodeticPoint> MapView::geodeticAt(QPointF pos) const {
  if (!frame_) return std::nullopt;
  const QPointF world = transform_.toWorld(pos);
  return frame_->toGeodetic(world.x(), world.y(), 0.0);
}

int MapView::waypointAt(QPointF pos) const {
  int best = 0;
  double best_d = MapPainter::kWaypointRadiusPx + 3.0;
  for (const Waypoint& w : scene_.waypoints) {
    const QPointF d = transform_.toScreen({w.x_m, w.y_m}) - pos;
    const double dist = std::hypot(d.x(), d.y());
    if (dist <= best_d) {
      best_d = dist;
      best = w.id;
    }
  }
  return best;
}

void MapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  MapPainter::Options options;
  options.selected_id = selected_id_;
  options.units = units_;
  options.show_tracks = show_tracks_;
  if (frame_ && tiles_.hasTiles()) {
    p.fillRect(rect(), MapPainter::kBackground);  // where tiles are missing
    tiles_.paint(p, transform_, *frame_);
    options.over_tiles = true;
  }
  MapScene preview = sceneToPaint();
  if (gesture_ == Gesture::DraggingWaypoint) {
    // Preview the move without touching the owner's data: the scene is redrawn with the waypoint here.
    for (Waypoint& w : preview.waypoints)
      if (w.id == drag_id_) {
        w.x_m = drag_world_.x();
        w.y_m = drag_world_.y();
      }
  }
  if (fence_.active()) {
    // A fence gesture in progress is drawn as it would leave the fence.
    if (preview.geofence || !fence_.previewFence().empty()) preview.geofence = fence_.previewFence();
    preview.rally_points = fence_.previewRally();
  }
  painter_.paint(p, preview, transform_, options);
  FencePainter::drawEditing(p, fence_, transform_);
}

void MapView::resizeEvent(QResizeEvent*) {
  transform_.setSize(size());
  // Until the user zooms or pans, the view follows the window's size.
  if (!user_view_ && !scene_.waypoints.empty()) {
    fitToMission();
    user_view_ = false;
  }
}

void MapView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  setFocus(Qt::MouseFocusReason);
  press_pos_ = last_pos_ = event->position();
  if (fence_.press(transform_.toWorld(press_pos_), kFenceHandlePx / transform_.scale())) {
    gesture_ = Gesture::Fence;
    return;
  }
  drag_id_ = waypointAt(press_pos_);
  selectWaypoint(drag_id_);
  gesture_ = Gesture::Pressed;
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  const QPointF world = transform_.toWorld(pos);
  emit cursorMoved(world.x(), world.y());
  if (const auto geo = geodeticAt(pos)) emit cursorGeodeticMoved(geo->lat_deg, geo->lon_deg);
  if (gesture_ == Gesture::Fence) {
    fence_.move(world);
    return;
  }
  if (gesture_ == Gesture::Pressed) {
    const QPointF d = pos - press_pos_;
    if (std::hypot(d.x(), d.y()) < kDragThresholdPx) return;
    gesture_ = (drag_id_ != 0 && drag_id_ != kHomeId) ? Gesture::DraggingWaypoint : Gesture::Panning;
    if (gesture_ == Gesture::DraggingWaypoint) setCursor(Qt::ClosedHandCursor);
  }
  if (gesture_ == Gesture::DraggingWaypoint) {
    drag_world_ = world;
    update();
  } else if (gesture_ == Gesture::Panning) {
    transform_.panBy(pos - last_pos_);
    user_view_ = true;
    update();
  }
  last_pos_ = pos;
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mouseReleaseEvent(event);
  const Gesture finished = gesture_;
  const int id = drag_id_;
  const QPointF world = transform_.toWorld(event->position());
  cancelGesture();
  if (finished == Gesture::Fence) {
    fence_.release(world);
    return;
  }
  if (finished == Gesture::DraggingWaypoint) emit waypointMoved(id, world.x(), world.y());
}

void MapView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  cancelGesture();
  if (fence_.active()) {
    fence_.doubleClick(transform_.toWorld(event->position()));
    return;  // with the fence tool a double-click never adds a waypoint
  }
  const int id = waypointAt(event->position());
  if (id != 0) {
    emit waypointActivated(id);
    return;
  }
  const QPointF world = transform_.toWorld(event->position());
  emit waypointAddRequested(world.x(), world.y());
}

void MapView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) return;
  transform_.zoomAt(event->position(), std::pow(kWheelStep, steps));
  user_view_ = true;
  update();
  event->accept();
}

void MapView::keyPressEvent(QKeyEvent* event) {
  if (fence_.key(event->key())) return;
  switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      if (selected_id_ != 0 && selected_id_ != kHomeId) emit waypointRemoveRequested(selected_id_);
      return;
    case Qt::Key_Escape:
      cancelGesture();
      selectWaypoint(0);
      return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      zoomIn();
      return;
    case Qt::Key_Minus:
      zoomOut();
      return;
    default:
      QWidget::keyPressEvent(event);
  }
}

void MapView::contextMenuEvent(QContextMenuEvent* event) {
  cancelGesture();
  const int id = waypointAt(event->pos());
  const QPointF world = transform_.toWorld(event->pos());
  QMenu menu(this);
  if (id != 0) {
    selectWaypoint(id);
    menu.addAction(tr("Show waypoint %1 in the table").arg(id), this,
                   [this, id] { emit waypointActivated(id); });
    QAction* remove = menu.addAction(tr("Remove waypoint %1").arg(id), this,
                                     [this, id] { emit waypointRemoveRequested(id); });
    remove->setEnabled(id != kHomeId);
    if (id == kHomeId) remove->setToolTip(tr("Home is the origin of the local frame"));
  } else {
    menu.addAction(
        tr("Add waypoint here (%1, %2)").arg(units_.formatLength(world.x()), units_.formatLength(world.y())),
        this, [this, world] { emit waypointAddRequested(world.x(), world.y()); });
  }
  menu.addSeparator();
  menu.addAction(tr("Fit to mission"), this, &MapView::fitToMission);
  menu.addAction(tr("Zoom in"), this, &MapView::zoomIn);
  menu.addAction(tr("Zoom out"), this, &MapView::zoomOut);
  menu.exec(event->globalPos());
}

void MapView::selectWaypoint(int id) {
  if (id == selected_id_) return;
  selected_id_ = id;
  update();
  emit waypointSelected(id);
}

void MapView::cancelGesture() {
  if (gesture_ == Gesture::DraggingWaypoint) update();
  gesture_ = Gesture::None;
  drag_id_ = 0;
  unsetCursor();
}

}  // namespace pdm::gui
