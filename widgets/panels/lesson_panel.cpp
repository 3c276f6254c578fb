#include "panels/lesson_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>
#include <utility>

#include "panels/exercise_box.h"
#include "redlab/session/lesson_state.h"

namespace redlab::gui {
namespace {

// How long "Back to this step" waits after a change before it asks whether the scene still
// shows the step: one look per burst of frames, not one per frame.
constexpr int kRestoreCheckMs = 120;

const std::vector<LessonStep> kNoSteps;

}  // namespace

LessonPanel::LessonPanel(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);

  empty_ = new QLabel(tr("This scene has no lesson. The examples marked as lessons in the "
                         "Examples tab walk a class through their scene step by step."),
                      this);
  empty_->setWordWrap(true);
  layout->addWidget(empty_);

  body_ = new QWidget;
  auto* bodyLayout = new QVBoxLayout(body_);
  bodyLayout->setContentsMargins(0, 0, 4, 0);
  counter_ = new QLabel(body_);
  counter_->setObjectName("lessonCounter");
  title_ = new QLabel(body_);
  title_->setObjectName("lessonTitle");
  title_->setWordWrap(true);
  title_->setTextFormat(Qt::RichText);
  text_ = new QLabel(body_);
  text_->setObjectName("lessonText");
  text_->setWordWrap(true);
  text_->setTextFormat(Qt::PlainText);
  text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  watch_ = new QLabel(body_);
  watch_->setObjectName("lessonWatch");
  watch_->setWordWrap(true);
  watch_->setTextFormat(Qt::RichText);
  exercise_ = new ExerciseBox(body_);
  bodyLayout->addWidget(counter_);
  bodyLayout->addWidget(title_);
  bodyLayout->addWidget(text_);
  bodyLayout->addWidget(watch_);
  bodyLayout->addWidget(exercise_);
  bodyLayout->addStretch(1);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(body_);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  layout->addWidget(scroll, 1);

  auto* buttons = new QHBoxLayout;
  back_ = new QPushButton(tr("Back"), this);
  back_->setToolTip(tr("The previous step (Page Up)"));
  next_ = new QPushButton(tr("Next"), this);
  next_->setToolTip(tr("The next step (Page Down)"));
  restore_ = new QPushButton(tr("Back to this step"), this);
  restore_->setToolTip(tr("Brings back this step's scene, method, mode and time"));
  buttons->addWidget(back_);
  buttons->addWidget(next_);
  buttons->addStretch(1);
  buttons->addWidget(restore_);
  layout->addLayout(buttons);

  connect(back_, &QPushButton::clicked, this, &LessonPanel::back);
  connect(next_, &QPushButton::clicked, this, &LessonPanel::next);
  connect(restore_, &QPushButton::clicked, this, &LessonPanel::backToStep);
  connect(exercise_, &ExerciseBox::triedChanged, this, [this](bool tried) {
    if (current_ >= 0 && current_ < static_cast<int>(tried_.size()))
      tried_[current_] = tried;
    emitMarks();
  });

  restoreTimer_.setSingleShot(true);
  restoreTimer_.setInterval(kRestoreCheckMs);
  connect(&restoreTimer_, &QTimer::timeout, this, &LessonPanel::updateRestore);
  const auto later = [this] {
    if (hasLesson() && !restoreTimer_.isActive())
      restoreTimer_.start();
  };
  connect(&document_, &SceneDocument::sceneChanged, this, &LessonPanel::sceneChanged);
  connect(&document_, &SceneDocument::frameChanged, this, later);
  connect(&document_, &SceneDocument::cursorChanged, this, later);
  connect(&document_, &SceneDocument::modeChanged, this, later);
  connect(&document_, &SceneDocument::trajectoryChanged, this, [this, later] {
    // A run planned off the GUI thread lands after its step was shown.
    if (pendingTime_ >= 0.0 && document_.trajectory() && !document_.planning()) {
      const double time = std::exchange(pendingTime_, -1.0);
      emit timeRequested(time);
    }
    later();
  });
  showText();
}

const std::vector<LessonStep>& LessonPanel::steps() const {
  return scene_.lesson ? scene_.lesson->steps : kNoSteps;
}

bool LessonPanel::openLesson() {
  const bool had = hasLesson();
  const Scenario& opened = document_.scenario();
  if (!opened.lesson || opened.lesson->steps.empty()) {
    if (had)
      closeLesson();
    return false;
  }
  scene_ = opened;
  tried_.assign(steps().size(), false);
  current_ = -1;
  showStep(0);
  // After the first step's view: the lesson itself is what comes to the front at the start.
  emit lessonChanged(true);
  return true;
}

