#include "panels/example_browser.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <algorithm>

#include "canvas/canvas_style.h"

namespace redlab::gui {
namespace {

// Large enough to read from the back of a classroom when the browser is projected.
constexpr int kFontPoints = 13;
// Where an item keeps the index of its entry in entries_ (-1 for a group's heading).
constexpr int kEntryRole = Qt::UserRole + 1;

void enlargeFont(QWidget* widget) {
  QFont font = widget->font();
  font.setPointSize(std::max(font.pointSize(), kFontPoints));
  widget->setFont(font);
}

// The loaded entry's background: a light tint of the canvas's arm blue.
QColor loadedTint() {
  QColor tint = style::kBlue;
  tint.setAlpha(45);
  return tint;
}

// The entries in list order: by group, each group in the files' order.
std::vector<ExampleEntry> groupedEntries() {
  std::vector<ExampleEntry> entries = builtInExamples();
  std::stable_sort(entries.begin(), entries.end(),
                   [](const ExampleEntry& a, const ExampleEntry& b) { return a.group < b.group; });
  return entries;
}

// A group's heading: not selectable and not enabled, so that clicks and the arrow keys pass
// it by; drawn in the text colour, not greyed out.
QListWidgetItem* headingItem(ScenarioGroup group, QListWidget* list) {
  auto* item = new QListWidgetItem(QString::fromUtf8(scenarioGroupTitle(group)), list);
  item->setFlags(Qt::NoItemFlags);
  item->setData(kEntryRole, -1);
  QFont font = item->font();
  font.setBold(true);
  font.setCapitalization(QFont::SmallCaps);
  item->setFont(font);
  item->setForeground(list->palette().brush(QPalette::Active, QPalette::WindowText));
  return item;
}

}  // namespace

ExampleBrowser::ExampleBrowser(QWidget* parent) : QWidget(parent), entries_(groupedEntries()) {
  filter_ = new QLineEdit(this);
  filter_->setObjectName("exampleFilter");
  filter_->setPlaceholderText(tr("Filter by name or title"));
  filter_->setClearButtonEnabled(true);
  filter_->setToolTip(tr("Keeps the entries whose name or title holds this text; Esc clears it"));
  filter_->installEventFilter(this);  // Esc, Down and Enter

  list_ = new QListWidget(this);
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  // Titles are long ("Example 2.7: joint limit by inequality constraints ..."): wrap them
  // rather than hide their ends behind a horizontal scroll bar.
  list_->setWordWrap(true);
  list_->setResizeMode(QListView::Adjust);
  list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  list_->setSpacing(2);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const ExampleEntry& entry = entries_[i];
    if (i == 0 || entries_[i - 1].group != entry.group)
      headingItem(entry.group, list_);
    auto* item = new QListWidgetItem(entry.title, list_);
    item->setToolTip(entry.name);
    item->setData(Qt::UserRole, entry.resource);
    item->setData(kEntryRole, static_cast<int>(i));
  }
  list_->installEventFilter(this);  // Enter loads

  description_ = new QTextBrowser(this);
  description_->setReadOnly(true);
  description_->setOpenLinks(false);

  loadButton_ = new QPushButton(tr("Load"), this);
  loadButton_->setDefault(true);
  openFileButton_ = new QPushButton(tr("Open file\u2026"), this);
  // The children inherit the font.
  enlargeFont(this);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(loadButton_);
  buttons->addStretch(1);
  buttons->addWidget(openFileButton_);
  // The buttons right under the list: next to what they act on, and at a place that neither
  // the description's length nor a short panel moves.
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(filter_);
  layout->addWidget(list_, 3);
  layout->addLayout(buttons);
  layout->addWidget(description_, 2);

  connect(filter_, &QLineEdit::textChanged, this, &ExampleBrowser::applyFilter);
  connect(list_, &QListWidget::currentRowChanged, this, &ExampleBrowser::showDescription);
  connect(list_, &QListWidget::itemDoubleClicked, this,
          [this](QListWidgetItem*) { requestLoad(); });
  connect(loadButton_, &QPushButton::clicked, this, &ExampleBrowser::requestLoad);
  connect(openFileButton_, &QPushButton::clicked, this, &ExampleBrowser::openFileRequested);

  const int first = firstShownEntry();
  if (first >= 0)
    list_->setCurrentRow(first);
  else
    showDescription(-1);
}

int ExampleBrowser::rowOf(const QString& name) const {
  for (int row = 0; row < list_->count(); ++row)
    if (const ExampleEntry* entry = entryAt(row); entry && entry->name == name)
      return row;
  return -1;
}

const ExampleEntry* ExampleBrowser::entryAt(int row) const {
  const QListWidgetItem* item = row >= 0 ? list_->item(row) : nullptr;
  if (item == nullptr)
    return nullptr;
  const int index = item->data(kEntryRole).toInt();
  return index >= 0 && index < static_cast<int>(entries_.size()) ? &entries_[index] : nullptr;
}

int ExampleBrowser::firstShownEntry() const {
  for (int row = 0; row < list_->count(); ++row)
    if (entryAt(row) && !list_->isRowHidden(row))
      return row;
  return -1;
}

