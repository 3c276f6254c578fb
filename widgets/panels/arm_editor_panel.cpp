#include "panels/arm_editor_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

#include "document/scene_document.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/arm_editing.h"
#include "redlab/text/number_format.h"
#include "redlab/text/number_parsing.h"

namespace redlab::gui {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A new joint: a revolute link of this length, with the limits a new R joint gets.
constexpr double kNewLinkLength = 0.3;
// The preset box's last item, for an arm that is none of the presets.
constexpr const char* kCustomArm = "custom";
// Characters the preset box keeps when the panel is narrow (the arm's name and an ellipsis).
constexpr int kPresetMinimumCharacters = 6;

const char* columnName(int column) {
  switch (column) {
    case ArmEditorPanel::TypeColumn:
      return "type";
    case ArmEditorPanel::LengthColumn:
      return "length";
    case ArmEditorPanel::LowerColumn:
      return "lower limit";
    case ArmEditorPanel::UpperColumn:
      return "upper limit";
    default:
      return "buffer";
  }
}

bool sameJoints(const ArmModel& a, const ArmModel& b) {
  if (a.dof() != b.dof())
    return false;
  for (int i = 0; i < a.dof(); ++i) {
    const Joint& p = a.joints[i];
    const Joint& q = b.joints[i];
    if (p.type != q.type || p.length != q.length || p.limits.has_value() != q.limits.has_value())
      return false;
    if (p.limits && (p.limits->lower != q.limits->lower || p.limits->upper != q.limits->upper ||
                     p.limits->buffer != q.limits->buffer))
      return false;
  }
  return true;
}

// A limit cell shows nothing for a missing side (an infinite bound).
QString limitText(double value) {
  return std::isfinite(value) ? QString::fromStdString(formatNumber(value)) : QString();
}

}  // namespace

ArmEditorPanel::ArmEditorPanel(SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);

  auto* presetRow = new QHBoxLayout;
  presets_ = new QComboBox;
  presets_->setObjectName("armPresets");
  for (const ArmPreset& preset : armPresets())
    presets_->addItem(QString::fromStdString(preset.title), QString::fromStdString(preset.key));
  presets_->addItem(kCustomArm, QString());
  presets_->setToolTip("The scene's arm, or \"custom\" when it is none of the presets");
  auto* usePreset = new QPushButton("Use preset");
  usePreset_ = usePreset;
  usePreset->setObjectName("usePreset");
  usePreset->setToolTip(
      "Replace this scene's arm by the preset (the scene's target, obstacles "
      "and method stay). File \u25b8 New starts a whole new scene instead.");
  // The presets' titles are long ("7R snake, equal links"): sized to them, the row alone made
  // the tab wider than the side panel of a 1024 px screen in presentation mode. The box may
  // shrink to a few characters; its list opens as wide as the titles.
  presets_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  presets_->setMinimumContentsLength(kPresetMinimumCharacters);
  presetRow->addWidget(presets_, 1);
  presetRow->addWidget(usePreset);
  layout->addLayout(presetRow);

  table_ = new QTableWidget(0, ColumnCount);
  table_->setObjectName("jointTable");
  table_->setHorizontalHeaderLabels({"Type", "Length", "Lower", "Upper", "Buffer"});
  table_->horizontalHeaderItem(LengthColumn)
      ->setToolTip("Link length (m); a P joint's link is its rail, of length l + q");
  for (int column : {LowerColumn, UpperColumn})
    table_->horizontalHeaderItem(column)->setToolTip(
        "Joint limit (rad for R, m for P); leave empty for no limit on that side");
  table_->horizontalHeaderItem(BufferColumn)
      ->setToolTip("Width of the activation buffer inside each limit (tau_i of Eq. 2.74)");
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(TypeColumn, QHeaderView::ResizeToContents);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  layout->addWidget(table_, 1);

  // Two rows of two: in one row the four buttons need more than the side panel of a 1024 px
  // screen has, and the table leaves the tab room below.
  auto* buttons = new QGridLayout;
  add_ = new QPushButton("Add");
  remove_ = new QPushButton("Remove");
  up_ = new QPushButton("Up");
  down_ = new QPushButton("Down");
  add_->setObjectName("addJoint");
  remove_->setObjectName("removeJoint");
  up_->setObjectName("jointUp");
  down_->setObjectName("jointDown");
  add_->setToolTip("Add a revolute joint after the selected one (at the end when none is)");
  buttons->addWidget(add_, 0, 0);
  buttons->addWidget(remove_, 0, 1);
  buttons->addWidget(up_, 1, 0);
  buttons->addWidget(down_, 1, 1);
  layout->addLayout(buttons);

  message_ = new QLabel;
  message_->setObjectName("armMessage");
  message_->setWordWrap(true);
  message_->setStyleSheet("QLabel { color: #b03000; font-weight: bold; }");
  message_->hide();
  layout->addWidget(message_);
  note_ = new QLabel;
  note_->setObjectName("armNote");
  note_->setWordWrap(true);
  note_->hide();
  layout->addWidget(note_);

  connect(usePreset, &QPushButton::clicked, this, &ArmEditorPanel::usePreset);
  // "custom" is no preset to use.
  connect(presets_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this] { usePreset_->setEnabled(!presets_->currentData().toString().isEmpty()); });
  connect(add_, &QPushButton::clicked, this, &ArmEditorPanel::addJoint);
  connect(remove_, &QPushButton::clicked, this, &ArmEditorPanel::removeJoint);
  connect(up_, &QPushButton::clicked, this, [this] { moveJoint(-1); });
  connect(down_, &QPushButton::clicked, this, [this] { moveJoint(1); });
  connect(table_, &QTableWidget::itemChanged, this, [this] {
    if (!refreshing_)
      requestTableArm();
  });
  connect(table_, &QTableWidget::itemSelectionChanged, this, &ArmEditorPanel::updateButtons);
  connect(&document_, &SceneDocument::sceneChanged, this, &ArmEditorPanel::refresh);
  refresh();
}

