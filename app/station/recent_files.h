// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The list of recently opened scenario files, newest first, at most kMax, persisted with QSettings under
// "files/recent". Fills a QMenu whose actions emit openRequested(path). GUI thread only.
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
  void add(const QString& path);
  void remove(const QString& path);
  void clear();
  // Rebuilds `menu` now and whenever the list changes.
  void attachMenu(QMenu* menu);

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