void LessonPanel::showStep(int index) {
  if (!hasLesson())
    return;
  current_ = std::clamp(index, 0, stepCount() - 1);
  const LessonStep& step = steps()[current_];
  showText();
  emit stepShown(current_, stepCount());
  const LessonState& state = step.state;
  const bool trajectory = runModeOf(lessonMode(scene_, state)) == RunMode::Trajectory;
  pendingTime_ = trajectory ? state.time.value_or(0.0) : -1.0;
  emit stateRequested(scene_, state);
  if (!document_.planning())
    pendingTime_ = -1.0;
  emit viewRequested(state.view, QString::fromStdString(state.matrix));
  emitMarks();
  updateRestore();
}

bool LessonPanel::showsExercise() const {
  return hasLesson() && current_ >= 0 && steps()[current_].exercise.has_value();
}

void LessonPanel::backToStep() {
  showStep(current_);
}

bool LessonPanel::showsStep() const {
  if (!hasLesson() || current_ < 0)
    return true;
  return showsLessonState(document_.session(), scene_, steps()[current_].state);
}

void LessonPanel::showText() {
  const bool lesson = hasLesson() && current_ >= 0;
  empty_->setVisible(!lesson);
  body_->setVisible(lesson);
  back_->setVisible(lesson);
  next_->setVisible(lesson);
  restore_->setVisible(lesson);
  if (!lesson)
    return;
  const LessonStep& step = steps()[current_];
  counter_->setText(tr("Step %1 of %2").arg(current_ + 1).arg(stepCount()));
  // <big> is relative to the panel's font, so the title grows with presentation mode (F5).
  title_->setText("<big><b>" + lessonText(step.title).toHtmlEscaped() + "</b></big>");
  text_->setText(lessonText(step.text));
  const QString watch = lessonText(step.watch);
  watch_->setText(watch.isEmpty()
                      ? QString()
                      : "<b>" + tr("Watch:") + "</b> <i>" + watch.toHtmlEscaped() + "</i>");
  watch_->setVisible(!watch.isEmpty());
  back_->setEnabled(current_ > 0);
  next_->setEnabled(current_ + 1 < stepCount());
  exercise_->setVisible(step.exercise.has_value());
  if (step.exercise)
    exercise_->showExercise(scene_, *step.exercise, tried_[current_]);
}

void LessonPanel::emitMarks() {
  if (!hasLesson() || current_ < 0) {
    emit marksChanged({}, false, false, QString());
    return;
  }
  const LessonStep& step = steps()[current_];
  QString matrix;
  for (const LessonHighlight& mark : step.highlights)
    if (mark.kind == LessonHighlight::Kind::Matrix && matrix.isEmpty())
      matrix = QString::fromStdString(mark.matrix);
  // The matrix a step brings into view is the one it talks about.
  if (matrix.isEmpty() && step.state.view == LessonView::Matrices)
    matrix = QString::fromStdString(step.state.matrix);
  const bool exercise = step.exercise.has_value();
  // q-dot is the answer of a joint-rates exercise: the steps that lead up to it hide it too
  // (Problem 2.2's first step would otherwise print it on the joints), the steps after it,
  // which discuss the answer, show it.
  bool ratesAhead = false;
  for (std::size_t j = static_cast<std::size_t>(current_); j < steps().size(); ++j)
    if (steps()[j].exercise && steps()[j].exercise->answer == AnswerKind::JointRates && !tried_[j])
      ratesAhead = true;
  emit marksChanged(step.highlights, exercise, (exercise && !tried_[current_]) || ratesAhead,
                    matrix);
}

void LessonPanel::sceneChanged() {
  // Another scene (a file, an example, an undo past the opening) ends the lesson; the steps'
  // own changes (method, compare list) keep the scene's name.
  const Scenario& shown = document_.scenario();
  const bool lessonScene = shown.lesson && !shown.lesson->steps.empty();
  if (hasLesson() && (!lessonScene || shown.name != scene_.name))
    closeLesson();
  if (lessonScene && !hasLesson()) {
    // A scene with a lesson opens it however it came (a file, an example, the command line, a
    // redo), on the next turn of the event loop: whoever loaded it first remembers the scene
    // as loaded (Reset to the example), before the first step changes it.
    QTimer::singleShot(0, this, [this] {
      if (!hasLesson())
        openLesson();
    });
    return;
  }
  if (hasLesson() && !restoreTimer_.isActive())
    restoreTimer_.start();
}

void LessonPanel::closeLesson() {
  scene_ = Scenario{};
  current_ = -1;
  tried_.clear();
  pendingTime_ = -1.0;
  showText();
  emitMarks();
  emit lessonChanged(false);
}

void LessonPanel::updateRestore() {
  restore_->setEnabled(!showsStep());
}

}  // namespace redlab::gui
