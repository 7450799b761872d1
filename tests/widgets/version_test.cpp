// SPDX-License-Identifier: GPL-3.0-or-later
// pdm-station's version (docs/formats.md#command-line): `pdm-station --version` prints "pdm-station VERSION" on one
// line and exits 0 without a display, and Help > About shows the same VERSION.
#include <QLabel>
#include <QObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTest>

#include "about_dialog.h"
#include "pdm_version.h"

class VersionTest : public QObject {
  Q_OBJECT

 private slots:
  void versionOptionPrintsNameAndVersionOnOneLine() {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("QT_QPA_PLATFORM");  // --version must not need a display
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(PDM_STATION_BINARY), {"--version"});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QCOMPARE(p.exitCode(), 0);
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    QCOMPARE(out, QStringLiteral("pdm-station " PDM_VERSION_STRING "\n"));
    QVERIFY2(QRegularExpression(R"(^pdm-station \d+\.\d+\.\d+( \(git [^\n()]+\))?\n$)").match(out).hasMatch(),
             qPrintable(out));
  }

  void aboutShowsTheSameVersion() {
    pdm::station::AboutDialog dialog;
    const auto* text = dialog.findChild<QLabel*>("aboutText");
    QVERIFY(text);
    QVERIFY2(text->text().contains(QStringLiteral("PDM Station " PDM_VERSION_STRING)),
             qPrintable(text->text()));
  }
};

QTEST_MAIN(VersionTest)
#include "version_test.moc"
