#include "panels/exercise_box.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QVBoxLayout>

#include <exception>
#include <string>
#include <vector>

#include "controls/number_list.h"
#include "panels/matrix_text_view.h"
#include "redlab/lesson/exercise_check.h"
#include "redlab/text/number_format.h"

namespace redlab::gui {
namespace {

const char* kRightColour = "#007a50";
const char* kWrongColour = "#b03000";

// "R, l1 = 1 m" for each joint, then the posture and x-dot the problem starts from.
QString problemData(const Scenario& scene) {
  const ArmModel& arm = scene.problem.model;
  QStringList joints;
  for (int i = 0; i < arm.dof(); ++i)
    joints << QString("%1 (l%2 = %3 m)")
                  .arg(arm.joints[i].type == JointType::Revolute ? "R" : "P")
                  .arg(i + 1)
                  .arg(QString::fromStdString(formatNumber(arm.joints[i].length)));
  QString text = QString("Arm %1: %2").arg(QString::fromStdString(arm.name), joints.join(", "));
  text += "\nq = (" + formatNumberList(scene.plan.initialPosture) + ")";
  if (scene.velocity)
    text += "\nx-dot = (" + formatNumberList(scene.velocity->taskRate) + ") m/s";
  // The book's figure of the RRP arm is lost; the arm drawn is the project's reading of it.
  if (arm.name == "RRP")
    text +=
        "\nThe figure of this arm is lost from the book: the canvas draws this project's "
        "reading of it (docs/methods.md), the prismatic joint sliding along link 2.";
  return text;
}

// How the answer is typed: its components and units, from the core's answer.
QString answerHint(const ExerciseAnswer& answer, bool matrix) {
  if (matrix)
    return QString(
               "A %1 x %2 matrix, its rows separated by ';', its entries by ','; "
               "q1..q%3 and l1..l%3 may appear.")
        .arg(answer.value.rows())
        .arg(answer.value.cols())
        .arg(answer.value.cols());
  QStringList parts;
  for (std::size_t k = 0; k < answer.labels.size(); ++k) {
    QString part = QString::fromStdString(answer.labels[k]);
    if (k < answer.units.size() && !answer.units[k].empty())
      part += " (" + QString::fromStdString(answer.units[k]) + ")";
    parts << part;
  }
  return (answer.labels.size() > 1 ? "Type, separated by commas: " : "Type: ") + parts.join(", ");
}

QString tolerance(const ComponentCheck& component) {
  if (component.tolerance == 0.0)
    return "exact";
  return QString("± %1").arg(QString::fromStdString(formatNumber(component.tolerance)));
}

}  // namespace

QString lessonText(const LocalizedText& text) {
  return QString::fromStdString(text.in(QLocale().name().toStdString()));
}

ExerciseBox::ExerciseBox(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  const auto wrapped = [this](const char* name) {
    auto* label = new QLabel(this);
    label->setObjectName(name);
    label->setWordWrap(true);
    label->setTextFormat(Qt::PlainText);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
  };
  auto* heading = new QLabel("<b>Exercise</b>", this);
  layout->addWidget(heading);
  question_ = wrapped("exerciseQuestion");
  data_ = wrapped("exerciseData");
  reading_ = wrapped("exerciseReading");
  layout->addWidget(question_);
  layout->addWidget(data_);
  layout->addWidget(reading_);

  fieldHint_ = wrapped("exerciseHint");
  layout->addWidget(fieldHint_);
  line_ = new QLineEdit(this);
  line_->setObjectName("exerciseAnswer");
  lines_ = new QPlainTextEdit(this);
  lines_->setObjectName("exerciseAnswerMatrix");
  lines_->setTabChangesFocus(true);
  lines_->setFixedHeight(5 * lines_->fontMetrics().lineSpacing());
  layout->addWidget(line_);
  layout->addWidget(lines_);

  auto* buttons = new QHBoxLayout;
  check_ = new QPushButton(tr("Check"), this);
  check_->setToolTip(tr("Compares your answer with the one computed from the scene"));
  showWorked_ = new QPushButton(tr("Show the worked steps"), this);
  showWorked_->setToolTip(tr("The method's matrices at the scene's posture, ending in the answer"));
  buttons->addWidget(check_);
  buttons->addWidget(showWorked_);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  feedback_ = new QLabel(this);
  feedback_->setObjectName("exerciseFeedback");
  feedback_->setWordWrap(true);
  feedback_->setTextFormat(Qt::RichText);
  layout->addWidget(feedback_);

  worked_ = new QWidget(this);
  workedLayout_ = new QVBoxLayout(worked_);
  workedLayout_->setContentsMargins(0, 4, 0, 0);
  worked_->hide();
  layout->addWidget(worked_);

  connect(check_, &QPushButton::clicked, this, &ExerciseBox::check);
  connect(line_, &QLineEdit::returnPressed, this, &ExerciseBox::check);
  connect(showWorked_, &QPushButton::clicked, this, &ExerciseBox::showWorkedSteps);
}

void ExerciseBox::showExercise(const Scenario& scene, const LessonExercise& exercise, bool tried) {
  scene_ = scene;
  exercise_ = exercise;
  tried_ = tried;
  right_ = false;
  matrixAnswer_ = exercise.answer == AnswerKind::Jacobian;
  question_->setText(lessonText(exercise.question));
  data_->setText(problemData(scene));
  const QString reading = lessonText(exercise.reading);
  reading_->setText(reading.isEmpty() ? QString() : "Assumed: " + reading);
  reading_->setVisible(!reading.isEmpty());
  try {
    fieldHint_->setText(answerHint(exerciseAnswer(scene, exercise), matrixAnswer_));
  } catch (const std::exception& error) {
    fieldHint_->setText(QString("This scene cannot give the answer: %1").arg(error.what()));
  }
  line_->clear();
  lines_->clear();
  line_->setVisible(!matrixAnswer_);
  lines_->setVisible(matrixAnswer_);
  feedback_->clear();
  worked_->hide();
  showWorked_->setText(tried ? tr("Show the worked steps") : tr("Show the worked steps now"));
}

QWidget* ExerciseBox::answerField() const {
  return matrixAnswer_ ? static_cast<QWidget*>(lines_) : static_cast<QWidget*>(line_);
}

QString ExerciseBox::answerText() const {
  return matrixAnswer_ ? lines_->toPlainText() : line_->text();
}

void ExerciseBox::setAnswerText(const QString& text) {
  if (matrixAnswer_)
    lines_->setPlainText(text);
  else
    line_->setText(text);
}

QString ExerciseBox::feedbackText() const {
  return feedback_->text();
}

bool ExerciseBox::workedStepsShown() const {
  return !worked_->isHidden();
}

QString ExerciseBox::dataText() const {
  return data_->text();
}

void ExerciseBox::check() {
  // Rows typed on lines of their own read as rows separated by ';'.
  QString typed = answerText().trimmed();
  if (matrixAnswer_)
    typed.replace(QRegularExpression("\\s*;?\\s*\\n\\s*"), "; ");
  AnswerCheck outcome;
  try {
    outcome = checkAnswer(scene_, exercise_, typed.toStdString());
  } catch (const std::exception& error) {
    outcome.inputProblem = error.what();
  }
  right_ = outcome.inputProblem.empty() && outcome.right;
  if (!outcome.inputProblem.empty()) {
    // Not a try: the text could not be read. It stays in the field to be corrected.
    feedback_->setText(QString("<span style='color:%1'>Your answer could not be read: %2</span>")
                           .arg(kWrongColour)
                           .arg(QString::fromStdString(outcome.inputProblem).toHtmlEscaped()));
    return;
  }
  // A headline, then one line per component; a wrong one's remark already names it and says
  // by how much, so it is shown alone.
  int wrong = 0;
  QStringList rows;
  for (const ComponentCheck& component : outcome.components) {
    const QString colour = component.right ? kRightColour : kWrongColour;
    QString row;
    if (component.right || component.remark.empty())
      row = QString("%1 %2 (%3)")
                .arg(component.right ? "✓" : "✗")
                .arg(QString::fromStdString(component.label).toHtmlEscaped())
                .arg(tolerance(component));
    else
      row = "✗ " + QString::fromStdString(component.remark).toHtmlEscaped();
    wrong += component.right ? 0 : 1;
    rows << QString("<span style='color:%1'>%2</span>").arg(colour, row);
  }
  QString headline = QString::fromStdString(outcome.message).toHtmlEscaped();
  if (!outcome.components.empty())
    headline =
        right_ ? tr("Right.") : tr("%1 of %2 wrong.").arg(wrong).arg(outcome.components.size());
  const QString text = QString("<b style='color:%1'>%2</b><br>")
                           .arg(right_ ? kRightColour : kWrongColour)
                           .arg(headline);
  feedback_->setText(text + rows.join("<br>"));
  markTried();
}

void ExerciseBox::showWorkedSteps() {
  markTried();
  buildWorkedSteps();
  worked_->show();
}

void ExerciseBox::markTried() {
  showWorked_->setText(tr("Show the worked steps"));
  if (tried_)
    return;
  tried_ = true;
  emit triedChanged(true);
}

void ExerciseBox::buildWorkedSteps() {
  while (QLayoutItem* item = workedLayout_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  std::vector<LabelledMatrix> steps;
  try {
    steps = workedSteps(scene_, exercise_);
  } catch (const std::exception& error) {
    auto* problem = new QLabel(QString("No worked steps: %1").arg(error.what()), worked_);
    problem->setWordWrap(true);
    workedLayout_->addWidget(problem);
    return;
  }
  workedLayout_->addWidget(new QLabel("<b>Worked steps</b>", worked_));
  for (const LabelledMatrix& matrix : steps) {
    QLabel* title = newMatrixTitleLabel(worked_);
    QLabel* body = newMatrixBodyLabel(worked_);
    showMatrix(*title, *body, matrix);
    workedLayout_->addWidget(title);
    workedLayout_->addWidget(body);
  }
}

}  // namespace redlab::gui
