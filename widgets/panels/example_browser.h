#pragma once
/// \file
/// The list of the book's built-in examples and problems with what to watch for in each. It
/// only asks for a scene: MainWindow connects loadRequested to SceneDocument::loadScenario and
/// openFileRequested to its file dialog, and tells it which scene is loaded (markLoaded).
///
/// Double-click, Enter in the list, or the Load button loads the selected entry. The buttons
/// sit between the list and the description, so that they stay where they are whatever the
/// description's length or the panel's height.

#include <QString>
#include <QWidget>

#include <vector>

#include "document/scenario_library.h"

class QListWidget;
class QListWidgetItem;
class QPushButton;
class QTextBrowser;

namespace redlab::gui {

class ExampleBrowser : public QWidget {
  Q_OBJECT

 public:
  /// Lists builtInExamples() with the first entry selected.
  explicit ExampleBrowser(QWidget* parent = nullptr);

  QListWidget* list() const { return list_; }
  QPushButton* loadButton() const { return loadButton_; }
  QPushButton* openFileButton() const { return openFileButton_; }
  /// The read-only description of the selected entry.
  QTextBrowser* descriptionView() const { return description_; }
  /// The entries in the order of the list.
  const std::vector<ExampleEntry>& entries() const { return entries_; }
  /// Marks the entry whose name is `name` (a scenario's "name", e.g. "example-2.9") as the
  /// scene on screen, in bold on a tinted background, and selects it; no entry is marked when
  /// none has that name.
  void markLoaded(const QString& name);
  /// The row of the marked entry, or -1.
  int loadedRow() const { return loadedRow_; }

 signals:
  /// The user chose an example: `resource` is its path, e.g. ":/scenarios/example-2.9.json".
  void loadRequested(const QString& resource);
  /// The user wants to pick a scenario file of their own.
  void openFileRequested();

 private:
  void showDescription(int row);
  void requestLoad();
  bool eventFilter(QObject* watched, QEvent* event) override;

  std::vector<ExampleEntry> entries_;
  int loadedRow_{-1};
  QListWidget* list_{nullptr};
  QTextBrowser* description_{nullptr};
  QPushButton* loadButton_{nullptr};
  QPushButton* openFileButton_{nullptr};
};

}  // namespace redlab::gui
