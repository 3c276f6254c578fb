#pragma once
/// \file
/// The list of the book's built-in examples and problems with what to watch for in each. It
/// only asks for a scene: MainWindow connects loadRequested to SceneDocument::loadScenario and
/// openFileRequested to its file dialog, and tells it which scene is loaded (markLoaded).
///
/// The entries stand in groups (scenario_group.h), each under a heading that cannot be
/// selected; a filter box above the list keeps the entries whose name or title holds what is
/// typed (Esc clears it, Down goes to the list, Enter loads the selected entry). The
/// description below always belongs to the selection, and with no selection to the scene on
/// screen: never to a scene that was loaded before.
///
/// Double-click, Enter in the list, or the Load button loads the selected entry. The buttons
/// sit between the list and the description, so that they stay where they are whatever the
/// description's length or the panel's height.

#include <QString>
#include <QWidget>

#include <vector>

#include "document/scenario_library.h"

class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QPushButton;
class QTextBrowser;

namespace redlab::gui {

class ExampleBrowser : public QWidget {
  Q_OBJECT

 public:
  /// Lists builtInExamples() by group with the first entry selected.
  explicit ExampleBrowser(QWidget* parent = nullptr);

  QLineEdit* filterField() const { return filter_; }
  QListWidget* list() const { return list_; }
  QPushButton* loadButton() const { return loadButton_; }
  QPushButton* openFileButton() const { return openFileButton_; }
  /// The read-only description of the selected entry (or of the scene on screen).
  QTextBrowser* descriptionView() const { return description_; }
  /// The entries, in the order of the list (by group).
  const std::vector<ExampleEntry>& entries() const { return entries_; }
  /// The list row of the entry whose name is `name`, or -1.
  int rowOf(const QString& name) const;
  /// The entry in list row `row`, or nullptr for a group's heading or a row that is not there.
  const ExampleEntry* entryAt(int row) const;
  /// Marks the entry named as `scene` is ("example-2.9") as the scene on screen, in bold on a
  /// tinted background, and selects it; a scene that is none of the entries is marked nowhere,
  /// the selection is cleared, and the description is that scene's own.
  void markLoaded(const Scenario& scene);
  /// The list row of the marked entry, or -1.
  int loadedRow() const { return loadedRow_; }

 signals:
  /// The user chose an example: `resource` is its path, e.g. ":/scenarios/example-2.9.json".
  void loadRequested(const QString& resource);
  /// The user wants to pick a scenario file of their own.
  void openFileRequested();

 private:
  void showDescription(int row);
  void requestLoad();
  /// Shows the entries whose name or title holds `text` (all when it is empty), and the
  /// headings of the groups that keep one.
  void applyFilter(const QString& text);
  /// The first row the filter shows an entry in, or -1.
  int firstShownEntry() const;
  bool eventFilter(QObject* watched, QEvent* event) override;

  std::vector<ExampleEntry> entries_;
  int loadedRow_{-1};
  /// The scene on screen, as markLoaded() last heard of it.
  QString loadedName_;
  QString loadedTitle_;
  QString loadedDescription_;
  QLineEdit* filter_{nullptr};
  QListWidget* list_{nullptr};
  QTextBrowser* description_{nullptr};
  QPushButton* loadButton_{nullptr};
  QPushButton* openFileButton_{nullptr};
};

}  // namespace redlab::gui
