// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/scenario_io.h"

#include "io/atomic_file_write.h"
#include "io/json_document.h"
#include "io/json_pretty_writer.h"
#include "io/scenario_reader.h"
#include "io/scenario_writer.h"

namespace pdm {

ScenarioLoadResult parseScenarioText(std::string_view text, const std::filesystem::path& base_dir) {
  IssueList issues;
  const auto j = parseJsonDocument(text, issues);
  if (!j) return {std::nullopt, issues.take()};
  return parseScenarioJson(*j, base_dir);
}

ScenarioLoadResult loadScenarioFile(const std::filesystem::path& path) {
  IssueList issues;
  const auto text = readDocumentFile(path, issues);
  if (!text) return {std::nullopt, issues.take()};
  return parseScenarioText(*text, path.parent_path());
}

std::string writeScenarioText(const Scenario& scenario) {
  return prettyJson(scenarioToJson(scenario));
}

void saveScenarioFile(const Scenario& scenario, const std::filesystem::path& path) {
  if (const auto failure = writeFileAtomically(writeScenarioText(scenario), path))
    throw FileError(failure->message, path.string());
}

}  // namespace pdm
