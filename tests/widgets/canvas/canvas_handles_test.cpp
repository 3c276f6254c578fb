// The canvas's handles without the canvas: what a press at a pixel grabs, and what a drag of
// each handle asks the document for. The scene is the app's default (the PRR arm of Example
// 2.1 with limits on every joint and one obstacle) in a fixed view. The last tests drive a real
// canvas with mouse events, its requests wired to the document as MainWindow wires them.
#include <gtest/gtest.h>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <optional>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_handles.h"
#include "canvas/view_transform.h"
#include "canvas_drag.h"
#include "controls/joint_gauge.h"
#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "redlab/kinematics/arm_model.h"

namespace redlab::gui {
namespace {

// What the handles asked for, the last request of each kind.
struct RecordedRequests final : CanvasRequests {
  void setTarget(const Eigen::Vector2d& position) override { target = position; }
  void setTaskRate(const Eigen::Vector2d& velocity) override { taskRate = velocity; }
  void moveObstacle(int, const Eigen::Vector2d& centre) override { obstacleCentre = centre; }
  void setObstacleRadius(int, double r) override { radius = r; }
  void setObstacleVelocity(int, const Eigen::Vector2d& velocity) override {
    obstacleVelocity = velocity;
  }
  void setJointLimits(int joint, const JointLimits& value) override {
    limitsJoint = joint;
    limits = value;
  }
  void setJointValue(int joint, double value) override {
    valueJoint = joint;
    jointValue = value;
  }
  void holdJoint(int joint) override { heldJoint = joint; }
  void releaseJoint() override { heldJoint = -1; }
  void setPath(const TrajectoryPath& value) override { path = value; }
  void setLinkLength(int joint, double length) override { linkLength = {joint, length}; }

  std::optional<Eigen::Vector2d> target;
  std::optional<TrajectoryPath> path;
  std::optional<std::pair<int, double>> linkLength;
  std::optional<Eigen::Vector2d> taskRate;
  std::optional<Eigen::Vector2d> obstacleCentre;
  std::optional<double> radius;
  std::optional<Eigen::Vector2d> obstacleVelocity;
  int limitsJoint{-1};
  std::optional<JointLimits> limits;
  int valueJoint{-1};
  std::optional<double> jointValue;
  int heldJoint{-1};
};

class CanvasHandlesTest : public ::testing::Test {
 protected:
  CanvasHandlesTest() {
    document_.setRunning(false);
    view_.fit(Eigen::Vector2d(-0.5, -0.6), Eigen::Vector2d(2.0, 1.8), QSizeF(900, 700));
  }

  HandleList handles(bool poseMode = false) const {
    return buildCanvasHandles({document_, view_}, poseMode);
  }
  CanvasHandle idAt(const QPointF& pixel, bool poseMode = false) const {
    const std::unique_ptr<DragHandle> handle = pickHandle(handles(poseMode), pixel);
    return handle ? handle->id() : CanvasHandle{};
  }
  std::unique_ptr<DragHandle> take(const CanvasHandle& id, bool poseMode = false) const {
    for (std::unique_ptr<DragHandle>& handle : handles(poseMode))
      if (handle->id() == id)
        return std::move(handle);
    return nullptr;
  }
  QPointF obstaclePixel() const { return view_.toPixels(document_.obstacles()[0].centre); }
  double ringPixels() const { return view_.toPixels(document_.obstacles()[0].radius); }

