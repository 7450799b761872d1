// SPDX-License-Identifier: GPL-3.0-or-later
// pdm-station's command line end to end (the documented offscreen mode): a screenshot of at least 1400x900
// with exit 0, and exit 2 with the problem named for bad options and bad scenarios.
#include <QImage>
#include <QObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "widget_test_support.h"

class StationCommandLineTest : public QObject {
  Q_OBJECT

  struct Run {
    int exit_code = -1;
    QString err;
  };

  static Run station(const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(PDM_STATION_BINARY), args);
    if (!p.waitForFinished(120000)) return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardError())};
  }

 private slots:
  void screenshotIsWrittenAtLeast1400x900() {
    QTemporaryDir dir;
    const QString png = dir.filePath("shot.png");
    const Run r = station({pdm::test::scenarioPath("paper-07wp.json"), "--plan", "exact", "--tab", "curves",
                           "--size", "800x600", "--screenshot", png});
    QCOMPARE(r.exit_code, 0);
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(1400, 900));
  }

  void badOptionsExitTwoNamingTheOption() {
    QTemporaryDir dir;
    const QString png = dir.filePath("shot.png");
    const QString scenario = pdm::test::scenarioPath("paper-07wp.json");
    const struct {
      QStringList args;
      const char* named;
    } cases[] = {{{scenario, "--tab", "table", "--screenshot", png}, "--tab"},
                 {{scenario, "--size", "big", "--screenshot", png}, "--size"},
                 {{scenario, "--plan", "nosuch", "--screenshot", png}, "unknown planner 'nosuch'"},
                 {{scenario, scenario, "--screenshot", png}, "one SCENARIO"}};
    for (const auto& c : cases) {
      const Run r = station(c.args);
      QCOMPARE(r.exit_code, 2);
      QVERIFY2(r.err.contains(c.named), qPrintable(r.err));
    }
    QVERIFY(!QFile::exists(png));
  }

  void aBadScenarioExitsTwoListingItsProblems() {
    QTemporaryDir dir;
    QFile bad(dir.filePath("bad.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write(R"({"fileType": "pdm-scenario", "version": 1, "waypoints": [{"id": 1, "x_m": "a"}]})");
    bad.close();
    const Run r = station({bad.fileName(), "--screenshot", dir.filePath("shot.png")});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("/waypoints/0/x_m: must be a number"), qPrintable(r.err));
    QVERIFY(!QFile::exists(dir.filePath("shot.png")));
  }
};

PDM_WIDGET_TEST_MAIN(StationCommandLineTest)
#include "station_command_line_test.moc"
