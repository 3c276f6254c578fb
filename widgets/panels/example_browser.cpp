#include "panels/example_browser.h"

#include <QHBoxLayout>
#include <QKeyEvent>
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

}  // namespace

ExampleBrowser::ExampleBrowser(QWidget* parent) : QWidget(parent), entries_(builtInExamples()) {
  list_ = new QListWidget(this);
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  // Titles are long ("Example 2.7: joint limit by inequality constraints ..."): wrap them
  // rather than hide their ends behind a horizontal scroll bar.
  list_->setWordWrap(true);
  list_->setResizeMode(QListView::Adjust);
  list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  list_->setSpacing(2);
  for (const ExampleEntry& entry : entries_) {
    auto* item = new QListWidgetItem(entry.title, list_);
    item->setToolTip(entry.name);
    item->setData(Qt::UserRole, entry.resource);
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
  layout->addWidget(list_, 3);
  layout->addLayout(buttons);
  layout->addWidget(description_, 2);

  connect(list_, &QListWidget::currentRowChanged, this, &ExampleBrowser::showDescription);
  connect(list_, &QListWidget::itemDoubleClicked, this,
          [this](QListWidgetItem*) { requestLoad(); });
  connect(loadButton_, &QPushButton::clicked, this, &ExampleBrowser::requestLoad);
  connect(openFileButton_, &QPushButton::clicked, this, &ExampleBrowser::openFileRequested);

  if (!entries_.empty())
    list_->setCurrentRow(0);
  else
    showDescription(-1);
}

void ExampleBrowser::showDescription(int row) {
  const bool valid = row >= 0 && row < static_cast<int>(entries_.size());
  loadButton_->setEnabled(valid);
  if (!valid) {
    description_->setPlainText(tr("No built-in example is available."));
    return;
  }
  const ExampleEntry& entry = entries_[row];
  description_->setHtml(QString("<h3>%1</h3><p><b>%2</b> %3</p>")
                            .arg(entry.title.toHtmlEscaped(), tr("What to watch for:"),
                                 entry.description.toHtmlEscaped()));
}

void ExampleBrowser::markLoaded(const QString& name) {
  int row = -1;
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i)
    if (entries_[i].name == name)
      row = i;
  if (row == loadedRow_)
    return;
  for (int i : {loadedRow_, row}) {
    if (i < 0)
      continue;
    QListWidgetItem* item = list_->item(i);
    const bool loaded = i == row;
    QFont font = item->font();
    font.setBold(loaded);
    item->setFont(font);
    item->setBackground(loaded ? QBrush(loadedTint()) : QBrush());
    item->setToolTip(loaded ? entries_[i].name + " (on screen)" : entries_[i].name);
  }
  loadedRow_ = row;
  // A scene loaded from elsewhere (a file, the command line, undo) shows up in the list, with
  // what to watch for in it.
  if (row >= 0) {
    list_->setCurrentRow(row);
    list_->scrollToItem(list_->item(row));
  }
}

bool ExampleBrowser::eventFilter(QObject* watched, QEvent* event) {
  if (watched == list_ && event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key == Qt::Key_Return || key == Qt::Key_Enter) {
      requestLoad();
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

void ExampleBrowser::requestLoad() {
  const int row = list_->currentRow();
  if (row >= 0 && row < static_cast<int>(entries_.size()))
    emit loadRequested(entries_[row].resource);
}

}  // namespace redlab::gui