  SceneDocument document_;
  ViewTransform view_;
};

TEST_F(CanvasHandlesTest, TheTargetIsGrabbedWithinSixteenPixels) {
  const QPointF target = view_.toPixels(document_.target().head<2>());
  EXPECT_EQ(idAt(target).kind, CanvasHandle::Kind::Target);
  EXPECT_EQ(idAt(target + QPointF(15, 0)).kind, CanvasHandle::Kind::Target);
  EXPECT_NE(idAt(target + QPointF(0, -17)).kind, CanvasHandle::Kind::Target);
}

TEST_F(CanvasHandlesTest, AnObstacleIsGrabbedByItsRingNearTheCircleAndByItsBodyInside) {
  ASSERT_GT(ringPixels(), 20.0);
  const QPointF centre = obstaclePixel();
  EXPECT_EQ(idAt(centre), (CanvasHandle{CanvasHandle::Kind::ObstacleBody, 0}));
  EXPECT_EQ(idAt(centre + QPointF(0, ringPixels() - 5)).kind, CanvasHandle::Kind::ObstacleRadius);
  EXPECT_EQ(idAt(centre + QPointF(0, ringPixels() + 5)).kind, CanvasHandle::Kind::ObstacleRadius);
  EXPECT_EQ(idAt(centre + QPointF(0, ringPixels() - 8)).kind, CanvasHandle::Kind::ObstacleBody);
  EXPECT_EQ(idAt(centre + QPointF(0, ringPixels() + 8)).kind, CanvasHandle::Kind::None);
}

TEST_F(CanvasHandlesTest, EmptySpaceGrabsNothing) {
  EXPECT_EQ(idAt(view_.toPixels(Eigen::Vector2d(-0.45, 1.75))).kind, CanvasHandle::Kind::None);
}

TEST_F(CanvasHandlesTest, EveryLimitHandleSitsOnItsJointsGauge) {
  const ArmModel& model = document_.model();
  int found = 0;
  for (const std::unique_ptr<DragHandle>& handle : handles()) {
    const CanvasHandle id = handle->id();
    const int joint = id.index;
    if (id.kind != CanvasHandle::Kind::LimitLower && id.kind != CanvasHandle::Kind::LimitUpper &&
        id.kind != CanvasHandle::Kind::BufferLower && id.kind != CanvasHandle::Kind::BufferUpper)
      continue;
    const JointLimits& limits = *model.joints[joint].limits;
    const double value = id.kind == CanvasHandle::Kind::LimitLower   ? limits.lower
                         : id.kind == CanvasHandle::Kind::LimitUpper ? limits.upper
                         : id.kind == CanvasHandle::Kind::BufferLower
                             ? limits.lower + limits.buffer
                             : limits.upper - limits.buffer;
    const JointGauge gauge(model, document_.posture(), joint, view_);
    EXPECT_NEAR(handle->distance(gauge.point(value)), 0.0, 1e-9) << "joint " << joint;
    ++found;
  }
  EXPECT_EQ(found, 4 * model.dof());
}

TEST_F(CanvasHandlesTest, PoseModeAddsOneHandlePerLink) {
  const auto links = [](const HandleList& list) {
    return std::count_if(list.begin(), list.end(), [](const std::unique_ptr<DragHandle>& h) {
      return h->id().kind == CanvasHandle::Kind::Link;
    });
  };
  EXPECT_EQ(links(handles(false)), 0);
  EXPECT_EQ(links(handles(true)), document_.model().dof());
}

TEST_F(CanvasHandlesTest, RatesModeOffersTheArrowTipInsteadOfTheTarget) {
  ASSERT_EQ(document_.setMode(RunMode::Rates), QString());
  for (const std::unique_ptr<DragHandle>& handle : handles())
    EXPECT_NE(handle->id().kind, CanvasHandle::Kind::Target);
  EXPECT_EQ(idAt(view_.toPixels(taskRateTip(document_))).kind, CanvasHandle::Kind::TaskRate);
}

TEST_F(CanvasHandlesTest, ATargetDragKeepsTheGrabPointUnderTheMouse) {
  const Eigen::Vector2d before = document_.target().head<2>();
  const QPointF grab = view_.toPixels(before) + QPointF(5, 3);
  std::unique_ptr<DragHandle> target = pickHandle(handles(), grab);
  ASSERT_TRUE(target);
  RecordedRequests requests;
  target->press(grab, requests);
  target->dragTo(grab + QPointF(40, 0), requests);
  ASSERT_TRUE(requests.target);
  EXPECT_NEAR((*requests.target - before - Eigen::Vector2d(40.0 / view_.scale(), 0.0)).norm(), 0.0,
              1e-12);
  EXPECT_TRUE(target->describe().contains("target x^d"));
}

TEST_F(CanvasHandlesTest, ARingDraggedOntoTheCentreLeavesTheSmallestRadius) {
  std::unique_ptr<DragHandle> ring = take({CanvasHandle::Kind::ObstacleRadius, 0});
  ASSERT_TRUE(ring);
  RecordedRequests requests;
  ring->press(obstaclePixel() + QPointF(ringPixels(), 0), requests);
  ring->dragTo(obstaclePixel(), requests);
  ASSERT_TRUE(requests.radius);
  EXPECT_EQ(*requests.radius, ObstacleHandle::kMinRadius);
  EXPECT_TRUE(ring->takesWheel());
}

TEST_F(CanvasHandlesTest, ABufferDraggedPastTheMiddleStopsAtHalfTheRange) {
  constexpr int kJoint = 1;
  const JointLimits before = *document_.model().joints[kJoint].limits;
  std::unique_ptr<DragHandle> buffer = take({CanvasHandle::Kind::BufferLower, kJoint});
  ASSERT_TRUE(buffer);
  const JointGauge gauge(document_.model(), document_.posture(), kJoint, view_);
  RecordedRequests requests;
  buffer->press(gauge.point(before.lower + before.buffer), requests);
  buffer->dragTo(gauge.point(before.upper - 0.1), requests);
  ASSERT_TRUE(requests.limits);
  EXPECT_EQ(requests.limitsJoint, kJoint);
  EXPECT_DOUBLE_EQ(requests.limits->lower, before.lower);
  EXPECT_DOUBLE_EQ(requests.limits->upper, before.upper);
  EXPECT_DOUBLE_EQ(requests.limits->buffer, 0.5 * before.range());
  // The status line says why the circle does not follow the mouse.
  EXPECT_TRUE(buffer->describe().contains("buffer stops at half the range"))
      << buffer->describe().toStdString();
}

TEST_F(CanvasHandlesTest, ABufferDraggedPastItsLimitStopsAtZero) {
  constexpr int kJoint = 2;
  const JointLimits before = *document_.model().joints[kJoint].limits;
  std::unique_ptr<DragHandle> buffer = take({CanvasHandle::Kind::BufferUpper, kJoint});
  ASSERT_TRUE(buffer);
  const JointGauge gauge(document_.model(), document_.posture(), kJoint, view_);
  RecordedRequests requests;
  buffer->press(gauge.point(before.upper - before.buffer), requests);
  buffer->dragTo(gauge.point(before.upper + 0.2), requests);
  ASSERT_TRUE(requests.limits);
  EXPECT_DOUBLE_EQ(requests.limits->upper, before.upper);
  EXPECT_EQ(requests.limits->buffer, 0.0);
  EXPECT_TRUE(buffer->describe().contains("buffer stops at 0")) << buffer->describe().toStdString();
}

TEST_F(CanvasHandlesTest, ALinkDragTurnsItsJointTowardTheMouseAndHoldsItMeanwhile) {
  constexpr int kLink = 2;  // the last revolute joint of the PRR arm
  std::unique_ptr<DragHandle> link = take({CanvasHandle::Kind::Link, kLink}, true);
  ASSERT_TRUE(link);
  const JointGauge gauge(document_.model(), document_.posture(), kLink, view_);
  const double wanted = document_.posture()[kLink] + 0.3;
  RecordedRequests requests;
  // The live loop keeps the joint still while its link is in hand.
  link->press(gauge.point(document_.posture()[kLink]), requests);
  EXPECT_EQ(requests.heldJoint, kLink);
  link->dragTo(gauge.point(wanted), requests);
  EXPECT_EQ(requests.valueJoint, kLink);
  ASSERT_TRUE(requests.jointValue);
  EXPECT_NEAR(*requests.jointValue, wanted, 1e-9);
  link->release(requests);
  EXPECT_EQ(requests.heldJoint, -1);
}

// A handle with a fixed distance, to pin the picking rule down on its own.
class FixedHandle final : public DragHandle {
 public:
  FixedHandle(const HandleContext& context, int index, double distance, int cluster = kNoCluster)
      : DragHandle(context), index_(index), distance_(distance), cluster_(cluster) {}
  CanvasHandle id() const override { return {CanvasHandle::Kind::Link, index_}; }
  double distance(const QPointF&) const override { return distance_; }
  int cluster() const override { return cluster_; }
  void dragTo(const QPointF&, CanvasRequests&) override {}
  QString describe() const override { return {}; }

