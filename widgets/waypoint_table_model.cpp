// SPDX-License-Identifier: GPL-3.0-or-later
#include "waypoint_table_model.h"

#include <QFont>
#include <QLocale>
#include <cmath>
#include <functional>

#include "io/waypoint_limits.h"

namespace pdm::gui {
namespace {

// A range of io/waypoint_limits.h as the messages write it: "[-500 m, 20000 m]", "(0, 60]", ">= 0".
QString rangeText(const ValueRange& r, const std::function<QString(double)>& number = {}) {
  if (!number) return QString::fromStdString(r.text());
  return QString::fromStdString(r.text([&](double v) { return number(v).toStdString(); }));
}

WaypointField fieldOf(int column) {
  return static_cast<WaypointField>(column);
}

bool isNumeric(WaypointField f) {
  return f != WaypointField::Name && f != WaypointField::Id;
}

// Accepts the user's locale and the C locale ("1,5" and "1.5" in a German locale).
std::optional<double> parseNumber(const QVariant& value) {
  if (value.typeId() == QMetaType::Double || value.typeId() == QMetaType::Int ||
      value.typeId() == QMetaType::LongLong || value.typeId() == QMetaType::Float)
    return value.toDouble();
  const QString text = value.toString().trimmed();
  bool ok = false;
  double v = QLocale().toDouble(text, &ok);
  if (!ok) v = QLocale::c().toDouble(text, &ok);
  if (!ok) return std::nullopt;
  return v;
}

}  // namespace

WaypointTableModel::WaypointTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void WaypointTableModel::setWaypoints(const std::vector<Waypoint>& waypoints) {
  if (waypoints.size() == waypoints_.size()) {
    // Same rows: keep the view's selection and scroll position.
    waypoints_ = waypoints;
    updateWarnings();
    if (!waypoints_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
    return;
  }
  beginResetModel();
  waypoints_ = waypoints;
  updateWarnings();
  endResetModel();
}

void WaypointTableModel::setVehicle(const VehicleParams& vehicle, double home_alt_amsl_m) {
  vehicle_ = vehicle;
  home_alt_amsl_m_ = home_alt_amsl_m;
  updateWarnings();
  if (!waypoints_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

std::vector<WaypointWarning> WaypointTableModel::warningsOf(const Waypoint& w) const {
  return vehicle_ ? waypointWarnings(*vehicle_, home_alt_amsl_m_, w) : std::vector<WaypointWarning>{};
}

void WaypointTableModel::updateWarnings() {
  warnings_.clear();
  for (const Waypoint& w : waypoints_) warnings_.push_back(warningsOf(w));
}

QStringList WaypointTableModel::warnings(int row) const {
  QStringList out;
  if (row < 0 || row >= static_cast<int>(warnings_.size())) return out;
  for (const WaypointWarning& w : warnings_[static_cast<std::size_t>(row)])
    out << QString::fromStdString(w.message);
  return out;
}

QStringList WaypointTableModel::warnings(int row, WaypointField field) const {
  QStringList out;
  if (row < 0 || row >= static_cast<int>(warnings_.size())) return out;
  const char* key = field == WaypointField::Z          ? "z_m"
                    : field == WaypointField::Airspeed ? "airspeed_mps"
                                                       : "";
  for (const WaypointWarning& w : warnings_[static_cast<std::size_t>(row)])
    if (w.key == key) out << QString::fromStdString(w.message);
  return out;
}

void WaypointTableModel::setUnits(const DisplayUnits& units) {
  units_ = units;
  emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
  if (!waypoints_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

int WaypointTableModel::rowOf(int id) const {
  for (std::size_t i = 0; i < waypoints_.size(); ++i)
    if (waypoints_[i].id == id) return static_cast<int>(i);
  return -1;
}

int WaypointTableModel::idAt(int row) const {
  return row >= 0 && row < rowCount() ? waypoints_[static_cast<std::size_t>(row)].id : 0;
}

std::optional<QString> WaypointTableModel::validate(const Waypoint& w, WaypointField field,
                                                    const QVariant& si) const {
  const QString name = waypointFieldName(field);
  if (field == WaypointField::Id) return tr("the id of a waypoint cannot be edited");
  if (field == WaypointField::Name) return std::nullopt;
  const double v = si.toDouble();
  if (!std::isfinite(v)) return tr("%1 must be a finite number").arg(name);
  // The loader's ranges (io/waypoint_limits.h), with lengths in the display units.
  switch (field) {
    case WaypointField::X:
    case WaypointField::Y:
      if (!kWaypointXYRange_m.contains(v))
        return tr("%1 must be within ±%2").arg(name, units_.formatLength(kWaypointXYRange_m.hi));
      break;
    case WaypointField::Z:
      if (!kWaypointZRange_m.contains(v))
        return tr("altitude must be in %1").arg(rangeText(kWaypointZRange_m, [this](double m) {
          return units_.formatLength(m);
        }));
      break;
    case WaypointField::Reward:
      if (!kWaypointRewardRange.contains(v))
        return tr("reward must be %1").arg(rangeText(kWaypointRewardRange));
      break;
    case WaypointField::Bank:
      if (!kWaypointBankRange_deg.contains(v))
        return tr("bank must be in %1 degrees").arg(rangeText(kWaypointBankRange_deg));
      break;
    default:
      break;
  }
  // Airspeed against stall and 2 v_c; an altitude change moves the stall speed too.
  if (vehicle_ && (field == WaypointField::Airspeed || field == WaypointField::Z)) {
    const double airspeed = field == WaypointField::Airspeed ? v : w.airspeed_mps;
    const double z = field == WaypointField::Z ? v : w.z_m;
    const AirspeedWindow window = waypointAirspeedWindow(*vehicle_, home_alt_amsl_m_ + z);
    const QString unit = units_.speedUnit();
    if (!window.aboveStall(airspeed))
      return tr("airspeed %1 %3 must be > stall speed %2 %3 at this altitude")
          .arg(units_.speedToDisplay(airspeed), 0, 'f', 1)
          .arg(units_.speedToDisplay(window.stall_mps), 0, 'f', 1)
          .arg(unit);
    if (!window.belowMax(airspeed))
      return tr("airspeed must be < %1 %2 (twice the cruise speed)")
          .arg(units_.speedToDisplay(window.max_mps), 0, 'f', 1)
          .arg(unit);
  } else if (field == WaypointField::Airspeed && !kWaypointAirspeedRange_mps.contains(v)) {
    return tr("airspeed must be %1").arg(rangeText(kWaypointAirspeedRange_mps));
  }
  return std::nullopt;
}

int WaypointTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(waypoints_.size());
}

int WaypointTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kWaypointFieldCount;
}

QVariant WaypointTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Waypoint& w = waypoints_[static_cast<std::size_t>(index.row())];
  const WaypointField f = fieldOf(index.column());
  switch (role) {
    case Qt::DisplayRole: {
      if (!isNumeric(f)) return waypointFieldValue(w, f);
      const double shown = toDisplay(f, waypointFieldValue(w, f).toDouble());
      const int decimals = (f == WaypointField::Airspeed || f == WaypointField::Bank) ? 1 : 0;
      return QLocale().toString(shown, 'f',
                                std::abs(shown - std::round(shown)) < 1e-9 ? 0 : std::max(decimals, 1));
    }
    case Qt::EditRole:
      return isNumeric(f) ? QVariant(toDisplay(f, waypointFieldValue(w, f).toDouble()))
                          : waypointFieldValue(w, f);
    case Qt::TextAlignmentRole:
      return isNumeric(f) || f == WaypointField::Id ? int(Qt::AlignRight | Qt::AlignVCenter)
                                                    : int(Qt::AlignLeft | Qt::AlignVCenter);
    case Qt::FontRole:
      if (w.id == 1) {
        QFont bold;
        bold.setBold(true);
        return bold;
      }
      return {};
    case Qt::BackgroundRole:
      if (!warnings(index.row(), f).isEmpty()) return kWarningBackground;
      return {};
    case Qt::ToolTipRole: {
      const QStringList warned = warnings(index.row(), f);
      if (!warned.isEmpty()) return tr("Warning: %1").arg(warned.join(QStringLiteral("\nWarning: ")));
      if (w.id == 1) return tr("Waypoint 1 is home, the origin of the local frame");
      return {};
    }
    default:
      return {};
  }
}

QVariant WaypointTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return role == Qt::DisplayRole ? QVariant(section + 1) : QVariant();
  const QString len = units_.lengthUnit(), speed = units_.speedUnit();
  if (role == Qt::DisplayRole) {
    switch (fieldOf(section)) {
      case WaypointField::Id:
        return tr("Id");
      case WaypointField::Name:
        return tr("Name");
      case WaypointField::X:
        return tr("x (%1)").arg(len);
      case WaypointField::Y:
        return tr("y (%1)").arg(len);
      case WaypointField::Z:
        return tr("z (%1)").arg(len);
      case WaypointField::Airspeed:
        return tr("v (%1)").arg(speed);
      case WaypointField::Bank:
        return tr("Bank °");
      case WaypointField::Reward:
        return tr("Reward");
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (fieldOf(section)) {
      case WaypointField::Id:
        return tr("Unique positive id; 1 is home");
      case WaypointField::X:
        return tr("East of home in the local frame, |x| <= %1 km").arg(kWaypointXYRange_m.hi / 1000.0);
      case WaypointField::Y:
        return tr("North of home in the local frame, |y| <= %1 km").arg(kWaypointXYRange_m.hi / 1000.0);
      case WaypointField::Z:
        return tr("Height above home, from %1 m to %2 km")
            .arg(kWaypointZRange_m.lo)
            .arg(kWaypointZRange_m.hi / 1000.0);
      case WaypointField::Airspeed:
        return tr("Commanded airspeed on the leg to this waypoint; above stall, below 2 v_c");
      case WaypointField::Bank:
        return tr("Bank angle of the turn toward this waypoint, %1 degrees")
            .arg(rangeText(kWaypointBankRange_deg));
      case WaypointField::Reward:
        return tr("Reward collected when the waypoint is reached, %1").arg(rangeText(kWaypointRewardRange));
      default:
        return {};
    }
  }
  return {};
}

Qt::ItemFlags WaypointTableModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
  const WaypointField field = fieldOf(index.column());
  const bool home = idAt(index.row()) == 1;
  // Home is the frame's origin: its position stays (0, 0); its altitude and other fields may change.
  const bool locked =
      field == WaypointField::Id || (home && (field == WaypointField::X || field == WaypointField::Y));
  if (!locked) f |= Qt::ItemIsEditable;
  return f;
}

bool WaypointTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount()) return false;
  const Waypoint& w = waypoints_[static_cast<std::size_t>(index.row())];
  const WaypointField f = fieldOf(index.column());
  if (!(flags(index) & Qt::ItemIsEditable)) {
    emit editRejected(tr("Waypoint %1: the %2 cannot be edited here").arg(w.id).arg(waypointFieldName(f)));
    return false;
  }
  QVariant si;
  if (isNumeric(f)) {
    const auto number = parseNumber(value);
    if (!number) {
      emit editRejected(
          tr("Waypoint %1: %2 '%3' is not a number").arg(w.id).arg(waypointFieldName(f), value.toString()));
      return false;
    }
    si = fromDisplay(f, *number);
  } else {
    si = value.toString().trimmed();
  }
  if (auto rule = validate(w, f, si)) {
    emit editRejected(tr("Waypoint %1: %2").arg(w.id).arg(*rule));
    return false;
  }
  if (waypointFieldValue(w, f) == si) return true;  // nothing changes: no undo step
  Waypoint edited = w;
  setWaypointField(edited, f, si);
  const std::vector<WaypointWarning> warned = warningsOf(edited);
  const int id = w.id;  // the request may replace waypoints_
  emit editRequested(id, f, si);
  for (const WaypointWarning& warning : warned)
    emit editWarned(tr("Waypoint %1: %2").arg(id).arg(QString::fromStdString(warning.message)));
  return true;
}

double WaypointTableModel::toDisplay(WaypointField f, double si) const {
  switch (f) {
    case WaypointField::X:
    case WaypointField::Y:
    case WaypointField::Z:
      return units_.lengthToDisplay(si);
    case WaypointField::Airspeed:
      return units_.speedToDisplay(si);
    default:
      return si;
  }
}

double WaypointTableModel::fromDisplay(WaypointField f, double shown) const {
  switch (f) {
    case WaypointField::X:
    case WaypointField::Y:
    case WaypointField::Z:
      return units_.lengthFromDisplay(shown);
    case WaypointField::Airspeed:
      return units_.speedFromDisplay(shown);
    default:
      return shown;
  }
}

}  // namespace pdm::gui
