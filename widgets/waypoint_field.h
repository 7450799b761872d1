// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The editable fields of a waypoint, shared by the table (which asks for an edit) and the undo command
// (which applies it). Values are SI (m, m/s, degrees for bank as in the file); the name is text.
// Pure functions over pdm::Waypoint.
#include <QString>
#include <QVariant>

#include "sim/waypoint.h"

namespace pdm::gui {

enum class WaypointField { Id = 0, Name, X, Y, Z, Airspeed, Bank, Reward };
inline constexpr int kWaypointFieldCount = 8;

[[nodiscard]] inline QVariant waypointFieldValue(const Waypoint& w, WaypointField f) {
  switch (f) {
    case WaypointField::Id:
      return w.id;
    case WaypointField::Name:
      return QString::fromStdString(w.name);
    case WaypointField::X:
      return w.x_m;
    case WaypointField::Y:
      return w.y_m;
    case WaypointField::Z:
      return w.z_m;
    case WaypointField::Airspeed:
      return w.airspeed_mps;
    case WaypointField::Bank:
      return w.bank_deg;
    case WaypointField::Reward:
      return w.reward;
  }
  return {};
}

// Sets the field; the id is never changed this way (routes and faults refer to it).
inline void setWaypointField(Waypoint& w, WaypointField f, const QVariant& v) {
  switch (f) {
    case WaypointField::Id:
      break;
    case WaypointField::Name:
      w.name = v.toString().toStdString();
      break;
    case WaypointField::X:
      w.x_m = v.toDouble();
      break;
    case WaypointField::Y:
      w.y_m = v.toDouble();
      break;
    case WaypointField::Z:
      w.z_m = v.toDouble();
      break;
    case WaypointField::Airspeed:
      w.airspeed_mps = v.toDouble();
      break;
    case WaypointField::Bank:
      w.bank_deg = v.toDouble();
      break;
    case WaypointField::Reward:
      w.reward = v.toDouble();
      break;
  }
}

[[nodiscard]] inline QString waypointFieldName(WaypointField f) {
  switch (f) {
    case WaypointField::Id:
      return QStringLiteral("id");
    case WaypointField::Name:
      return QStringLiteral("name");
    case WaypointField::X:
      return QStringLiteral("x");
    case WaypointField::Y:
      return QStringLiteral("y");
    case WaypointField::Z:
      return QStringLiteral("altitude");
    case WaypointField::Airspeed:
      return QStringLiteral("airspeed");
    case WaypointField::Bank:
      return QStringLiteral("bank");
    case WaypointField::Reward:
      return QStringLiteral("reward");
  }
  return {};
}

}  // namespace pdm::gui
