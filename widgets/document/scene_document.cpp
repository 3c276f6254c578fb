#include "document/scene_document.h"

#include <QMetaMethod>

#include <atomic>
#include <cmath>
#include <exception>
#include <thread>
#include <utility>

#include "controls/run_summary_text.h"
#include "document/scenario_library.h"

namespace redlab::gui {
namespace {

int timerInterval(const LiveStepOptions& options) {
  return static_cast<int>(std::lround(1000.0 * options.timeStep));
}

}  // namespace

struct SceneDocument::Worker {
  std::atomic<bool> cancel{false};
  std::atomic<long long> stepsDone{0};
  /// Cancel was the user's (cancelPlanning()), not a newer job's; read on the GUI thread only.
  bool cancelledByUser{false};
  std::thread thread;
};

SceneDocument::SceneDocument(QObject* parent) : QObject(parent) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(timerInterval(session_.liveOptions()));
  connect(&timer_, &QTimer::timeout, this, &SceneDocument::step);
  beforeLastEdit_ = session_.snapshot();
  session_.setPlanRunner([this](PlanJob job) { handOut(std::move(job)); }, kStepsPlannedInTheCall);
}

SceneDocument::~SceneDocument() {
  if (!worker_)
    return;
  worker_->cancel.store(true);
  worker_->thread.join();
  // The worker's queued call, if it was posted, dies with this object's posted events.
}

long long SceneDocument::planStepsDone() const {
  // While a newer job waits for the cancelled one to stop, the count is the newer job's: 0.
  if (!worker_ || nextJob_ || !session_.planning())
    return 0;
  return worker_->stepsDone.load(std::memory_order_relaxed);
}

void SceneDocument::cancelPlanning() {
  if (!worker_ || !session_.planning())
    return;
  worker_->cancelledByUser = true;
  worker_->cancel.store(true);
}

void SceneDocument::handOut(PlanJob job) {
  if (worker_) {
    // One job at a time: the one in flight was planned for an older scene.
    worker_->cancel.store(true);
    nextJob_ = std::move(job);
    return;
  }
  startWorker(std::move(job));
}

void SceneDocument::startWorker(PlanJob job) {
  worker_ = std::make_unique<Worker>();
  Worker* worker = worker_.get();
  worker->thread = std::thread([this, worker, job = std::move(job)] {
    // The outcome travels in a shared pointer: the queued functor is copied, the run is not.
    auto outcome =
        std::make_shared<PlanOutcome>(runPlanJob(job, &worker->cancel, &worker->stepsDone));
    QMetaObject::invokeMethod(
        this, [this, outcome] { workerFinished(std::move(*outcome)); }, Qt::QueuedConnection);
  });
}

void SceneDocument::workerFinished(PlanOutcome outcome) {
  const bool cancelledByUser = worker_->cancelledByUser;
  worker_->thread.join();
  worker_.reset();
  if (cancelledByUser) {
    nextJob_.reset();
    session_.cancelPlanning();
  } else {
    // An outcome of an older scene is dropped by the session, which knows the generations.
    session_.acceptPlan(std::move(outcome));
    if (nextJob_) {
      PlanJob next = std::move(*nextJob_);
      nextJob_.reset();
      startWorker(std::move(next));
    }
  }
  publish();
}

void SceneDocument::dropUnwantedWork() {
  if (session_.planning())
    return;
  nextJob_.reset();
  if (worker_)
    worker_->cancel.store(true);
}

QString SceneDocument::statusMessage() const {
  const std::vector<RunMessage>& summary = session_.runSummary();
  const QString status =
      summary.empty() ? QString::fromStdString(session_.status()) : RunSummaryText::line(summary);
  // What the last edit changed beyond what it asked stays above, until the next edit.
  const QString note = QString::fromStdString(session_.statusNote());
  return note.isEmpty() || status.isEmpty() ? note + status : note + "\n" + status;
}

QString SceneDocument::setLinkLength(int joint, double length) {
  ArmModel arm = model();
  if (joint < 0 || joint >= arm.dof())
    return QString("link %1: no such link").arg(joint + 1);
  arm.joints[joint].length = length;
  return setArm(arm);
}

QString SceneDocument::setPath(const TrajectoryPath& path, bool fitToReach) {
  const QString refused = request(edit::SetPath{path, fitToReach});
  if (!refused.isEmpty() || mode() == RunMode::Trajectory || path.type == PathType::Line)
    return refused;
  return planTrajectory();
}

