#pragma once
/// \file
/// The list of the book's built-in examples and problems with what to watch for in each. It
/// only asks for a scene: MainWindow connects loadRequested to SceneDocument::loadScenario and
/// openFileRequested to its file dialog.

#include <QString>
#include <QWidget>

#include <vector>

#include "scenario_library.h"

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

 signals:
  /// The user chose an example: `resource` is its path, e.g. ":/scenarios/example-2.9.json".
  void loadRequested(const QString& resource);
  /// The user wants to pick a scenario file of their own.
  void openFileRequested();

 private:
  void showDescription(int row);
  void requestLoad();

  std::vector<ExampleEntry> entries_;
  QListWidget* list_{nullptr};
  QTextBrowser* description_{nullptr};
  QPushButton* loadButton_{nullptr};
  QPushButton* openFileButton_{nullptr};
};

}  // namespace redlab::gui