 private:
  int index_;
  double distance_;
  int cluster_;
};

TEST_F(CanvasHandlesTest, APressGrabsTheFirstHandleInReach) {
  HandleList list;
  list.push_back(std::make_unique<FixedHandle>(HandleContext{document_, view_}, 0, 30.0));
  list.push_back(std::make_unique<FixedHandle>(HandleContext{document_, view_}, 1, 10.0));
  list.push_back(std::make_unique<FixedHandle>(HandleContext{document_, view_}, 2, 1.0));
  const std::unique_ptr<DragHandle> picked = pickHandle(std::move(list), QPointF());
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->id().index, 1);
  EXPECT_FALSE(pickHandle(HandleList{}, QPointF()));
}

TEST_F(CanvasHandlesTest, WithinAClusterThePressGrabsTheNearestHandleInReach) {
  const HandleContext context{document_, view_};
  HandleList list;
  list.push_back(std::make_unique<FixedHandle>(context, 0, 10.0, 1));
  list.push_back(std::make_unique<FixedHandle>(context, 1, 4.0, 1));
  list.push_back(std::make_unique<FixedHandle>(context, 2, 4.0, 1));   // a tie: the earlier wins
  list.push_back(std::make_unique<FixedHandle>(context, 3, 30.0, 1));  // out of reach
  list.push_back(std::make_unique<FixedHandle>(context, 4, 1.0));      // not of the cluster
  const std::unique_ptr<DragHandle> picked = pickHandle(std::move(list), QPointF());
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->id().index, 1);
}

