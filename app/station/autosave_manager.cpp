// SPDX-License-Identifier: GPL-3.0-or-later
#include "autosave_manager.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QUuid>

#include "io/scenario_io.h"

namespace pdm::station {
namespace {

QString sourceFileOf(const QString& autosave) {
  return autosave + QStringLiteral(".source");
}

}  // namespace

AutosaveManager::AutosaveManager(Document* doc, QObject* parent) : QObject(parent), doc_(doc) {
  QDir().mkpath(directory());
  path_ = QDir(directory())
              .filePath(QStringLiteral("autosave-%1.json").arg(QUuid::createUuid().toString(QUuid::Id128)));
  lock_ = std::make_unique<QLockFile>(path_ + QStringLiteral(".lock"));
  lock_->setStaleLockTime(0);
  lock_->tryLock(0);
  timer_.setSingleShot(false);
  connect(&timer_, &QTimer::timeout, this, &AutosaveManager::saveNow);
  connect(doc_, &Document::modifiedChanged, this, &AutosaveManager::onModifiedChanged);
  setInterval(60);
}

AutosaveManager::~AutosaveManager() {
  discard();
}

void AutosaveManager::setInterval(int seconds) {
  timer_.stop();
  if (seconds <= 0) return;
  timer_.setInterval(seconds * 1000);
  timer_.start();
}

QString AutosaveManager::directory() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("autosave"));
}

bool AutosaveManager::saveNow() {
  if (!doc_->isModified()) return false;
  // The vehicle goes inline, so the recovery file loads wherever the original lives.
  Scenario s = doc_->scenario();
  if (s.vehicle_ref.find('/') != std::string::npos || s.vehicle_ref.ends_with(".json")) s.vehicle_ref.clear();
  try {
    saveScenarioFile(s, path_.toStdString());
  } catch (const FileError&) {
    return false;
  }
  QFile source(sourceFileOf(path_));
  if (source.open(QIODevice::WriteOnly | QIODevice::Truncate)) source.write(doc_->filePath().toUtf8());
  return true;
}

void AutosaveManager::discard() {
  QFile::remove(path_);
  QFile::remove(sourceFileOf(path_));
}

std::vector<AutosaveManager::Recovery> AutosaveManager::recoverable() {
  std::vector<Recovery> out;
  const QDir dir(directory());
  for (const QFileInfo& info :
       dir.entryInfoList({QStringLiteral("autosave-*.json")}, QDir::Files, QDir::Time)) {
    QLockFile lock(info.absoluteFilePath() + QStringLiteral(".lock"));
    if (!lock.tryLock(0)) continue;  // a running station's own file
    lock.unlock();
    Recovery r{info.absoluteFilePath(), {}, info.lastModified()};
    QFile source(sourceFileOf(r.autosave_path));
    if (source.open(QIODevice::ReadOnly)) r.original_path = QString::fromUtf8(source.readAll());
    out.push_back(r);
  }
  return out;
}

void AutosaveManager::removeRecovery(const Recovery& r) {
  QFile::remove(r.autosave_path);
  QFile::remove(sourceFileOf(r.autosave_path));
  QFile::remove(r.autosave_path + QStringLiteral(".lock"));
}

void AutosaveManager::onModifiedChanged(bool modified) {
  if (!modified) discard();
}

}  // namespace pdm::station