QString ArmEditorPanel::message() const {
  // isHidden(), not isVisible(): the message counts while the Arm tab is behind another.
  return message_->isHidden() ? QString() : message_->text();
}

QString ArmEditorPanel::note() const {
  return note_->isHidden() ? QString() : note_->text();
}

void ArmEditorPanel::showNote(const QString& note) {
  note_->setText(note);
  note_->setVisible(!note.isEmpty());
}

void ArmEditorPanel::showPresetOf(const ArmModel& arm) {
  const ArmPreset* preset = matchingPreset(arm);
  const int index = preset ? presets_->findData(QString::fromStdString(preset->key))
                           : presets_->findText(kCustomArm);
  presets_->setCurrentIndex(index);
}

void ArmEditorPanel::setRow(int row, const Joint& joint) {
  // The row's widgets and items are made once and then updated: the scene changes while a
  // field elsewhere loses its focus, and replacing cell widgets then pulls the focus chain
  // from under Qt.
  auto* type = qobject_cast<QComboBox*>(table_->cellWidget(row, TypeColumn));
  if (type == nullptr) {
    type = new QComboBox;
    type->addItem("R", static_cast<int>(JointType::Revolute));
    type->addItem("P", static_cast<int>(JointType::Prismatic));
    type->setToolTip("R: revolute (rotates by q_i); P: prismatic (slides by q_i)");
    connect(type, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this, type] {
      if (refreshing_)
        return;
      // The row the box stands in now (rows are refilled in place, never moved).
      for (int r = 0; r < table_->rowCount(); ++r)
        if (table_->cellWidget(r, TypeColumn) == type)
          changeType(r);
    });
    table_->setCellWidget(row, TypeColumn, type);
  }
  type->setCurrentIndex(joint.type == JointType::Revolute ? 0 : 1);
  const auto setText = [this, row](int column, const QString& text) {
    if (QTableWidgetItem* item = table_->item(row, column))
      item->setText(text);
    else
      table_->setItem(row, column, new QTableWidgetItem(text));
  };
  setText(LengthColumn, QString::fromStdString(formatNumber(joint.length)));
  setText(LowerColumn, joint.limits ? limitText(joint.limits->lower) : QString());
  setText(UpperColumn, joint.limits ? limitText(joint.limits->upper) : QString());
  setText(BufferColumn,
          joint.limits ? QString::fromStdString(formatNumber(joint.limits->buffer)) : QString());
}

void ArmEditorPanel::refresh() {
  const ArmModel& arm = document_.model();
  // Most scene changes (a method, a weight, an obstacle) leave the arm as it is.
  if (showsArm_ && sameJoints(arm, shown_))
    return;
  refreshing_ = true;
  const int selected = table_->currentRow();
  table_->setRowCount(arm.dof());
  QStringList rows;
  for (int i = 0; i < arm.dof(); ++i) {
    setRow(i, arm.joints[i]);
    rows << QString("q%1").arg(i + 1);
  }
  table_->setVerticalHeaderLabels(rows);
  if (selected >= 0 && selected < arm.dof())
    table_->selectRow(selected);
  // Here, past the test above, only when the arm changed (a load, an undo, an edit): a preset
  // picked and not yet used stays in the box while the rest of the scene changes.
  showPresetOf(arm);
  showNote({});  // it spoke of the arm before; changeType() says what a retype did after this
  shown_ = arm;
  showsArm_ = true;
  refreshing_ = false;
  updateButtons();
}

void ArmEditorPanel::updateButtons() {
  const int rows = table_->rowCount();
  const int row = table_->currentRow();
  add_->setEnabled(rows < kMaxArmJoints);
  remove_->setEnabled(rows > 1);
  up_->setEnabled(row > 0);
  down_->setEnabled(row >= 0 && row < rows - 1);
}