TEST_F(CanvasHandlesTest, APressOnALimitSquareOrABufferCircleGrabsThatHandle) {
  constexpr int kJoint = 2;
  const JointLimits& limits = *document_.model().joints[kJoint].limits;
  const JointGauge gauge(document_.model(), document_.posture(), kJoint, view_);
  EXPECT_EQ(idAt(gauge.point(limits.upper)),
            (CanvasHandle{CanvasHandle::Kind::LimitUpper, kJoint}));
  EXPECT_EQ(idAt(gauge.point(limits.upper - limits.buffer)),
            (CanvasHandle{CanvasHandle::Kind::BufferUpper, kJoint}));
}

// A real canvas on the document, driven by mouse events.
class CanvasLimitDragTest : public ::testing::Test {
 protected:
  void SetUp() override {
    document_.setRunning(false);
    QObject::connect(&canvas_, &ArmCanvas::jointLimitsRequested,
                     [this](int joint, const JointLimits& limits) {
                       refusals_ += document_.setJointLimits(joint, limits);
                     });
    QObject::connect(&canvas_, &ArmCanvas::hoverTextChanged,
                     [this](const QString& text) { hoverText_ = text; });
    canvas_.resize(900, 700);
    canvas_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&canvas_));
    canvas_.fitToScene();
  }
  QPointF gaugePixel(int joint, double value) const {
    return JointGauge(document_.model(), document_.posture(), joint, canvas_.view()).point(value);
  }
  const JointLimits& limits(int joint) const { return *document_.model().joints[joint].limits; }

  SceneDocument document_;
  ArmCanvas canvas_{document_};
  QString refusals_;
  QString hoverText_;
};

TEST_F(CanvasLimitDragTest, QmaxDraggedFarBelowQminStopsJustAboveItAndSaysWhy) {
  constexpr int kJoint = 0;  // the prismatic joint, q in [-0.3, 0.8] m, buffer 0.05 m
  const JointLimits before = limits(kJoint);
  const QPointF square = gaugePixel(kJoint, before.upper);
  ASSERT_EQ(canvas_.handleAt(square), (CanvasHandle{CanvasHandle::Kind::LimitUpper, kJoint}));
  test::dragOnWidget(canvas_, square, gaugePixel(kJoint, before.lower - 0.4));
  EXPECT_EQ(refusals_, QString());
  const JointLimits after = limits(kJoint);
  EXPECT_DOUBLE_EQ(after.lower, before.lower);
  EXPECT_LT(after.lower, after.upper);
  EXPECT_NEAR(after.range(), JointLimitHandle::kMinRange, 1e-12);
  EXPECT_GE(after.buffer, 0.0);
  EXPECT_LE(after.buffer, 0.5 * after.range());
  EXPECT_EQ(validateArmModel(document_.model()), "");
  EXPECT_TRUE(hoverText_.contains("q_max stops at q_min + 0.01 m: the range must stay open"))
      << hoverText_.toStdString();
  EXPECT_TRUE(hoverText_.contains("buffer narrows to half the range")) << hoverText_.toStdString();
}

TEST_F(CanvasLimitDragTest, OnExample27APressOnTheUpperLimitSquareGrabsTheLimit) {
  ASSERT_EQ(document_.loadScenario(readScenario(":/scenarios/example-2.7.json")), QString());
  document_.setRunning(false);
  canvas_.fitToScene();
  constexpr int kJoint = 1;  // q2 <= 0.1 rad, buffer tau = 0.02 rad
  const JointLimits before = limits(kJoint);
  ASSERT_EQ(before.buffer, 0.02);
  const QPointF square = gaugePixel(kJoint, before.upper);
  const QPointF circle = gaugePixel(kJoint, before.upper - before.buffer);
  const QPointF apart = circle - square;
  const double pixelsApart = std::hypot(apart.x(), apart.y());
  ASSERT_LT(pixelsApart, 3.0);
  // On the square, 3 px from its centre toward the circle: nearer the circle's centre.
  const QPointF press = square + (3.0 / pixelsApart) * apart;
  EXPECT_EQ(canvas_.handleAt(press), (CanvasHandle{CanvasHandle::Kind::LimitUpper, kJoint}));
  EXPECT_EQ(canvas_.handleAt(square), (CanvasHandle{CanvasHandle::Kind::LimitUpper, kJoint}));
  // The drag moves the limit, and the buffer stays.
  test::dragOnWidget(canvas_, press, gaugePixel(kJoint, before.upper + 0.3));
  EXPECT_EQ(refusals_, QString());
  const JointLimits after = limits(kJoint);
  EXPECT_NEAR(after.upper, before.upper + 0.3, 0.05);
  EXPECT_EQ(after.buffer, before.buffer);
  EXPECT_EQ(after.lower, before.lower);
}

}  // namespace
}  // namespace redlab::gui
