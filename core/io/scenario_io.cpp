// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/scenario_io.h"

#include <fstream>
#include <random>
#include <system_error>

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

bool saveScenarioFile(const Scenario& scenario, const std::filesystem::path& path, std::string* error) {
  const auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const std::string text = writeScenarioText(scenario);
  std::random_device rd;
  const auto tmp = std::filesystem::path(path).concat(".tmp-" + std::to_string(rd()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return fail("cannot create " + tmp.string());
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      return fail("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return fail("cannot replace " + path.string() + ": " + ec.message());
  }
  return true;
}

}  // namespace pdm