bool ArmEditorPanel::tableArm(ArmModel& arm, QString& problem) const {
  arm = document_.model();
  arm.joints.resize(static_cast<std::size_t>(table_->rowCount()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    Joint& joint = arm.joints[static_cast<std::size_t>(row)];
    const auto* type = qobject_cast<QComboBox*>(table_->cellWidget(row, TypeColumn));
    joint.type = type && type->currentIndex() == 1 ? JointType::Prismatic : JointType::Revolute;
    // Each cell: empty (allowed for the limits and the buffer) or a finite number.
    double values[ColumnCount] = {0.0, 0.0, -kInfinity, kInfinity, 0.0};
    bool given[ColumnCount] = {false, false, false, false, false};
    for (int column = LengthColumn; column < ColumnCount; ++column) {
      const QTableWidgetItem* item = table_->item(row, column);
      const QString text = item ? item->text().trimmed() : QString();
      if (text.isEmpty())
        continue;
      // The grammar and messages of every number field (number_parsing.h): pi/2 is a limit.
      const NumberReading reading = readNumber(text.toStdString());
      if (!reading.value) {
        problem = QString("joint %1: %2 %3")
                      .arg(row + 1)
                      .arg(columnName(column), QString::fromStdString(reading.problem));
        return false;
      }
      values[column] = *reading.value;
      given[column] = true;
    }
    if (!given[LengthColumn]) {
      problem = QString("joint %1: give a link length (m)").arg(row + 1);
      return false;
    }
    joint.length = values[LengthColumn];
    if (given[LowerColumn] || given[UpperColumn])
      joint.limits = JointLimits{values[LowerColumn], values[UpperColumn], values[BufferColumn]};
    else
      joint.limits.reset();  // no limit on either side; a buffer alone means nothing
  }
  return true;
}

bool ArmEditorPanel::readTable(ArmModel& arm) {
  QString problem;
  if (tableArm(arm, problem))
    return true;
  showResult(problem);
  return false;
}

void ArmEditorPanel::requestTableArm() {
  ArmModel arm;
  showNote({});
  if (readTable(arm))
    emit armRequested(arm);
}

void ArmEditorPanel::changeType(int row) {
  ArmModel arm;
  showNote({});
  if (!readTable(arm))
    return;
  // The table reads the joint's new type already; the change is from the other of the two.
  const JointType type = arm.joints[static_cast<std::size_t>(row)].type;
  arm.joints[static_cast<std::size_t>(row)].type =
      type == JointType::Revolute ? JointType::Prismatic : JointType::Revolute;
  // The scene's posture, sized to the table's joints should they differ from the scene's.
  Eigen::VectorXd q = document_.posture();
  if (q.size() != arm.dof())
    q = postureForArm(q, arm);
  const JointTypeChange change = changeJointType(arm, q, row, type);
  emit armRequested(change.arm);
  if (message().isEmpty())
    showNote(QString::fromStdString(change.note));
}

void ArmEditorPanel::showResult(const QString& problem) {
  message_->setText(problem);
  message_->setVisible(!problem.isEmpty());
  // A refused arm stays in the table, so that the typing can be fixed; a taken one is shown
  // as the document has it.
  if (problem.isEmpty()) {
    showsArm_ = false;  // show the document's arm even where the typing differs from it
    refresh();
  }
}

void ArmEditorPanel::addJoint() {
  ArmModel arm;
  showNote({});
  if (!readTable(arm))
    return;
  const int row = table_->currentRow();
  const auto at = row >= 0 ? arm.joints.begin() + row + 1 : arm.joints.end();
  arm.joints.insert(
      at, Joint{JointType::Revolute, kNewLinkLength, defaultJointLimits(JointType::Revolute)});
  emit armRequested(arm);
}

void ArmEditorPanel::removeJoint() {
  ArmModel arm;
  showNote({});
  if (!readTable(arm))
    return;
  const int row = table_->currentRow() >= 0 ? table_->currentRow() : arm.dof() - 1;
  arm.joints.erase(arm.joints.begin() + row);
  emit armRequested(arm);
}

void ArmEditorPanel::moveJoint(int offset) {
  ArmModel arm;
  showNote({});
  if (!readTable(arm))
    return;
  const int row = table_->currentRow();
  const int other = row + offset;
  if (row < 0 || other < 0 || other >= arm.dof())
    return;
  std::swap(arm.joints[static_cast<std::size_t>(row)], arm.joints[static_cast<std::size_t>(other)]);
  emit armRequested(arm);
  if (message().isEmpty())
    table_->selectRow(other);
}

void ArmEditorPanel::usePreset() {
  showNote({});
  const QString key = presets_->currentData().toString();
  for (const ArmPreset& preset : armPresets())
    if (QString::fromStdString(preset.key) == key)
      emit armRequested(preset.arm);
}

}  // namespace redlab::gui
