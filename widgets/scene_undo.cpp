#include "scene_undo.h"

#include <QUndoCommand>

#include <functional>
#include <utility>

namespace redlab::gui {
namespace {

// Eigen's operator== asserts on different sizes; snapshots of two arms can differ in size.
bool same(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a.size() == 0 || a == b);
}

bool sameArm(const ArmModel& a, const ArmModel& b) {
  if (a.name != b.name || a.dof() != b.dof())
    return false;
  for (int i = 0; i < a.dof(); ++i) {
    const Joint& ja = a.joints[static_cast<std::size_t>(i)];
    const Joint& jb = b.joints[static_cast<std::size_t>(i)];
    if (ja.type != jb.type || ja.length != jb.length)
      return false;
  }
  return true;
}

bool sameLimits(const ArmModel& a, const ArmModel& b) {
  for (int i = 0; i < a.dof(); ++i) {
    const std::optional<JointLimits>& la = a.joints[static_cast<std::size_t>(i)].limits;
    const std::optional<JointLimits>& lb = b.joints[static_cast<std::size_t>(i)].limits;
    if (la.has_value() != lb.has_value())
      return false;
    if (la && (la->lower != lb->lower || la->upper != lb->upper || la->buffer != lb->buffer))
      return false;
  }
  return true;
}

bool sameSettings(const ResolverSettings& a, const ResolverSettings& b) {
  return a.lambda == b.lambda && a.nullSpaceLambda == b.nullSpaceLambda &&
         a.rankTolerance == b.rankTolerance && same(a.mainWeights, b.mainWeights) &&
         same(a.dampingWeights, b.dampingWeights);
}

bool sameTask(const ScenarioTask& a, const ScenarioTask& b) {
  return a.type == b.type && a.rate == b.rate && a.weight == b.weight && same(a.rates, b.rates) &&
         same(a.weights, b.weights) && a.w0 == b.w0 && a.criticalPoint == b.criticalPoint &&
         a.recoveryGain == b.recoveryGain;
}

bool sameTaskTypes(const std::vector<ScenarioTask>& a, const std::vector<ScenarioTask>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].type != b[i].type)
      return false;
  return true;
}

bool sameCost(const std::optional<ScenarioCost>& a, const std::optional<ScenarioCost>& b) {
  if (a.has_value() != b.has_value())
    return false;
  return !a || (a->type == b->type && a->p == b->p && same(a->centre, b->centre) &&
                same(a->range, b->range) && same(a->gain, b->gain) && a->stepGain == b->stepGain);
}

bool samePlan(const TrajectoryPlan& a, const TrajectoryPlan& b) {
  return a.period == b.period && a.intervals == b.intervals && a.deceleration == b.deceleration &&
         a.integrator == b.integrator && a.reachTolerance == b.reachTolerance &&
         same(a.initialPosture, b.initialPosture) && same(a.target, b.target);
}

QString describeObstacleEdit(const std::vector<Obstacle>& before,
                             const std::vector<Obstacle>& after) {
  if (after.size() > before.size())
    return "Add obstacle";
  if (after.size() < before.size())
    return "Remove obstacle";
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (before[i].centre != after[i].centre)
      return "Move obstacle";
    if (before[i].radius != after[i].radius)
      return "Resize obstacle";
    if (before[i].velocity != after[i].velocity)
      return "Change obstacle velocity";
    if (before[i].links != after[i].links)
      return "Change obstacle links";
  }
  return {};
}

/// One scene edit (or one whole drag): the scene before and after it.
class SceneEditCommand : public QUndoCommand {
 public:
  /// Commands of the same drag share this id; QUndoStack only offers those to mergeWith().
  static constexpr int kDragId = 0x5ced;

  SceneEditCommand(SceneSnapshot before, SceneSnapshot after, int drag,
                   std::function<void(const SceneSnapshot&)> restore)
      : before_(std::move(before)),
        after_(std::move(after)),
        drag_(drag),
        restore_(std::move(restore)) {
    setText(describeEdit(before_, after_));
  }

  void undo() override { restore_(before_); }
  void redo() override {
    // QUndoStack::push() calls redo(); the document has already made this edit.
    if (applied_) {
      applied_ = false;
      return;
    }
    restore_(after_);
  }
  int id() const override { return drag_ > 0 ? kDragId : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = static_cast<const SceneEditCommand*>(other);
    if (next->drag_ != drag_)
      return false;
    after_ = next->after_;
    const QString text = describeEdit(before_, after_);
    // A drag that ends where it began changes nothing: the stack drops the command.
    setObsolete(text.isEmpty());
    if (!text.isEmpty())
      setText(text);
    return true;
  }

