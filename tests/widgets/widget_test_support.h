// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared by the QtTest suites: an offscreen QApplication main, the bundled scenarios, mouse events with
// held buttons, and pixel checks for screenshot tests (a colour near a point, never golden images).
// PDM_SCREENSHOT_DIR, when set, receives every screenshot a test takes.
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QString>
#include <QTest>
#include <QWidget>
#include <cmath>
#include <cstdlib>

#include "io/scenario_io.h"

namespace pdm::test {

// A file of the repository's scenarios/ folder, as the station's file dialogs would name it.
inline QString scenarioPath(const char* name) { return QStringLiteral(PDM_SOURCE_DIR "/scenarios/") + name; }

inline Scenario loadBundled(const char* file) {
  const auto r = loadScenarioFile(std::string(PDM_SOURCE_DIR) + "/scenarios/" + file);
  if (!r.ok()) {
    for (const auto& i : r.issues) qWarning("%s", i.toString().c_str());
    qFatal("cannot load bundled scenario %s", file);
  }
  return *r.scenario;
}

inline void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
                      Qt::MouseButtons held) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), button, held, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

inline void drag(QWidget* w, QPointF from, QPointF to) {
  sendMouse(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 8; ++i)
    sendMouse(w, QEvent::MouseMove, from + (to - from) * (i / 8.0), Qt::NoButton, Qt::LeftButton);
  sendMouse(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
}

inline bool colourClose(QColor a, QColor b, int tolerance = 40) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

// True when a pixel within `radius` of `at` has colour `c`.
inline bool hasColourNear(const QImage& image, QPointF at, QColor c, int radius = 2, int tolerance = 40) {
  const QPoint p = at.toPoint();
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const QPoint q = p + QPoint(dx, dy);
      if (image.rect().contains(q) && colourClose(image.pixelColor(q), c, tolerance)) return true;
    }
  return false;
}

// Share of the pixels of rows y-1..y+1 between x0 and x1 that have colour `c` (one hit per column).
inline double rowCoverage(const QImage& image, int y, int x0, int x1, QColor c) {
  int hits = 0, total = 0;
  for (int x = x0; x <= x1; ++x, ++total) {
    for (int dy = -1; dy <= 1; ++dy)
      if (image.rect().contains(x, y + dy) && colourClose(image.pixelColor(x, y + dy), c)) {
        ++hits;
        break;
      }
  }
  return total > 0 ? double(hits) / total : 0.0;
}

inline void keepScreenshot(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("PDM_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QDir().mkpath(dir);
  image.save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

}  // namespace pdm::test

// main(): offscreen unless a platform is forced, isolated settings and data paths, the station's icons.
#define PDM_WIDGET_TEST_MAIN(TestClass)                                                          \
  int main(int argc, char** argv) {                                                              \
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen"); \
    QStandardPaths::setTestModeEnabled(true);                                                    \
    QApplication app(argc, argv);                                                                \
    QApplication::setOrganizationName("pdm-station-tests");                                      \
    QApplication::setApplicationName(#TestClass);                                                \
    Q_INIT_RESOURCE(station);                                                                    \
    TestClass test;                                                                              \
    return QTest::qExec(&test, argc, argv);                                                      \
  }
