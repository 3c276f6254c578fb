// A frame of the lab session, as the app runs it 60 times a second, allocates nothing once warm.

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "allocation_counter.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/methods/solvers/augmented_jacobian.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "redlab/methods/solvers/null_space_projection.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/solvers/row_rank_pseudo_inverse.h"
#include "redlab/methods/solvers/saturation_in_null_space.h"
#include "redlab/methods/solvers/selectively_damped.h"
#include "redlab/methods/solvers/singularity_robust_priority.h"
#include "redlab/methods/solvers/task_priority.h"
#include "redlab/methods/solvers/weighted_least_norm.h"
#include "redlab/methods/tasks/additional_task.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/session/lab_session.h"

#include "sample_arms.h"

namespace redlab {
namespace {

using namespace allocation;

// A frame of the lab session as the desktop app runs it 60 times a second: obstacles moved by
// Box2D, the live step of the scene's arm and of every compare ghost among them, the Box2D
// check of each arm, the running figures and the traces. Warm-up fills the ten-second traces
// once (every slot then has its vectors), after which a frame allocates nothing.
void expectSessionFramesAllocateNothing(LabSession& session) {
  ASSERT_TRUE(session.anyObstacleMoving());
  const int warmUp = static_cast<int>(kTraceSeconds / session.liveOptions().timeStep) + 60;
  for (int k = 0; k < warmUp; ++k)
    session.step();
  const AllocationCount count = countAllocations([&] {
    for (int k = 0; k < kMeasuredSolves; ++k)
      session.step();
  });
  EXPECT_EQ(count.operatorNew, 0) << "operator new calls in " << kMeasuredSolves << " frames";
  EXPECT_EQ(count.malloc, 0) << "malloc-family calls in " << kMeasuredSolves << " frames";
  EXPECT_FALSE(session.statusIsError()) << session.status();
  EXPECT_TRUE(session.posture().allFinite());
}

TEST(SessionFrame, MovingObstaclesAllocateNothingPerFrame) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.9, 0.5)}).ok());
  ASSERT_TRUE(session.apply(edit::SetObstacleVelocity{0, Eigen::Vector2d(0.3, 0.2)}).ok());
  ASSERT_TRUE(session.apply(edit::AddObstacle{Eigen::Vector2d(-0.6, 0.8), 0.1}).ok());
  ASSERT_TRUE(session.apply(edit::SetObstacleVelocity{1, Eigen::Vector2d(-0.2, 0.4)}).ok());
  expectSessionFramesAllocateNothing(session);
}

TEST(SessionFrame, TwoCompareGhostsAmongMovingObstaclesAllocateNothingPerFrame) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::AddVariant{"config"}).ok());
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::DampedLeastSquares}).ok());
  ASSERT_TRUE(session.apply(edit::AddVariant{"dls"}).ok());
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::PseudoInverse}).ok());
  ASSERT_EQ(session.ghosts().size(), 2u);
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.8, 0.6)}).ok());
  ASSERT_TRUE(session.apply(edit::SetObstacleVelocity{0, Eigen::Vector2d(-0.3, 0.25)}).ok());
  expectSessionFramesAllocateNothing(session);
  EXPECT_EQ(session.ghosts()[0].trace.size(), session.trace().size());
}

}  // namespace
}  // namespace redlab
