// SPDX-License-Identifier: GPL-3.0-or-later
#include "recent_files.h"

#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace pdm::station {

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {
  files_ = QSettings().value("files/recent").toStringList();
  connect(this, &RecentFiles::changed, this, &RecentFiles::rebuildMenu);
}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files_.removeAll(absolute);
  files_.prepend(absolute);
  while (files_.size() > kMax) files_.removeLast();
  store();
}

void RecentFiles::remove(const QString& path) {
  files_.removeAll(QFileInfo(path).absoluteFilePath());
  store();
}

void RecentFiles::clear() {
  files_.clear();
  store();
}

void RecentFiles::attachMenu(QMenu* menu) {
  menu_ = menu;
  rebuildMenu();
}

void RecentFiles::store() {
  QSettings().setValue("files/recent", files_);
  emit changed();
}

void RecentFiles::rebuildMenu() {
  if (!menu_) return;
  menu_->clear();
  int n = 0;
  for (const QString& path : files_) {
    QAction* a = menu_->addAction(QStringLiteral("&%1 %2").arg(++n).arg(QFileInfo(path).fileName()));
    a->setToolTip(QDir::toNativeSeparators(path));
    a->setStatusTip(QDir::toNativeSeparators(path));
    connect(a, &QAction::triggered, this, [this, path] { emit openRequested(path); });
  }
  if (!files_.isEmpty()) menu_->addSeparator();
  QAction* clear_action = menu_->addAction(tr("Clear the list"), this, &RecentFiles::clear);
  clear_action->setEnabled(!files_.isEmpty());
  menu_->setEnabled(true);
}

}  // namespace pdm::station
