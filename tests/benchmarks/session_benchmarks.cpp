// One frame of the lab session (core/include/redlab/session/lab_session.h) without Qt: what
// the desktop app's document asks of the core 60 times a second in live mode.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "redlab/session/lab_session.h"
#include "sample_scenes.h"

namespace redlab {
namespace {

void require(const EditOutcome& outcome) {
  if (!outcome.ok())
    std::abort();
}

// The default scene (PRR arm, configuration control, joint limits and one obstacle) chasing
// a target that circles, so that every frame moves the arm.
void BM_SessionLiveFrame(benchmark::State& state) {
  LabSession session;
  int frame = 0;
  for (auto _ : state) {
    require(session.apply(edit::MoveTarget{samples::circlingTarget(frame++)}));
    session.step();
    benchmark::DoNotOptimize(session.posture().data());
  }
}
BENCHMARK(BM_SessionLiveFrame)->Unit(benchmark::kMicrosecond);

// The frame timings' worst case: 20 links, 10 obstacles guarding every link; the live step,
// the Box2D check of 200 pairs and the trace.
void BM_SessionLiveFrameTwentyLinksTenObstacles(benchmark::State& state) {
  LabSession session;
  require(session.apply(edit::LoadScene{samples::twentyLinksTenObstacles()}));
  int frame = 0;
  for (auto _ : state) {
    require(session.apply(edit::MoveTarget{samples::circlingTarget(frame++)}));
    session.step();
    benchmark::DoNotOptimize(session.posture().data());
  }
  state.counters["solver_us"] = session.timing().solverMicros;
  state.counters["box2d_us"] = session.timing().collisionMicros;
}
BENCHMARK(BM_SessionLiveFrameTwentyLinksTenObstacles)->Unit(benchmark::kMicrosecond);

// Compare mode among moving obstacles: the default scene with two ghosts (configuration
// control and DLS beside the pseudo-inverse) and its obstacle gliding, so that every frame
// moves it in Box2D and three arms avoid it.
void BM_SessionLiveFrameTwoGhostsMovingObstacle(benchmark::State& state) {
  LabSession session;
  require(session.apply(edit::AddVariant{"config"}));
  require(session.apply(edit::SetMethod{Method::DampedLeastSquares}));
  require(session.apply(edit::AddVariant{"dls"}));
  require(session.apply(edit::SetMethod{Method::PseudoInverse}));
  require(session.apply(edit::SetObstacleVelocity{0, Eigen::Vector2d(-0.3, 0.25)}));
  int frame = 0;
  for (auto _ : state) {
    require(session.apply(edit::MoveTarget{samples::circlingTarget(frame++)}));
    session.step();
    benchmark::DoNotOptimize(session.posture().data());
  }
}
BENCHMARK(BM_SessionLiveFrameTwoGhostsMovingObstacle)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace redlab