void ExampleBrowser::showDescription(int row) {
  const ExampleEntry* entry = list_->isRowHidden(row) ? nullptr : entryAt(row);
  loadButton_->setEnabled(entry != nullptr);
  const QString watch = tr("What to watch for:");
  if (entry != nullptr) {
    // The entry on screen is described as the scene has it, which is the file's text unless
    // the scene came from a file of the user's with the same name.
    const bool onScreen = row == loadedRow_;
    description_->setHtml(
        QString("<h3>%1</h3><p><b>%2</b> %3</p>")
            .arg((onScreen ? loadedTitle_ : entry->title).toHtmlEscaped(), watch,
                 (onScreen ? loadedDescription_ : entry->description).toHtmlEscaped()));
    return;
  }
  if (!loadedTitle_.isEmpty() || !loadedDescription_.isEmpty()) {
    description_->setHtml(QString("<h3>%1 %2</h3><p>%3</p>")
                              .arg(tr("On screen:"), loadedTitle_.toHtmlEscaped(),
                                   loadedDescription_.toHtmlEscaped()));
    return;
  }
  description_->setPlainText(entries_.empty() ? tr("No built-in example is available.")
                                              : tr("Select an example to see what it shows."));
}

void ExampleBrowser::markLoaded(const Scenario& scene) {
  const QString name = QString::fromStdString(scene.name);
  const QString title = QString::fromStdString(scene.title);
  const QString description = QString::fromStdString(scene.description);
  // Called on every change of the scene: only another scene moves the selection, so that a
  // student browsing the list while editing keeps what they selected.
  if (name == loadedName_ && title == loadedTitle_ && description == loadedDescription_)
    return;
  loadedName_ = name;
  loadedTitle_ = title;
  loadedDescription_ = description;
  const int row = rowOf(name);
  for (int i : {loadedRow_, row}) {
    const ExampleEntry* entry = entryAt(i);
    if (entry == nullptr)
      continue;
    QListWidgetItem* item = list_->item(i);
    const bool loaded = i == row;
    QFont font = item->font();
    font.setBold(loaded);
    item->setFont(font);
    item->setBackground(loaded ? QBrush(loadedTint()) : QBrush());
    item->setToolTip(loaded ? entry->name + " (on screen)" : entry->name);
  }
  loadedRow_ = row;
  // A scene loaded from elsewhere (a file, the command line, undo) shows up in the list, with
  // what to watch for in it; one that is none of the entries (or one the filter hides) leaves
  // nothing selected, so that no other entry's description stands beside it.
  const int selected = row >= 0 && !list_->isRowHidden(row) ? row : -1;
  if (selected >= 0)
    list_->scrollToItem(list_->item(selected));
  if (list_->currentRow() != selected)
    list_->setCurrentRow(selected);
  else
    showDescription(selected);  // the same row, a scene of new text
}

void ExampleBrowser::applyFilter(const QString& text) {
  const QString wanted = text.trimmed();
  int heading = -1;
  bool groupShown = false;
  for (int row = 0; row <= list_->count(); ++row) {
    const ExampleEntry* entry = entryAt(row);
    if (entry == nullptr) {
      // A heading, or the end: the group before it is shown when one of its entries is.
      if (heading >= 0)
        list_->setRowHidden(heading, !groupShown);
      heading = row;
      groupShown = false;
      continue;
    }
    const bool shown = wanted.isEmpty() || entry->name.contains(wanted, Qt::CaseInsensitive) ||
                       entry->title.contains(wanted, Qt::CaseInsensitive);
    list_->setRowHidden(row, !shown);
    groupShown = groupShown || shown;
  }
  // The selection stays while it is shown; else the first match is selected (Enter loads it),
  // or nothing when none matches.
  const int current = list_->currentRow();
  if (current < 0 || list_->isRowHidden(current))
    list_->setCurrentRow(firstShownEntry());
}

bool ExampleBrowser::eventFilter(QObject* watched, QEvent* event) {
  if (watched == filter_ && event->type() == QEvent::ShortcutOverride) {
    // Esc clears the filter, even where the window has a use for it. Letters, digits and the
    // space are the line edit's already, before any single-key shortcut of the window.
    if (static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
      event->accept();
      return true;
    }
  }
  if (event->type() != QEvent::KeyPress)
    return QWidget::eventFilter(watched, event);
  const int key = static_cast<QKeyEvent*>(event)->key();
  const bool enter = key == Qt::Key_Return || key == Qt::Key_Enter;
  if (watched == filter_) {
    if (key == Qt::Key_Escape) {
      filter_->clear();
      return true;
    }
    if (key == Qt::Key_Down) {
      list_->setFocus(Qt::TabFocusReason);
      return true;
    }
  }
  if ((watched == list_ || watched == filter_) && enter) {
    requestLoad();
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void ExampleBrowser::requestLoad() {
  const int row = list_->currentRow();
  const ExampleEntry* entry = list_->isRowHidden(row) ? nullptr : entryAt(row);
  if (entry != nullptr)
    emit loadRequested(entry->resource);
}

}  // namespace redlab::gui
