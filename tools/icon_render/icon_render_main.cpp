// SPDX-License-Identifier: GPL-3.0-or-later
// pdm-icon-render SVG PNG SIZE: renders the application icon into a SIZE x SIZE PNG for the hicolor theme,
// at build time (packaging/CMakeLists.txt), so the PNG sizes never drift from the one SVG kept in git.
// Offscreen; exit 0 when written, 2 on bad arguments or an unreadable SVG.
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <cstdio>

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  const QStringList args = QGuiApplication::arguments();
  bool size_ok = false;
  const int size = args.size() == 4 ? args[3].toInt(&size_ok) : 0;
  if (!size_ok || size < 1 || size > 1024) {
    std::fprintf(stderr, "usage: pdm-icon-render SVG PNG SIZE (1..1024)\n");
    return 2;
  }
  QSvgRenderer svg(args[1]);
  if (!svg.isValid()) {
    std::fprintf(stderr, "pdm-icon-render: cannot read %s\n", qPrintable(args[1]));
    return 2;
  }
  QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  svg.render(&painter, QRectF(0, 0, size, size));
  painter.end();
  if (!image.save(args[2], "PNG")) {
    std::fprintf(stderr, "pdm-icon-render: cannot write %s\n", qPrintable(args[2]));
    return 2;
  }
  return 0;
}
