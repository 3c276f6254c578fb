#include "file_actions.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QUndoStack>

#include "controls/status_label.h"
#include "document/recent_files.h"
#include "document/scene_document.h"
#include "document/scene_files.h"
#include "document/scene_undo.h"
#include "plots/plot_panel.h"
#include "redlab/scenario/scenario_copy.h"
#include "redlab/session/arm_editing.h"
#include "window_messages.h"
#include "window_settings.h"

namespace redlab::gui {
namespace {

QString withSuffix(const QString& path, const QString& suffix) {
  return QFileInfo(path).suffix().isEmpty() ? path + "." + suffix : path;
}

}  // namespace

FileActions::FileActions(QMainWindow& window, SceneDocument& document, SceneUndo& undo,
                         StatusLabel& status, PlotPanel& plots)
    : QObject(&window),
      window_(window),
      document_(document),
      undo_(undo),
      status_(status),
      plots_(plots),
      recent_(std::make_unique<RecentFiles>()) {
  connect(&undo_.stack(), &QUndoStack::cleanChanged, this, &FileActions::updateTitle);
  updateTitle();
}

FileActions::~FileActions() = default;

void FileActions::setRecentMenu(QMenu* menu) {
  recentMenu_ = menu;
  // Checked each time the menu opens, so a file deleted meanwhile is never offered.
  connect(recentMenu_, &QMenu::aboutToShow, this, &FileActions::rebuildRecentMenu);
  rebuildRecentMenu();
}

void FileActions::rebuildRecentMenu() {
  const QStringList missing = recent_->dropMissing();
  if (!missing.isEmpty())
    status_.showText("Taken off the recent files, no longer there: " +
                     QDir::toNativeSeparators(missing.join(", ")).toHtmlEscaped());
  if (recentMenu_ == nullptr)
    return;
  recentMenu_->clear();
  int number = 0;
  for (const QString& path : recent_->paths()) {
    const QFileInfo info(path);
    const QString text = QString("&%1 %2  (%3)")
                             .arg(++number)
                             .arg(info.fileName(), QDir::toNativeSeparators(info.absolutePath()));
    recentMenu_->addAction(text, this, [this, path] { openRecentFile(path); });
  }
  recentMenu_->setEnabled(!recent_->paths().isEmpty());
}

QString FileActions::openScenario(const QString& path) {
  if (!settleUnsavedChanges("opening another scene"))
    return {};
  return loadScenario(path);
}

QString FileActions::loadScenario(const QString& path) {
  const QString problem = document_.loadScenarioFile(path);
  if (problem.isEmpty()) {
    // A built-in example is kept as it was opened, for the copy that Save writes.
    if (path.startsWith(':'))
      example_ = document_.scenario();
    else
      example_.reset();
    rememberLoadedScene();
    adoptFile(path);
    emit sceneLoaded();
  }
  return problem;
}

void FileActions::chooseAndOpen() {
  // Any name is accepted and the reader says what is wrong with it: the dialog's own check
  // calls a loop of symbolic links "File not found", where the core says what it is.
  QFileDialog dialog(&window_, "Open scenario", lastDirectory(), "Scenarios (*.json)");
  dialog.setAcceptMode(QFileDialog::AcceptOpen);
  dialog.setFileMode(QFileDialog::AnyFile);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
    return;
  openScenario(dialog.selectedFiles().front());
}

QString FileActions::newScene(const QString& key) {
  for (const ArmPreset& preset : armPresets()) {
    if (QString::fromStdString(preset.key) != key)
      continue;
    if (!settleUnsavedChanges("starting a new scene"))
      return {};
    const QString problem = document_.loadScenario(newScenario(preset));
    if (!problem.isEmpty())
      return problem;
    example_.reset();
    rememberLoadedScene();
    // Not written anywhere yet: Save asks for a file. Nothing in it is lost by replacing it
    // (what it replaced was settled above), so it is clean until it is edited.
    currentFile_.clear();
    undo_.stack().setClean();
    updateTitle();
    emit sceneLoaded();
    return QString();
  }
  return "no preset arm named " + key;
}

QStringList FileActions::recentFiles() const {
  return recent_->paths();
}

bool FileActions::openRecentFile(const QString& path) {
  if (RecentFiles::isGone(path)) {
    recent_->remove(path);
    rebuildRecentMenu();
    showFileProblem("Open recent",
                    QString("%1 no longer exists, so it was taken off the recent files.")
                        .arg(QDir::toNativeSeparators(path)));
    return false;
  }
  if (!settleUnsavedChanges("opening another scene"))
    return false;
  // The document reports a file it cannot read in the status line and keeps the scene.
  return loadScenario(path).isEmpty();
}

void FileActions::adoptFile(const QString& path) {
  // A built-in example (":/scenarios/...") cannot be written back: Save asks for a file.
  if (path.startsWith(':')) {
    currentFile_.clear();
  } else {
    currentFile_ = QFileInfo(path).absoluteFilePath();
    recent_->add(currentFile_);
    rebuildRecentMenu();
    rememberDirectory(currentFile_);
  }
  undo_.stack().setClean();
  updateTitle();
}

void FileActions::save() {
  if (currentFile_.isEmpty())
    chooseAndSave();
  else
    saveScenarioAs(currentFile_);
}

void FileActions::chooseAndSave() {
  const QString suggested =
      currentFile_.isEmpty()
          ? lastDirectory() + "/" + QString::fromStdString(document_.scenario().name) + ".json"
          : currentFile_;
  const QString path =
      QFileDialog::getSaveFileName(&window_, "Save scene", suggested, "Scenarios (*.json)");
  if (!path.isEmpty())
    saveScenarioAs(withSuffix(path, "json"));
}

bool FileActions::saveScenarioAs(const QString& path) {
  Scenario scene = document_.currentScenario();
  // A changed example saved as it is would pass for the example: same name, title and a
  // 4-joint arm still called "PRR".
  if (example_)
    scene = copyOfExample(scene, *example_, QFileInfo(path).completeBaseName().toStdString());
  QString problem = writeScenarioFile(scene, path);
  if (!problem.isEmpty())
    problem += "\nThe scene is still open; save it elsewhere.";
  if (!reportWrite("Save scene", problem, "Saved", path))
    return false;
  adoptFile(path);
  return true;
}

bool FileActions::exportTrajectory(const QString& path) {
  return reportWrite("Export trajectory", writeTrajectoryCsvFile(document_, path),
                     "Trajectory written to", path);
}

void FileActions::chooseAndExportTrajectory() {
  const QString path = QFileDialog::getSaveFileName(
      &window_, "Export trajectory", lastDirectory() + "/trajectory.csv", "CSV (*.csv)");
  if (!path.isEmpty())
    exportTrajectory(withSuffix(path, "csv"));
}

bool FileActions::exportCurrentPlot(const QString& path) {
  return reportWrite("Export plot", plots_.exportShownPlot(path), "Plot written to", path);
}

void FileActions::chooseAndExportPlot() {
  QString filter = "PNG image (*.png)";
  const QString path =
      QFileDialog::getSaveFileName(&window_, "Export plot", lastDirectory() + "/plot.png",
                                   "PNG image (*.png);;PDF document (*.pdf)", &filter);
  if (!path.isEmpty())
    exportCurrentPlot(withSuffix(path, filter.startsWith("PDF") ? "pdf" : "png"));
}

bool FileActions::reportWrite(const QString& title, const QString& problem, const QString& done,
                              const QString& path) {
  if (!problem.isEmpty()) {
    showFileProblem(title, problem);
    return false;
  }
  rememberDirectory(path);
  status_.showText(done + " " + QDir::toNativeSeparators(path).toHtmlEscaped());
  return true;
}

void FileActions::showFileProblem(const QString& title, const QString& problem) {
  openWarning(window_, "fileProblem", title, problem);
}

void FileActions::updateTitle() {
  const QString name = currentFile_.isEmpty() ? QString() : QFileInfo(currentFile_).fileName();
  window_.setWindowTitle(name.isEmpty() ? "Redundancy Lab[*]" : name + "[*] — Redundancy Lab");
  window_.setWindowModified(!undo_.stack().isClean());
}

void FileActions::rememberLoadedScene() {
  loadedScene_ = document_.snapshot();
}

QString FileActions::resetToLoadedScene() {
  if (sameSnapshot(document_.snapshot(), loadedScene_)) {
    status_.showText("The scene is already as it was loaded.");
    return {};
  }
  // The reload is one LoadScene edit; the macro gives its undo step the menu's name.
  QUndoStack& stack = undo_.stack();
  stack.beginMacro("Reset to the example");
  const QString problem = document_.loadScenario(loadedScene_.scenario);
  stack.endMacro();
  if (problem.isEmpty())
    emit sceneLoaded();
  return problem;
}

bool FileActions::hasUnsavedChanges() const {
  return !undo_.stack().isClean();
}

bool FileActions::settleUnsavedChanges(const QString& before) {
  if (!hasUnsavedChanges())
    return true;
  QMessageBox::StandardButton answer = QMessageBox::Cancel;
  if (question_) {
    answer = question_();
  } else {
    const QString name =
        currentFile_.isEmpty() ? QString("The scene") : QFileInfo(currentFile_).fileName();
    QMessageBox box(QMessageBox::Warning, "Unsaved changes",
                    name + " has changes that are not saved. Save them before " + before + "?",
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, &window_);
    box.setObjectName("unsavedChanges");
    box.setDefaultButton(QMessageBox::Save);
    box.setEscapeButton(QMessageBox::Cancel);
    answer = static_cast<QMessageBox::StandardButton>(box.exec());
  }
  if (answer == QMessageBox::Discard)
    return true;
  if (answer != QMessageBox::Save)
    return false;
  save();
  // A Save As dialog cancelled, or a write that failed (its message box is open): stay.
  return !hasUnsavedChanges();
}

}  // namespace redlab::gui
