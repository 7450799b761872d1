// SPDX-License-Identifier: GPL-3.0-or-later
#include "failure_text.h"

#include <QCoreApplication>
#include <array>
#include <cmath>

namespace pdm::gui {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("FailureText", text);
}

constexpr std::array kReasons{FailureReason::None,
                              FailureReason::MotorTemperature,
                              FailureReason::BatteryTemperature,
                              FailureReason::EndOfDischarge,
                              FailureReason::Stall,
                              FailureReason::Thrust,
                              FailureReason::NotHome,
                              FailureReason::Wind,
                              FailureReason::Integration,
                              FailureReason::Geofence};

}  // namespace

QString failureReasonText(FailureReason reason) {
  switch (reason) {
    case FailureReason::None:
      return tr("home");
    case FailureReason::MotorTemperature:
      return tr("motor too hot");
    case FailureReason::BatteryTemperature:
      return tr("battery too hot");
    case FailureReason::EndOfDischarge:
      return tr("battery empty");
    case FailureReason::Stall:
      return tr("too slow: stall");
    case FailureReason::Thrust:
      return tr("not enough thrust");
    case FailureReason::NotHome:
      return tr("does not get home");
    case FailureReason::Wind:
      return tr("wind too strong to make headway");
    case FailureReason::Integration:
      return tr("simulation failed");
    case FailureReason::Geofence:
      return tr("breaks the geofence");
  }
  return tr("home");
}

QString failureReasonText(const QString& name) {
  for (FailureReason r : kReasons) {
    const std::string_view n = failureReasonName(r);
    if (name == QLatin1String(n.data(), static_cast<qsizetype>(n.size()))) return failureReasonText(r);
  }
  if (name == QLatin1String("rally")) return tr("landed at a rally point");
  return name == QLatin1String("home") ? tr("home") : name;
}

QString missionClock(double t_s) {
  const long s = std::lround(std::floor(std::max(0.0, t_s)));
  if (s >= 3600)
    return QStringLiteral("%1:%2:%3")
        .arg(s / 3600)
        .arg((s / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(s % 60, 2, 10, QLatin1Char('0'));
  return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

QString failureText(FailureReason reason, double t_s) {
  return tr("%1 at %2").arg(failureReasonText(reason), missionClock(t_s));
}

}  // namespace pdm::gui
