#include "document/recent_files.h"

#include <QFile>
#include <QFileInfo>
#include <QSettings>

#include "redlab/scenario/scenario.h"

namespace redlab::gui {
namespace {

// One file under two spellings (relative, with "..") must not take two entries.
QString canonical(const QString& path) {
  return QFileInfo(path).absoluteFilePath();
}

}  // namespace

RecentFiles::RecentFiles() {
  const QStringList stored = QSettings().value(kSettingsKey).toStringList();
  for (const QString& path : stored)
    if (!path.isEmpty() && !paths_.contains(canonical(path)) && paths_.size() < kMaxEntries)
      paths_.append(canonical(path));
}

void RecentFiles::add(const QString& path) {
  const QString entry = canonical(path);
  paths_.removeAll(entry);
  paths_.prepend(entry);
  while (paths_.size() > kMaxEntries)
    paths_.removeLast();
  save();
}

bool RecentFiles::remove(const QString& path) {
  const bool removed = paths_.removeAll(canonical(path)) > 0;
  if (removed)
    save();
  return removed;
}

bool RecentFiles::isGone(const QString& path) {
  // QFileInfo::exists() follows links, so it is false for a loop of them too; the core's check
  // tells such a loop (which stays, and says what it is when opened) from nothing at all.
  return !QFileInfo::exists(path) && !fileKindProblem(QFile::encodeName(path).toStdString());
}

QStringList RecentFiles::dropMissing() {
  QStringList missing;
  for (const QString& path : paths_)
    if (isGone(path))
      missing.append(path);
  for (const QString& path : missing)
    paths_.removeAll(path);
  if (!missing.isEmpty())
    save();
  return missing;
}

void RecentFiles::save() const {
  QSettings().setValue(kSettingsKey, paths_);
}

}  // namespace redlab::gui
