// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// How lengths and speeds are shown in the widgets: metric (m, m/s) or aviation (ft, kt). Code stays SI;
// only the text a user reads or types goes through these conversions. A plain value type.
#include <QString>

namespace pdm::gui {

enum class UnitSystem { Metric, Aviation };

struct DisplayUnits {
  UnitSystem system = UnitSystem::Metric;

  static constexpr double kMetresPerFoot = 0.3048;
  static constexpr double kMpsPerKnot = 1852.0 / 3600.0;

  [[nodiscard]] double lengthToDisplay(double m) const { return metric() ? m : m / kMetresPerFoot; }
  [[nodiscard]] double lengthFromDisplay(double v) const { return metric() ? v : v * kMetresPerFoot; }
  [[nodiscard]] double speedToDisplay(double mps) const { return metric() ? mps : mps / kMpsPerKnot; }
  [[nodiscard]] double speedFromDisplay(double v) const { return metric() ? v : v * kMpsPerKnot; }
  [[nodiscard]] QString lengthUnit() const { return metric() ? QStringLiteral("m") : QStringLiteral("ft"); }
  [[nodiscard]] QString speedUnit() const { return metric() ? QStringLiteral("m/s") : QStringLiteral("kt"); }
  [[nodiscard]] QString formatLength(double m, int decimals = 0) const {
    return QString::number(lengthToDisplay(m), 'f', decimals) + QLatin1Char(' ') + lengthUnit();
  }
  [[nodiscard]] QString key() const {
    return metric() ? QStringLiteral("metric") : QStringLiteral("aviation");
  }
  [[nodiscard]] static DisplayUnits fromKey(const QString& key) {
    return {key == QLatin1String("aviation") ? UnitSystem::Aviation : UnitSystem::Metric};
  }
  bool operator==(const DisplayUnits&) const = default;

 private:
  [[nodiscard]] bool metric() const { return system == UnitSystem::Metric; }
};

}  // namespace pdm::gui
