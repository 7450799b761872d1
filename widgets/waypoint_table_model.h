// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The waypoints as an editable table (id, name, x, y, z, airspeed, bank, reward) in display units. It shows
// a copy given by setWaypoints() and never changes it itself: a valid edit is converted to SI and emitted
// as editRequested(id, field, value) for the owner to turn into an undo command; an invalid one emits
// editRejected(message) naming the field and the rule (the loader's, io/waypoint_limits.h). A value inside
// the limits that the vehicle cannot fly as planned (io/waypoint_limits.h's plausibility warnings: a turn
// that stalls, a height the pack cannot climb to) is accepted, shown on a warning colour with the reason as
// its tool tip, and an edit that leads to one also emits editWarned(message). GUI thread only.
#include <QAbstractTableModel>
#include <QColor>
#include <QStringList>
#include <optional>
#include <vector>

#include "core_metatypes.h"
#include "display_units.h"
#include "io/waypoint_limits.h"
#include "model/vehicle_params.h"
#include "sim/waypoint.h"
#include "waypoint_field.h"

namespace pdm::gui {

class WaypointTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  explicit WaypointTableModel(QObject* parent = nullptr);

  void setWaypoints(const std::vector<Waypoint>& waypoints);
  [[nodiscard]] const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  // The vehicle sets the airspeed limits: above the level-flight stall speed at the waypoint's altitude
  // (AMSL = home + z) and below twice the cruise speed, as the scenario loader checks.
  void setVehicle(const VehicleParams& vehicle, double home_alt_amsl_m);
  void setUnits(const DisplayUnits& units);
  [[nodiscard]] int rowOf(int id) const;  // -1 when absent
  [[nodiscard]] int idAt(int row) const;

  // The rule an SI value breaks for this waypoint, or nullopt when it is acceptable.
  [[nodiscard]] std::optional<QString> validate(const Waypoint& w, WaypointField field,
                                                const QVariant& si) const;
  // The plausibility warnings of a row (empty without a vehicle), and of a field of it.
  [[nodiscard]] QStringList warnings(int row) const;
  [[nodiscard]] QStringList warnings(int row, WaypointField field) const;
  static inline const QColor kWarningBackground{255, 214, 130};

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  // Emits editRequested or editRejected; the table itself changes only through setWaypoints().
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

 signals:
  void editRequested(int id, pdm::gui::WaypointField field, const QVariant& si_value);
  void editRejected(const QString& message);
  // An edit was requested whose value the vehicle cannot fly as planned (it is not refused).
  void editWarned(const QString& message);

 private:
  [[nodiscard]] double toDisplay(WaypointField f, double si) const;
  [[nodiscard]] double fromDisplay(WaypointField f, double shown) const;
  [[nodiscard]] std::vector<WaypointWarning> warningsOf(const Waypoint& w) const;
  void updateWarnings();

  std::vector<Waypoint> waypoints_;
  std::optional<VehicleParams> vehicle_;
  double home_alt_amsl_m_ = 0.0;
  DisplayUnits units_;
  std::vector<std::vector<WaypointWarning>> warnings_;  // per row, for waypoints_
};

}  // namespace pdm::gui
