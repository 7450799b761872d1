// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// New, open, save, save-as and import of a ground-station mission for the Document: loading goes through the core loader and a file with
// problems is refused with a dialog that lists every problem (the current document stays); saving is atomic
// (saveScenarioFile). Asks before unsaved changes would be lost, and keeps the recent-files list. With
// interactive off (tests, offscreen mode) no dialog is shown: outcomes are only signalled.
// GUI thread only; does not own the document.
#include <QObject>
#include <QString>
#include <QStringList>

#include "document.h"

class QWidget;

namespace pdm::station {

class RecentFiles;

class FileController : public QObject {
  Q_OBJECT

 public:
  FileController(Document* doc, RecentFiles* recent, QWidget* dialog_parent, QObject* parent = nullptr);

  void setInteractive(bool interactive) { interactive_ = interactive; }
  // True when the document may be replaced: no unsaved changes, or the user saved or discarded them.
  bool maybeSave();

 public slots:
  bool newDocument();
  bool open();  // asks for a file
  bool openFile(const QString& path);
  // Opens the bundled example (a file of the installation or of the source tree) as a new, untitled
  // mission: Save asks where, so the example is never overwritten, and it does not join Open Recent.
  bool openExample(const QString& path);
  bool importMission();  // asks about unsaved changes, then for a .plan / .waypoints file
  // Makes the document's scenario from a mission file as `pdm import` does (core importMissionFile); a file
  // with problems is refused and the document stays. The new document has no file name and is modified.
  bool importMissionFile(const QString& path);
  bool save();
  bool saveAs();
  bool saveTo(const QString& path);

 signals:
  void loaded(const QString& path);
  void loadFailed(const QString& path, const QStringList& problems);
  void saved(const QString& path);
  void saveFailed(const QString& path, const QString& reason);
  void message(const QString& text);

 private:
  [[nodiscard]] QString startDirectory() const;
  void reportLoadFailure(const QString& path, const QString& title, QStringList problems);

  Document* doc_;
  RecentFiles* recent_;
  QWidget* dialog_parent_;
  bool interactive_ = true;
};

}  // namespace pdm::station
