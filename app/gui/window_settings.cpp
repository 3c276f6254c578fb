#include "window_settings.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMainWindow>
#include <QSettings>

#include "canvas/arm_canvas.h"

namespace redlab::gui {
namespace {

// Settings keys: users' saved settings hold these names, so they never change.
constexpr const char* kGeometryKey = "window/geometry";
constexpr const char* kStateKey = "window/state";
constexpr const char* kPresentationKey = "view/presentation";
constexpr const char* kLegendKey = "view/legend";
constexpr const char* kLegendCornerKey = "view/legendCorner";
constexpr const char* kLastDirectoryKey = "files/lastDirectory";

}  // namespace

void restoreWindowSettings(QMainWindow& window, ArmCanvas& canvas, QAction& presentation,
                           const std::function<void()>& fitToScreen) {
  const QSettings settings;
  window.restoreGeometry(settings.value(kGeometryKey).toByteArray());
  fitToScreen();
  window.restoreState(settings.value(kStateKey).toByteArray());
  presentation.setChecked(settings.value(kPresentationKey, false).toBool());
  canvas.setLegendVisible(settings.value(kLegendKey, true).toBool());
  const int corner = settings.value(kLegendCornerKey, int{Qt::TopRightCorner}).toInt();
  if (corner >= Qt::TopLeftCorner && corner <= Qt::BottomRightCorner)
    canvas.setLegendCorner(static_cast<Qt::Corner>(corner));
}

void saveWindowSettings(const QMainWindow& window, const QByteArray& geometry,
                        const ArmCanvas& canvas, const QAction& presentation) {
  QSettings settings;
  settings.setValue(kGeometryKey, geometry);
  settings.setValue(kStateKey, window.saveState());
  settings.setValue(kPresentationKey, presentation.isChecked());
  settings.setValue(kLegendKey, canvas.legendVisible());
  settings.setValue(kLegendCornerKey, int{canvas.legendCorner()});
}

QString lastDirectory() {
  return QSettings().value(kLastDirectoryKey, QDir::homePath()).toString();
}

void rememberDirectory(const QString& path) {
  QSettings().setValue(kLastDirectoryKey, QFileInfo(path).absolutePath());
}

}  // namespace redlab::gui
