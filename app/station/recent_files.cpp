// SPDX-License-Identifier: GPL-3.0-or-later
#include "recent_files.h"

#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace pdm::station {
namespace {

// The last `count` folders of `path`'s directory, joined by '/': "data/scenarios" for count 2.
QString lastFolders(const QString& path, int count) {
  const QStringList parts = QDir::cleanPath(QFileInfo(path).absolutePath()).split('/', Qt::SkipEmptyParts);
  return QStringList(parts.mid(std::max<qsizetype>(0, parts.size() - count))).join('/');
}

}  // namespace

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {
  for (const QString& stored : QSettings().value("files/recent").toStringList()) {
    const QString path = normalised(stored);
    if (!path.isEmpty() && !files_.contains(path)) files_ << path;
  }
  while (files_.size() > kMax) files_.removeLast();
  connect(this, &RecentFiles::changed, this, &RecentFiles::rebuildMenu);
}

QString RecentFiles::normalised(const QString& path) {
  if (path.isEmpty()) return {};
  const QFileInfo info(path);
  const QString canonical = info.canonicalFilePath();  // empty when the file does not exist
  return canonical.isEmpty() ? QDir::cleanPath(info.absoluteFilePath()) : canonical;
}

QString RecentFiles::lastExisting() const {
  for (const QString& path : files_)
    if (QFileInfo(path).isFile()) return path;
  return {};
}

void RecentFiles::add(const QString& path) {
  const QString entry = normalised(path);
  files_.removeAll(entry);
  files_.prepend(entry);
  while (files_.size() > kMax) files_.removeLast();
  store();
}

void RecentFiles::remove(const QString& path) {
  files_.removeAll(normalised(path));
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

QStringList RecentFiles::menuNames(const QStringList& paths) {
  QStringList names;
  for (const QString& path : paths) {
    const QString name = QFileInfo(path).fileName();
    QStringList others;
    for (const QString& other : paths)
      if (other != path && QFileInfo(other).fileName() == name) others << other;
    if (others.isEmpty()) {
      names << name;
      continue;
    }
    // Enough folders that no other file of the same name shows the same ones (at most the whole path).
    const int depth = static_cast<int>(QDir::cleanPath(QFileInfo(path).absolutePath()).count('/')) + 1;
    int count = 1;
    auto clashes = [&] {
      for (const QString& other : others)
        if (lastFolders(other, count) == lastFolders(path, count)) return true;
      return false;
    };
    while (count < depth && clashes()) ++count;
    names << QStringLiteral("%1 — %2").arg(name, QDir::toNativeSeparators(lastFolders(path, count)));
  }
  return names;
}

void RecentFiles::rebuildMenu() {
  if (!menu_) return;
  menu_->clear();
  const QStringList names = menuNames(files_);
  for (int i = 0; i < files_.size(); ++i) {
    const QString path = files_[i];
    QString shown = names[i];
    shown.replace(QLatin1Char('&'), QStringLiteral("&&"));  // a file name's '&' is not a mnemonic
    QAction* a = menu_->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(shown));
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