 private:
  SceneSnapshot before_;
  SceneSnapshot after_;
  int drag_{0};  ///< 0: not part of a drag.
  bool applied_{true};
  std::function<void(const SceneSnapshot&)> restore_;
};

}  // namespace

QString describeEdit(const SceneSnapshot& before, const SceneSnapshot& after) {
  const Scenario& a = before.scenario;
  const Scenario& b = after.scenario;
  if (a.name != b.name || a.title != b.title || a.problem.space != b.problem.space ||
      !sameArm(a.problem.model, b.problem.model))
    return "Open scene";
  if (QString text = describeObstacleEdit(a.obstacles, b.obstacles); !text.isEmpty())
    return text;
  if (!sameLimits(a.problem.model, b.problem.model))
    return "Change joint limits";
  if (a.problem.settings.method != b.problem.settings.method)
    return "Change method";
  if (!sameSettings(a.problem.settings, b.problem.settings))
    return "Change method parameters";
  if (!sameTaskTypes(a.tasks, b.tasks))
    return "Switch task";
  for (std::size_t i = 0; i < a.tasks.size(); ++i)
    if (!sameTask(a.tasks[i], b.tasks[i]))
      return "Change task parameters";
  if (!sameCost(a.cost, b.cost))
    return "Change cost";
  if (!samePlan(a.plan, b.plan))
    return "Change plan";
  if (a.variants.size() != b.variants.size())
    return a.variants.size() < b.variants.size() ? "Add compared method" : "Remove compared method";
  // Whatever else the file holds (and fields added later) still makes an undo step.
  if (toJson(a) != toJson(b))
    return "Change scene";
  // The target before the posture: in live mode the arm follows a dragged target.
  if (!same(before.target, after.target))
    return "Move target";
  if (!same(before.taskRate, after.taskRate))
    return "Change x-dot";
  if (!same(before.posture, after.posture))
    return "Set posture";
  if (before.mode != after.mode)
    return "Change mode";
  return {};
}

SceneUndo::SceneUndo(SceneDocument& document, QObject* parent)
    : QObject(parent), document_(document), lastKnown_(document.snapshot()) {
  connect(&document_, &SceneDocument::edited, this, &SceneUndo::record);
  connect(&document_, &SceneDocument::sceneChanged, this, [this] {
    if (!restoring_)
      sceneMayBeReplaced_ = true;
  });
  connect(&document_, &SceneDocument::frameChanged, this, &SceneUndo::followFrame);
  connect(&document_, &SceneDocument::modeChanged, this, &SceneUndo::followFrame);
}

void SceneUndo::beginDrag() {
  dragging_ = true;
  ++drag_;
}

void SceneUndo::endDrag() {
  dragging_ = false;
}

void SceneUndo::record() {
  if (restoring_)
    return;
  SceneSnapshot after = document_.snapshot();
  SceneSnapshot before = std::exchange(lastKnown_, after);
  sceneMayBeReplaced_ = false;
  const int drag = dragging_ ? drag_ : 0;
  // Outside a drag an edit that changes nothing (a field re-entered) is not worth a step;
  // inside one it may still merge into a step that does change something.
  if (drag == 0 && describeEdit(before, after).isEmpty())
    return;
  stack_.push(new SceneEditCommand(std::move(before), std::move(after), drag,
                                   [this](const SceneSnapshot& s) { restore(s); }));
}

void SceneUndo::restore(const SceneSnapshot& snapshot) {
  restoring_ = true;
  const QString problem = document_.restore(snapshot);
  restoring_ = false;
  lastKnown_ = document_.snapshot();
  sceneMayBeReplaced_ = false;
  if (!problem.isEmpty())
    emit restoreFailed(problem);
}

void SceneUndo::followFrame() {
  if (restoring_)
    return;
  // After sceneChanged() and before edited() the document may show a scene being loaded;
  // its posture and target belong to the next command's "after", not its "before".
  if (sceneMayBeReplaced_ && (document_.scenario().name != lastKnown_.scenario.name ||
                              document_.model().dof() != lastKnown_.scenario.problem.model.dof()))
    return;
  lastKnown_.mode = document_.mode();
  lastKnown_.target = document_.target();
  lastKnown_.taskRate = document_.taskRate();
  // In trajectory mode the screen shows the run; the live posture only changes by an edit.
  if (document_.mode() != RunMode::Trajectory)
    lastKnown_.posture = document_.posture();
}

}  // namespace redlab::gui
