// SPDX-License-Identifier: GPL-3.0-or-later
// pdm: batch front end of PDM Station. Each subcommand lives in its own *_command.cpp.
#include <CLI/CLI.hpp>

#include <clocale>
#include <string>

#include "battery_command.h"
#include "bench_command.h"
#include "campaign_command.h"
#include "command_context.h"
#include "export_command.h"
#include "fly_command.h"
#include "generate_command.h"
#include "import_command.h"
#include "pdm_version.h"
#include "plan_command.h"
#include "predict_command.h"
#include "simulate_command.h"
#include "validate_command.h"

int main(int argc, char** argv) {
  // The user's locale for text (the terminal's encoding, file names), but every number pdm reads or writes
  // belongs to a file format or a command line, so LC_NUMERIC stays "C" (docs/formats.md). The tests that run
  // pdm under LC_ALL=de_DE.UTF-8 (tests/cli) fail if a number ever follows the user's decimal comma.
  std::setlocale(LC_ALL, "");
  std::setlocale(LC_NUMERIC, "C");
  CLI::App app{"pdm - prognostic decision making for UAV mission replanning (PDM Station command line)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("pdm ") + PDM_VERSION_STRING, "print the version and exit");
  app.fallthrough(false);
  pdm::cli::CommandContext ctx;
  pdm::cli::addValidateCommand(app, ctx);
  pdm::cli::addSimulateCommand(app, ctx);
  pdm::cli::addPredictCommand(app, ctx);
  pdm::cli::addPlanCommand(app, ctx);
  pdm::cli::addFlyCommand(app, ctx);
  pdm::cli::addCampaignCommand(app, ctx);
  pdm::cli::addBenchCommand(app, ctx);
  pdm::cli::addBatteryCommand(app, ctx);
  pdm::cli::addExportCommand(app, ctx);
  pdm::cli::addImportCommand(app, ctx);
  pdm::cli::addGenerateCommand(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);  // prints "pdm VERSION" to stdout, exit 0
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return pdm::cli::kExitBadInput;
  }
  return ctx.exit_code;
}
