// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Crash recovery: while the document has unsaved changes, writes it every interval to a recovery file in
// the application's data directory (QStandardPaths::AppDataLocation/autosave), held by a QLockFile so that
// another running station never takes it for a crashed one; removes it once the document is saved or
// closed cleanly. recoverable() lists the files left by stations that are no longer running.
// GUI thread only; does not own the document.
#include <QDateTime>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <vector>

#include "document.h"

namespace pdm::station {

class AutosaveManager : public QObject {
  Q_OBJECT

 public:
  struct Recovery {
    QString autosave_path;  // the recovery file
    QString original_path;  // the file the changes belong to ("" for a new document)
    QDateTime saved_at;
  };

  AutosaveManager(Document* doc, QObject* parent = nullptr);
  ~AutosaveManager() override;  // a clean exit leaves no recovery file

  void setInterval(int seconds);  // 0 turns autosave off
  [[nodiscard]] static QString directory();
  [[nodiscard]] QString filePath() const { return path_; }
  // Writes the recovery file now (when the document is modified); returns whether one was written.
  bool saveNow();
  void discard();

  [[nodiscard]] static std::vector<Recovery> recoverable();
  // Deletes a recovery file (after it was restored or declined).
  static void removeRecovery(const Recovery& r);

 private:
  void onModifiedChanged(bool modified);

  Document* doc_;
  QTimer timer_;
  QString path_;
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace pdm::station