QString SceneDocument::request(const SceneEdit& edit) {
  // The scene before the edit is kept for whoever records edits (the undo stack); without a
  // listener, a drag copies no scenario per mouse move.
  SceneSnapshot before;
  if (isSignalConnected(QMetaMethod::fromSignal(&SceneDocument::edited)))
    before = session_.snapshot();
  return reported(session_.apply(edit), std::move(before));
}

QString SceneDocument::reported(const EditOutcome& outcome, SceneSnapshot before) {
  publish();
  if (!outcome.ok())
    return QString::fromStdString(outcome.error);
  if (!outcome.undoText.empty()) {
    beforeLastEdit_ = std::move(before);
    emit edited(QString::fromStdString(outcome.undoText));
  }
  return {};
}

QString SceneDocument::restore(const SceneSnapshot& snapshot) {
  const std::string problem = session_.restore(snapshot);
  publish();
  return QString::fromStdString(problem);
}

QString SceneDocument::loadScenarioFile(const QString& path) {
  Scenario scenario;
  try {
    scenario = readScenario(path);
  } catch (const std::exception& error) {
    session_.reportUnusableScene(error.what());
    publish();
    return QString::fromStdString(error.what());
  }
  return loadScenario(scenario);
}

QString SceneDocument::addObstacle(const Eigen::Vector2d& centre, double radius, int* index) {
  const QString problem = request(edit::AddObstacle{centre, radius});
  if (problem.isEmpty() && index)
    *index = static_cast<int>(obstacles().size()) - 1;
  return problem;
}

QString SceneDocument::setLiveOptions(const LiveStepOptions& options) {
  // The session checks all of them first, so a refused value changes nothing; K and the speed
  // limit then reach the scene as one edit (its undo step), the frame's dt the timer.
  const std::string problem = session_.setLiveOptions(options);
  if (!problem.empty()) {
    publish();
    return QString::fromStdString(problem);
  }
  timer_.setInterval(timerInterval(options));
  return request(edit::SetLiveLoop{ScenarioLive{options.gain, options.maxSpeed}});
}

QString SceneDocument::setMode(RunMode mode) {
  const std::string problem = session_.setMode(mode);
  publish();
  return QString::fromStdString(problem);
}

void SceneDocument::setRunning(bool running) {
  session_.setRunning(running);
  publish();
}

void SceneDocument::step() {
  session_.step();
  publish();
}

QString SceneDocument::planTrajectory() {
  const std::string problem = session_.planTrajectory();
  publish();
  return QString::fromStdString(problem);
}

void SceneDocument::setCursor(int sample) {
  session_.setCursor(sample);
  publish();
}

void SceneDocument::stepCursor(int delta) {
  session_.stepCursor(delta);
  publish();
}

void SceneDocument::reset() {
  SceneSnapshot before;
  if (isSignalConnected(QMetaMethod::fromSignal(&SceneDocument::edited)))
    before = session_.snapshot();
  reported(session_.reset(), std::move(before));
}

QString SceneDocument::showLessonState(const Scenario& scene, const LessonState& state) {
  const std::string problem = applyLessonState(session_, scene, state);
  publish();
  return QString::fromStdString(problem);
}

QString SceneDocument::showLessonTime(double time) {
  const std::string problem = redlab::showLessonTime(session_, time);
  publish();
  return QString::fromStdString(problem);
}

void SceneDocument::publish() {
  const unsigned changes = session_.takeChanges();
  if (changes & kPlanningChanged)
    dropUnwantedWork();
  if (session_.running() != timer_.isActive()) {
    if (session_.running())
      timer_.start();
    else
      timer_.stop();
  }
  if (changes & kSceneChanged)
    emit sceneChanged();
  if (changes & kModeChanged)
    emit modeChanged(session_.mode());
  if (changes & kTrajectoryChanged)
    emit trajectoryChanged();
  if (changes & kComparisonChanged)
    emit comparisonChanged();
  if (changes & kCursorChanged)
    emit cursorChanged(session_.cursor());
  if (changes & kFrameChanged)
    emit frameChanged();
  if (changes & kStatusChanged)
    emit statusChanged();
  if (changes & kPlanningChanged)
    emit planningChanged(session_.planning());
  if (changes & kRunningChanged)
    emit runningChanged(session_.running());
}

}  // namespace redlab::gui
