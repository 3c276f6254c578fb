#pragma once
/// \file
/// The File > Open Recent list: the last kMaxEntries scene files opened or saved, newest first,
/// kept in QSettings (the application's default settings) so it survives a restart.

#include <QString>
#include <QStringList>

namespace redlab::gui {

class RecentFiles {
 public:
  static constexpr int kMaxEntries = 8;
  /// The QSettings key of the list.
  static constexpr const char* kSettingsKey = "files/recent";

  /// Reads the list from the settings.
  RecentFiles();

  /// Newest first, at most kMaxEntries absolute paths.
  const QStringList& paths() const { return paths_; }
  /// Puts `path` first (moving it if it is listed) and writes the list back.
  void add(const QString& path);
  /// Takes `path` off the list; returns false when it was not listed.
  bool remove(const QString& path);
  /// Takes off every entry that isGone() and returns those entries.
  QStringList dropMissing();
  /// Nothing is at `path` any more. A loop of symbolic links, a FIFO or a device is something:
  /// opening it says what it is instead of "no longer exists".
  static bool isGone(const QString& path);

 private:
  void save() const;

  QStringList paths_;
};

}  // namespace redlab::gui
