// SPDX-License-Identifier: GPL-3.0-or-later
#include "default_scenario.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>

namespace pdm::station {

QString findBundledScenario(const QString& file_name) {
  QStringList dirs;
  const QString env = qEnvironmentVariable("PDM_SCENARIOS_DIR");
  if (!env.isEmpty()) dirs << env;
  if (QCoreApplication::instance())
    dirs << QDir(QCoreApplication::applicationDirPath())
                .filePath(QStringLiteral("../share/pdm-station/scenarios"));
#ifdef PDM_INSTALLED_SCENARIOS_DIR
  dirs << QStringLiteral(PDM_INSTALLED_SCENARIOS_DIR);
#endif
#ifdef PDM_SOURCE_SCENARIOS_DIR
  dirs << QStringLiteral(PDM_SOURCE_SCENARIOS_DIR);
#endif
  for (const QString& d : dirs) {
    const QFileInfo f(QDir(d).filePath(file_name));
    if (f.isFile()) return f.canonicalFilePath();
  }
  return {};
}

bool isBundledScenario(const QString& path) {
  const QString example = findBundledScenario();
  const QFileInfo file(path);
  return !example.isEmpty() && file.isFile() && file.canonicalPath() == QFileInfo(example).canonicalPath();
}

}  // namespace pdm::station
