// SPDX-License-Identifier: GPL-3.0-or-later
// pdm-station [SCENARIO] [--plan PLANNER] [--screenshot FILE] [--tab map|curves|fly|vehicle|battery] [--size WxH]
//             [--tiles DIR] [--select ROWS] [--fly [--seed S] [--at T]] [--discharges FILES] [--history FILE [--train N]]
// Without --screenshot: the desktop application (SCENARIO, a recovered session, the last file opened, or the
// bundled example, untitled).
// With --screenshot: loads SCENARIO (default: the bundled paper-10wp.json), plans with PLANNER on this
// thread when asked, selects the candidate rows ROWS (e.g. 1,0), renders the main window offscreen into
// FILE and exits (0, or 2 for bad input). With --fly: the Fly mode, the mission flown with the truth seed S
// (default simulation.seed) and the replay at mission time T (default the end) in the screenshot.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QImage>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <initializer_list>

#include "candidate_list.h"
#include "default_scenario.h"
#include "file_controller.h"
#include "fly_controller.h"
#include "fly_view.h"
#include "battery_page.h"
#include "main_window.h"
#include "mission_presenter.h"
#include "pdm_version.h"
#include "plan_request.h"
#include "planner_panel.h"
#include "startup_scenario.h"

namespace {

bool hasArgument(int argc, char** argv, std::initializer_list<const char*> names) {
  for (int i = 1; i < argc; ++i)
    for (const char* name : names) {
      const QByteArray arg(argv[i]);
      if (arg == name || arg.startsWith(QByteArray(name) + "=")) return true;
    }
  return false;
}

// Bad option values are refused before anything loads, with the option named (exit 2, as pdm does).
QString argumentProblem(const QCommandLineParser& args) {
  if (args.positionalArguments().size() > 1) return QStringLiteral("one SCENARIO at most");
  const QString tab = args.value("tab");
  if (tab != "map" && tab != "curves" && tab != "fly" && tab != "vehicle" && tab != "battery")
    return QStringLiteral("--tab: '%1' is not map, curves, fly, vehicle or battery").arg(tab);
  if ((args.isSet("discharges") || args.isSet("history")) && tab != "battery")
    return QStringLiteral("--discharges and --history need --tab battery");
  if (args.isSet("seed")) {
    bool ok = false;
    args.value("seed").toULongLong(&ok);
    if (!ok || args.value("seed").startsWith('-'))
      return QStringLiteral("--seed: '%1' is not a non-negative integer").arg(args.value("seed"));
  }
  if (args.isSet("at")) {
    bool ok = false;
    const double t = args.value("at").toDouble(&ok);
    if (!ok || !(t >= 0.0)) return QStringLiteral("--at: '%1' is not a mission time in seconds >= 0").arg(args.value("at"));
  }
  if ((args.isSet("seed") || args.isSet("at")) && !args.isSet("fly") && tab != "fly")
    return QStringLiteral("--seed and --at need --fly");
  const QStringList wh = args.value("size").split('x');
  bool w_ok = false, h_ok = false;
  if (wh.size() != 2 || wh[0].toInt(&w_ok) <= 0 || wh[1].toInt(&h_ok) <= 0 || !w_ok || !h_ok)
    return QStringLiteral("--size: '%1' is not WIDTHxHEIGHT in pixels").arg(args.value("size"));
  if (args.isSet("select"))
    for (const QString& row : args.value("select").split(',')) {
      bool ok = false;
      if (row.toInt(&ok) < 0 || !ok)
        return QStringLiteral("--select: '%1' is not a list of row numbers").arg(args.value("select"));
    }
  return {};
}

// --discharges: load and fit them; --history: forecast it from --train cycles and set the pack's health
// from the forecast at the history's last cycle, as the tab's buttons do.
bool prepareBatteryTab(pdm::station::BatteryPage& page, const QCommandLineParser& args) {
  QString problem;
  QObject::connect(&page, &pdm::station::BatteryPage::message, &page, [&problem](const QString& m) { problem = m; });
  if (args.isSet("discharges") && !(page.loadDischarges(args.value("discharges").split(',')) && page.fitNow())) {
    std::fprintf(stderr, "pdm-station: --discharges: %s\n", qPrintable(problem));
    return false;
  }
  if (args.isSet("history")) {
    page.setTrainCycles(args.value("train").toInt());
    if (!(page.loadHistory(args.value("history")) && page.healthFromForecast() && page.applyHealth())) {
      std::fprintf(stderr, "pdm-station: --history: %s\n", qPrintable(problem));
      return false;
    }
  }
  return true;
}

int runScreenshot(pdm::station::MainWindow& window, const QCommandLineParser& args) {
  using pdm::station::MainWindow;
  const QString tab = args.value("tab");
  if (args.isSet("plan")) {
    const QString planner = args.value("plan");
    if (!window.plannerPanel()->plannerNames().contains(planner)) {
      std::fprintf(stderr, "pdm-station: --plan: unknown planner '%s' (available: %s)\n", qPrintable(planner),
                   qPrintable(window.plannerPanel()->plannerNames().join(", ")));
      return 2;
    }
    window.plannerPanel()->setCurrentPlanner(planner);  // its declared defaults
    pdm::gui::PlanRequest request = window.plannerPanel()->request();
    request.time_limit_s = 0.0;
    const auto outcome = window.presenter()->planNow(request);
    if (!outcome->ok()) {
      std::fprintf(stderr, "pdm-station: --plan: %s\n", outcome->error.c_str());
      return 2;
    }
  }
  const bool fly = args.isSet("fly") || tab == "fly";
  if (fly) {
    pdm::station::FlyView* view = window.flyView();
    const std::uint64_t seed =
        args.isSet("seed") ? args.value("seed").toULongLong() : window.document()->scenario().simulation.seed;
    QString problem;
    QObject::connect(view->controller(), &pdm::station::FlyController::flightFailed, view,
                     [&problem](const QString& p) { problem = p; });
    if (!view->flyNow(seed)) {
      std::fprintf(stderr, "pdm-station: --fly: %s\n", qPrintable(problem));
      return 2;
    }
    const auto* replay = view->controller()->replay();
    view->controller()->seek(args.isSet("at") ? args.value("at").toDouble() : replay->durationS());
  }
  if (tab == "battery" && !prepareBatteryTab(*window.batteryPage(), args)) return 2;
  if (args.isSet("select")) {
    QList<int> rows;
    for (const QString& row : args.value("select").split(',')) rows << row.toInt();
    window.candidateList()->selectRows(rows);
  }
  // The main window needs 1400x900 to show every dock legibly; smaller requests are raised to it.
  const QStringList wh = args.value("size").split('x');
  const QSize size(std::max(1400, wh[0].toInt()), std::max(900, wh[1].toInt()));
  window.resize(size);
  window.showTab(fly                ? MainWindow::kFlyTab
                 : tab == "curves"  ? MainWindow::kCurvesTab
                 : tab == "vehicle" ? MainWindow::kVehicleTab
                 : tab == "battery" ? MainWindow::kBatteryTab
                                    : MainWindow::kMapTab);
  window.show();
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
  if (fly) {
    window.flyView()->refreshNow();
    for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();
  }
  const QImage image = window.grab().toImage();
  const QString file = args.value("screenshot");
  if (!image.save(file)) {
    std::fprintf(stderr, "pdm-station: cannot write %s\n", qPrintable(QDir::toNativeSeparators(file)));
    return 2;
  }
  return 0;
}

// The names Qt's settings, the desktop and --version go by.
void describeApplication() {
  QApplication::setOrganizationName("pdm-station");
  QApplication::setApplicationName("pdm-station");
  QApplication::setApplicationDisplayName("PDM Station");
  QApplication::setApplicationVersion(PDM_VERSION_STRING);  // --version: "pdm-station VERSION"
  QApplication::setWindowIcon(QIcon(":/icons/pdm-station.svg"));
  QApplication::setDesktopFileName("pdm-station");
}

void addOptions(QCommandLineParser& args) {
  args.setApplicationDescription("PDM Station: prognostic decision making for UAV mission replanning.");
  args.addHelpOption();
  args.addVersionOption();
  args.addPositionalArgument("SCENARIO", "scenario file to open (pdm-scenario JSON)", "[SCENARIO]");
  args.addOption(
      {"plan", "plan with PLANNER (bt, bt-safe, pf, exact, ...) before the screenshot", "PLANNER"});
  args.addOption({"screenshot", "render the main window offscreen into FILE and exit", "FILE"});
  args.addOption({"tab", "the view shown in the screenshot: map, curves, fly, vehicle or battery", "TAB", "map"});
  args.addOption({"discharges", "with --tab battery: measured discharge CSVs (FILE,FILE) loaded and fitted", "FILES"});
  args.addOption({"history", "with --tab battery: a capacity history forecast and set as the pack's health", "FILE"});
  args.addOption({"train", "with --history: the cycles the forecast is trained on", "N", "60"});
  args.addOption({"fly", "with --screenshot: fly the mission in the Fly mode and show its replay"});
  args.addOption({"seed", "with --fly: the truth seed (default the scenario's simulation.seed)", "S"});
  args.addOption({"at", "with --fly: the replay's mission time in seconds (default the end)", "T"});
  args.addOption({"size", "screenshot size, at least 1400x900", "WxH", "1400x900"});
  args.addOption(
      {"tiles", "offline map tiles {z}/{x}/{y}.png for this run (the saved setting stays)", "DIR"});
  args.addOption(
      {"select",
       "candidate rows to select before the screenshot, e.g. 1,0 (0: the initial route, 1: the best)",
       "ROWS"});
}

// SCENARIO, else a recovered session (desktop only), else the last file opened or the bundled example
// (the bundled scenario for a screenshot), else an untitled document. False when a screenshot's file
// cannot be opened (its problems were printed).
bool openStartupDocument(pdm::station::MainWindow& window, const QCommandLineParser& args, bool screenshot) {
  QString path = args.positionalArguments().value(0);
  const bool recovered = !screenshot && path.isEmpty() && window.offerRecovery();
  if (recovered) return true;
  // A bundled scenario named on the command line (tools/run.sh does) opens untitled, as an example.
  bool example = !screenshot && pdm::station::isBundledScenario(path);
  if (path.isEmpty() && screenshot) {
    path = pdm::station::findBundledScenario();
  } else if (path.isEmpty()) {
    const pdm::station::StartupScenario start = pdm::station::startupScenario(window.recentFiles());
    path = start.path;
    example = start.example;
  }
  const bool opened =
      !path.isEmpty() && (example ? window.files()->openExample(path) : window.files()->openFile(path));
  if (!path.isEmpty() && !opened && screenshot) return false;
  if (!opened) window.files()->newDocument();
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const bool screenshot = hasArgument(argc, argv, {"--screenshot"});
  // Offscreen needs no display; --help and --version should not need one either.
  const bool headless =
      screenshot || hasArgument(argc, argv, {"--help", "-h", "--help-all", "--version", "-v"});
  if (headless && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  // Here, not in a helper: the macro declares a global function, which a namespace would hide.
  Q_INIT_RESOURCE(station);  // the icons live in the static pdm_station_lib
  describeApplication();

  QCommandLineParser args;
  addOptions(args);
  args.process(app);
  if (const QString problem = argumentProblem(args); !problem.isEmpty()) {
    std::fprintf(stderr, "pdm-station: %s (see --help)\n", qPrintable(problem));
    return 2;
  }

  pdm::station::MainWindow window(pdm::station::MainWindow::Options{.interactive = !screenshot});
  QObject::connect(window.files(), &pdm::station::FileController::loadFailed, &window,
                   [screenshot](const QString& file, const QStringList& problems) {
                     if (!screenshot) return;  // the desktop shows a dialog instead
                     std::fprintf(stderr, "pdm-station: %s:\n", qPrintable(QDir::toNativeSeparators(file)));
                     for (const QString& p : problems) std::fprintf(stderr, "  %s\n", qPrintable(p));
                   });
  if (args.isSet("tiles")) {
    pdm::station::StationSettings settings = window.settings();
    settings.tile_directory = args.value("tiles");
    window.applySettings(settings);
  }
  if (!openStartupDocument(window, args, screenshot)) return 2;
  if (screenshot) {
    window.presenter()->refreshBaselineNow();
    return runScreenshot(window, args);
  }
  if (args.isSet("fly")) {  // the desktop opens in the Fly mode, flying off the GUI thread
    window.showTab(pdm::station::MainWindow::kFlyTab);
    window.flyView()->fly(args.isSet("seed") ? args.value("seed").toULongLong()
                                             : window.document()->scenario().simulation.seed);
  }
  window.show();
  return app.exec();
}
