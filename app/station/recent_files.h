// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The list of recently opened scenario files, newest first, at most kMax, persisted with QSettings under
// "files/recent". One entry per file: paths are compared as canonical paths (symbolic links, "..", a
// relative spelling all name the same file), also in a list stored by an older version. Fills a QMenu whose
// actions emit openRequested(path); files that share a name are told apart by their folder. GUI thread only.
#include <QObject>
#include <QStringList>

class QMenu;

namespace pdm::station {

class RecentFiles : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMax = 8;
  explicit RecentFiles(QObject* parent = nullptr);

  [[nodiscard]] QStringList files() const { return files_; }
  // The newest entry that still exists (what a restart reopens); empty when none does.
  [[nodiscard]] QString lastExisting() const;
  void add(const QString& path);
  void remove(const QString& path);
  void clear();
  // Rebuilds `menu` now and whenever the list changes.
  void attachMenu(QMenu* menu);

  // The menu's names of `paths`: the file name, and for names that occur more than once the last folders of
  // the path, as many as it takes to tell them apart ("paper-10wp.json — scenarios").
  [[nodiscard]] static QStringList menuNames(const QStringList& paths);
  // The one spelling of a path the list keeps: canonical when the file exists, else absolute and cleaned.
  [[nodiscard]] static QString normalised(const QString& path);

 signals:
  void openRequested(const QString& path);
  void changed();

 private:
  void store();
  void rebuildMenu();

  QStringList files_;
  QMenu* menu_ = nullptr;
};

}  // namespace pdm::station
