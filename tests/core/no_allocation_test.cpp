// Proves that a warmed-up control cycle (J_e, then one velocity solve) touches the heap not at
// all, so it can run in a real-time loop. The program replaces the global allocation functions
// with counting ones, which is why it is an executable of its own.
//
// Two layers are counted. Every form of operator new catches std::string, std::vector and
// friends. Eigen, however, allocates its dynamic matrices with std::malloc, not operator new,
// so on glibc the malloc family is replaced too, forwarding to glibc's own __libc_* entry
// points. Under AddressSanitizer the sanitizer owns malloc, so only operator new is counted
// there and the check that needs the malloc layer is skipped.

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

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

#if defined(__SANITIZE_ADDRESS__)
#define REDLAB_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REDLAB_ASAN 1
#endif
#endif

#if defined(__GLIBC__) && !defined(REDLAB_ASAN)
#define REDLAB_COUNT_MALLOC 1
#endif

namespace {

// Counting is switched on only around the measured loop, so GoogleTest's own allocations and
// the warm-up do not count.
std::atomic<bool> countingEnabled{false};
std::atomic<long> operatorNewCalls{0};
std::atomic<long> mallocCalls{0};

void noteOperatorNew() {
  if (countingEnabled.load(std::memory_order_relaxed))
    operatorNewCalls.fetch_add(1, std::memory_order_relaxed);
}

void noteMalloc() {
  if (countingEnabled.load(std::memory_order_relaxed))
    mallocCalls.fetch_add(1, std::memory_order_relaxed);
}

void* allocateOrNull(std::size_t size) {
  noteOperatorNew();
  return std::malloc(size == 0 ? 1 : size);
}

void* allocateOrThrow(std::size_t size) {
  if (void* memory = allocateOrNull(size))
    return memory;
  throw std::bad_alloc();
}

void* allocateAlignedOrNull(std::size_t size, std::align_val_t alignment) {
  noteOperatorNew();
  const auto align = static_cast<std::size_t>(alignment);
  // aligned_alloc wants the size to be a multiple of the alignment.
  const std::size_t rounded = (size + align - 1) / align * align;
  return std::aligned_alloc(align, rounded == 0 ? align : rounded);
}

void* allocateAlignedOrThrow(std::size_t size, std::align_val_t alignment) {
  if (void* memory = allocateAlignedOrNull(size, alignment))
    return memory;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) {
  return allocateOrThrow(size);
}
void* operator new[](std::size_t size) {
  return allocateOrThrow(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return allocateOrNull(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return allocateOrNull(size);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return allocateAlignedOrThrow(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return allocateAlignedOrThrow(size, alignment);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocateAlignedOrNull(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocateAlignedOrNull(size, alignment);
}

void operator delete(void* memory) noexcept {
  std::free(memory);
}
void operator delete[](void* memory) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::size_t) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::size_t) noexcept {
  std::free(memory);
}
void operator delete(void* memory, const std::nothrow_t&) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, const std::nothrow_t&) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::align_val_t) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::align_val_t) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::size_t, std::align_val_t) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::size_t, std::align_val_t) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(memory);
}

#ifdef REDLAB_COUNT_MALLOC
// glibc documents replacing malloc by defining these functions in the program; forwarding to
// its __libc_* entry points keeps one heap, so memory may cross between the two layers freely.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* memory, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* memory);

void* malloc(std::size_t size) noexcept {
  noteMalloc();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  noteMalloc();
  return __libc_calloc(count, size);
}
void* realloc(void* memory, std::size_t size) noexcept {
  noteMalloc();
  return __libc_realloc(memory, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  noteMalloc();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  noteMalloc();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** memory, std::size_t alignment, std::size_t size) noexcept {
  noteMalloc();
  const bool powerOfTwo = alignment != 0 && (alignment & (alignment - 1)) == 0;
  if (!powerOfTwo || alignment % sizeof(void*) != 0)
    return EINVAL;
  void* result = __libc_memalign(alignment, size);
  if (result == nullptr)
    return ENOMEM;
  *memory = result;
  return 0;
}
void free(void* memory) noexcept {
  __libc_free(memory);
}
}
#endif

namespace redlab {
namespace {

struct AllocationCount {
  long operatorNew{0};
  long malloc{0};
};

template <typename Work>
AllocationCount countAllocations(Work&& work) {
  operatorNewCalls = 0;
  mallocCalls = 0;
  countingEnabled = true;
  work();
  countingEnabled = false;
  return {operatorNewCalls.load(), mallocCalls.load()};
}

constexpr int kMeasuredSolves = 100;

// One warm-up call sizes every workspace and result; the measured calls must reuse them.
template <typename Solve>
void expectNoAllocationsAfterWarmUp(Solve&& solve) {
  solve();
  const AllocationCount count = countAllocations([&] {
    for (int i = 0; i < kMeasuredSolves; ++i)
      solve();
  });
  EXPECT_EQ(count.operatorNew, 0) << "operator new calls in " << kMeasuredSolves << " solves";
  EXPECT_EQ(count.malloc, 0) << "malloc-family calls in " << kMeasuredSolves << " solves";
}

// Keeps a pointer observable, so the compiler cannot drop an allocation as unused.
void* volatile escapedPointer = nullptr;

TEST(AllocationCounter, SeesOperatorNew) {
  const AllocationCount count = countAllocations([] {
    std::string text(100, 'x');
    escapedPointer = text.data();
  });
  EXPECT_GE(count.operatorNew, 1);
}

// Only where malloc itself is counted: under a sanitizer malloc belongs to the sanitizer's
// runtime, and that build checks memory errors rather than allocation counts.
#ifdef REDLAB_COUNT_MALLOC
TEST(AllocationCounter, SeesEigenAllocations) {
  const AllocationCount count = countAllocations([] {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(100);
    escapedPointer = v.data();
  });
  EXPECT_GE(count.malloc, 1);
}
#endif

// A regular posture of a seeded mixed R/P arm with m = 2, so every method succeeds; the
// augmented method gets r = n - 2 rows that hold the last joints (z = q_j, J_c = [0 I]).
struct Problem {
  ArmModel arm;
  Eigen::VectorXd q;
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd taskRate;
  Eigen::VectorXd secondary;
  TaskBlock orientation;
  TaskBlock lastJoints;
  TaskBlock allJoints;
};

Problem makeProblem(int n) {
  Problem p;
  p.arm = samples::randomArm(17, n);
  p.q = samples::randomPosture(p.arm, 23);
  endEffectorJacobian(p.arm, p.q, TaskSpace::Position, p.jacobian);
  p.taskRate = Eigen::Vector2d(0.3, -0.2);
  p.secondary = Eigen::VectorXd::LinSpaced(n, -0.5, 0.5);
  OrientationTask(0.1).evaluate(p.arm, p.q, {}, p.orientation);
  JointPositionTask().evaluate(p.arm, p.q, {}, p.allJoints);
  const int r = n - 2;
  p.lastJoints.resize(r, n);
  p.lastJoints.jacobian.rightCols(r).setIdentity();
  p.lastJoints.weights.setOnes();
  return p;
}

struct Case {
  int joints;
  bool singularValues;
};

void PrintTo(const Case& c, std::ostream* out) {
  *out << "n = " << c.joints << (c.singularValues ? ", with singular values" : "");
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return "n" + std::to_string(info.param.joints) +
         (info.param.singularValues ? "_WithSingularValues" : "_Default");
}

class WarmSolve : public ::testing::TestWithParam<Case> {
 protected:
  bool singularValues() const { return GetParam().singularValues; }
  Problem p = makeProblem(GetParam().joints);
};

TEST_P(WarmSolve, EndEffectorJacobian) {
  Eigen::MatrixXd jacobian;
  for (TaskSpace space : {TaskSpace::Position, TaskSpace::PositionOrientation})
    expectNoAllocationsAfterWarmUp([&] { endEffectorJacobian(p.arm, p.q, space, jacobian); });
}

TEST_P(WarmSolve, PseudoInverse) {
  PseudoInverseSolver solver;
  PseudoInverseResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

TEST_P(WarmSolve, RowRank) {
  RowRankOptions options;
  options.computeSingularValues = singularValues();
  RowRankPseudoInverseSolver solver(options);
  RowRankResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

TEST_P(WarmSolve, NullSpaceExactAndDamped) {
  for (double lambda : {0.0, 0.1}) {
    NullSpaceProjectionOptions options;
    options.lambda = lambda;
    NullSpaceProjectionSolver solver(options);
    NullSpaceProjectionResult result;
    expectNoAllocationsAfterWarmUp(
        [&] { solver.solve(p.jacobian, p.taskRate, p.secondary, result); });
    EXPECT_TRUE(result.ok()) << result.message;
  }
}

TEST_P(WarmSolve, Augmented) {
  AugmentedJacobianOptions options;
  options.computeSingularValues = singularValues();
  AugmentedJacobianSolver solver(options);
  AugmentedJacobianResult result;
  expectNoAllocationsAfterWarmUp(
      [&] { solver.solve(p.jacobian, p.taskRate, p.lastJoints, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

TEST_P(WarmSolve, DampedLeastSquares) {
  DampedLeastSquaresOptions options;
  options.computeSingularValues = singularValues();
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

// The orientation row alone leaves m + 1 < n rows (task-space form for n = 20); all joints as
// a task gives m + n > n rows (joint-space form), so both factorisations are covered.
TEST_P(WarmSolve, ConfigurationControlInBothForms) {
  ConfigurationControlOptions options;
  options.computeSingularValues = singularValues();
  for (const TaskBlock* extra : {&p.orientation, &p.allJoints}) {
    ConfigurationControlSolver solver(options);
    ConfigurationControlResult result;
    expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, *extra, result); });
    EXPECT_TRUE(result.ok()) << result.message;
  }
}

// The methods beyond chapter 2, with one secondary row (the orientation) where they take one,
// undamped and damped, as a run of the book's arms solves them at every step.
template <typename Solver, typename Options, typename Result>
void expectPriorityMethodAllocatesNothing(const Problem& p) {
  for (double lambda : {0.0, 0.05}) {
    Options options;
    options.lambda = lambda;
    Solver solver(options);
    Result result;
    expectNoAllocationsAfterWarmUp(
        [&] { solver.solve(p.jacobian, p.taskRate, p.orientation, result); });
    EXPECT_TRUE(result.ok()) << result.message;
  }
}

TEST_P(WarmSolve, TaskPriority) {
  expectPriorityMethodAllocatesNothing<TaskPrioritySolver, TaskPriorityOptions, TaskPriorityResult>(
      p);
}

TEST_P(WarmSolve, SingularityRobustPriority) {
  expectPriorityMethodAllocatesNothing<SingularityRobustPrioritySolver,
                                       SingularityRobustPriorityOptions,
                                       SingularityRobustPriorityResult>(p);
}

// The weights are formed from the posture at every step too.
TEST_P(WarmSolve, WeightedLeastNormWithItsWeights) {
  ArmModel limited = p.arm;
  for (Joint& joint : limited.joints)
    joint.limits = JointLimits{-100.0, 100.0, 0.0};
  JointLimitWeights weights;
  WeightedLeastNormSolver solver;
  WeightedLeastNormResult result;
  expectNoAllocationsAfterWarmUp([&] {
    computeJointLimitWeights(limited, p.q, nullptr, weights);
    solver.solve(p.jacobian, p.taskRate, weights.weights, result);
  });
  EXPECT_TRUE(weights.ok()) << weights.message;
  EXPECT_TRUE(result.ok()) << result.message;
}

TEST_P(WarmSolve, SelectivelyDamped) {
  SelectivelyDampedSolver solver;
  SelectivelyDampedResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(p.jacobian, p.taskRate, result); });
  EXPECT_TRUE(result.ok()) << result.message;
}

// Wide bounds take one pass; tight ones saturate joints until J W loses rank (its worst case).
TEST_P(WarmSolve, SaturationInNullSpaceOnePassAndWorstCase) {
  const int n = static_cast<int>(p.jacobian.cols());
  for (double bound : {100.0, 1e-4}) {
    const Eigen::VectorXd upper = Eigen::VectorXd::Constant(n, bound);
    const Eigen::VectorXd lower = -upper;
    SaturationInNullSpaceSolver solver;
    SaturationInNullSpaceResult result;
    expectNoAllocationsAfterWarmUp(
        [&] { solver.solve(p.jacobian, p.taskRate, lower, upper, result); });
    EXPECT_TRUE(result.ok()) << result.message;
    EXPECT_EQ(result.iterations > 1, bound < 1.0);
  }
}

// Every method of the catalogue, each a test of its own so that a failure names the method
// that allocates. A method that reads the joint limits begins each step from the posture, as
// the live loop and runTrajectory() do, and that step must not allocate either.
using ResolveCase = std::tuple<Case, Method>;

class WarmResolve : public ::testing::TestWithParam<ResolveCase> {
 protected:
  Problem p = makeProblem(std::get<0>(GetParam()).joints);
};

TEST_P(WarmResolve, EveryMethod) {
  const Method method = std::get<1>(GetParam());
  const MethodInfo& info = methodInfo(method);
  ResolverSettings settings;
  settings.method = method;
  settings.computeSingularValues = std::get<0>(GetParam()).singularValues;
  VelocityResolver resolver(settings);
  // Augmented needs exactly r = n - m task rows (Eq. 2.36); the others take the orientation.
  const TaskBlock& extra = info.needsRedundancyRows ? p.lastJoints : p.orientation;
  const Eigen::VectorXd noSecondary;
  const Eigen::VectorXd& secondary = info.usesSecondaryVector ? p.secondary : noSecondary;
  ArmModel limited = p.arm;
  for (Joint& joint : limited.joints)
    joint.limits = JointLimits{-100.0, 100.0, 0.0};
  constexpr double kTimeStep = 0.01;
  Resolution out;
  expectNoAllocationsAfterWarmUp([&] {
    if (info.usesJointLimits)
      resolver.beginStep(limited, p.q, kTimeStep);
    resolver.resolve(p.jacobian, p.taskRate, extra, secondary, out);
  });
  EXPECT_TRUE(out.ok()) << out.message;
}

std::vector<Method> catalogueMethods() {
  std::vector<Method> methods;
  for (const MethodInfo& info : methodCatalogue())
    methods.push_back(info.method);
  return methods;
}

std::string resolveCaseName(const ::testing::TestParamInfo<ResolveCase>& info) {
  const ::testing::TestParamInfo<Case> sizeInfo(std::get<0>(info.param), info.index);
  return caseName(sizeInfo) + "_" + methodInfo(std::get<1>(info.param)).key;
}

const auto kCases =
    ::testing::Values(Case{3, false}, Case{3, true}, Case{20, false}, Case{20, true});
INSTANTIATE_TEST_SUITE_P(Sizes, WarmSolve, kCases, caseName);
INSTANTIATE_TEST_SUITE_P(Sizes, WarmResolve,
                         ::testing::Combine(kCases, ::testing::ValuesIn(catalogueMethods())),
                         resolveCaseName);
// Step 4 of a run with obstacle avoidance, as runTrajectory() repeats it: the task's critical
// points and rows, the stacking (whose name "orientation + obstacles" is too long for the
// small-string buffer) and configuration control. n = 3 is Example 2.9's arm; n = 20 has ten
// obstacles on its frame points, so every pair is active.
class WarmObstacleStep : public ::testing::TestWithParam<int> {};

TEST_P(WarmObstacleStep, ResolveRatesWithTheObstacleTask) {
  const int n = GetParam();
  RedundancyProblem problem;
  Eigen::VectorXd q;
  std::vector<Obstacle> obstacles;
  if (n == 3) {
    problem.model = prrArm();
    q = Eigen::Vector3d(0.2, 0.2, 0.3);  // link 2 passes 0.08 m from the centre
    Obstacle obstacle;
    obstacle.centre = Eigen::Vector2d(0.6, 0.0);
    obstacle.radius = 0.15;
    obstacle.links = {1};
    obstacles.push_back(obstacle);
  } else {
    problem.model = samples::randomArm(17, n);
    q = Eigen::VectorXd::Constant(n, 0.1);
    const Eigen::Matrix2Xd points = framePoints(problem.model, q);
    for (int j = 0; j < 10; ++j) {
      Obstacle obstacle;
      obstacle.centre = points.col(1 + j);
      obstacle.radius = 0.05;
      obstacles.push_back(obstacle);
    }
  }
  problem.settings.method = Method::ConfigurationControl;
  problem.tasks.push_back(std::make_shared<OrientationTask>(0.0));
  problem.tasks.push_back(std::make_shared<ObstacleAvoidanceTask>(1000.0));
  ResolverSettings settings = problem.settings;
  settings.computeSingularValues = true;
  VelocityResolver resolver(settings);
  const Eigen::VectorXd taskRate = Eigen::Vector2d(0.1, 0.0);
  RateStep step;
  expectNoAllocationsAfterWarmUp(
      [&] { resolveRates(problem, obstacles, resolver, q, taskRate, step); });
  EXPECT_TRUE(step.resolution.ok()) << step.resolution.message;
  EXPECT_GT(step.blocks[1].activeRows(), 0);
  EXPECT_EQ(step.extra.name, "orientation + obstacles");
}

INSTANTIATE_TEST_SUITE_P(Sizes, WarmObstacleStep, ::testing::Values(3, 20),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "n" + std::to_string(info.param);
                         });

// Failure results carry a message; after the first failure its storage must be reused too.
class WarmFailure : public ::testing::Test {
 protected:
  ArmModel arm = prrArm();
  // Example 2.2 (b): links stretched along y, J_e has rank 1.
  Eigen::VectorXd q = Eigen::Vector3d(0.25, kPi / 2.0, 0.0);
  Eigen::MatrixXd jacobian = endEffectorJacobian(arm, q);
  Eigen::VectorXd taskRate = Eigen::Vector2d(0.5, 0.0);
};

TEST_F(WarmFailure, RowRankAtTheSingularPosture) {
  RowRankPseudoInverseSolver solver;
  RowRankResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(jacobian, taskRate, result); });
  EXPECT_EQ(result.status, SolveStatus::SingularMatrix);
}

TEST_F(WarmFailure, UndampedLeastSquaresAtTheSingularPosture) {
  DampedLeastSquaresOptions options;
  options.lambda = 0.0;
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(jacobian, taskRate, result); });
  EXPECT_EQ(result.status, SolveStatus::SingularMatrix);
}

TEST_F(WarmFailure, AugmentedAtTheSingularPosture) {
  TaskBlock orientation;
  OrientationTask(0.0).evaluate(arm, q, {}, orientation);
  AugmentedJacobianSolver solver;
  AugmentedJacobianResult result;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(jacobian, taskRate, orientation, result); });
  EXPECT_EQ(result.status, SolveStatus::KinematicSingularity);
}

TEST_F(WarmFailure, ResolverRowRankAtTheSingularPosture) {
  ResolverSettings settings;
  settings.method = Method::RowRank;
  VelocityResolver resolver(settings);
  const TaskBlock none;
  const Eigen::VectorXd noSecondary;
  Resolution out;
  expectNoAllocationsAfterWarmUp(
      [&] { resolver.resolve(jacobian, taskRate, none, noSecondary, out); });
  EXPECT_EQ(out.status, SolveStatus::SingularMatrix);
}

TEST_F(WarmFailure, ConfigurationControlWithoutDamping) {
  ConfigurationControlOptions options;
  options.dampingWeights = Eigen::Vector3d::Zero();
  ConfigurationControlSolver solver(options);
  ConfigurationControlResult result;
  const TaskBlock none;
  expectNoAllocationsAfterWarmUp([&] { solver.solve(jacobian, taskRate, none, result); });
  EXPECT_EQ(result.status, SolveStatus::SingularMatrix);
}

// A controller warms up at a regular posture; the first singular posture it meets later must
// not allocate either, which is why every result reserves its message storage on first use.
// (The augmented method is left out: its first singular J_a sizes the SVD it uses to tell a
// kinematic from an algorithmic singularity.)
class FirstSingularity : public WarmFailure {
 protected:
  // Example 2.2 (a), a regular posture of the same arm.
  Eigen::MatrixXd regularJacobian =
      endEffectorJacobian(arm, Eigen::Vector3d(0.25, kPi / 12.0, kPi / 3.0));

  template <typename Solve>
  void expectNoAllocationsAtTheFirstSingularity(Solve&& solve) {
    ASSERT_TRUE(solve(regularJacobian));
    bool solved = true;
    const AllocationCount count = countAllocations([&] { solved = solve(jacobian); });
    EXPECT_FALSE(solved);
    EXPECT_EQ(count.operatorNew, 0);
    EXPECT_EQ(count.malloc, 0);
  }
};

TEST_F(FirstSingularity, RowRank) {
  RowRankPseudoInverseSolver solver;
  RowRankResult result;
  expectNoAllocationsAtTheFirstSingularity([&](const Eigen::MatrixXd& j) {
    solver.solve(j, taskRate, result);
    return result.ok();
  });
}

TEST_F(FirstSingularity, UndampedLeastSquares) {
  DampedLeastSquaresOptions options;
  options.lambda = 0.0;
  DampedLeastSquaresSolver solver(options);
  DampedLeastSquaresResult result;
  expectNoAllocationsAtTheFirstSingularity([&](const Eigen::MatrixXd& j) {
    solver.solve(j, taskRate, result);
    return result.ok();
  });
}

TEST_F(FirstSingularity, ConfigurationControlWithoutDamping) {
  ConfigurationControlOptions options;
  options.dampingWeights = Eigen::Vector3d::Zero();
  ConfigurationControlSolver solver(options);
  ConfigurationControlResult result;
  // With the orientation row [0 1 1], S = [J_e; J_c] is square: regular at Example 2.2 (a),
  // singular where J_e loses rank.
  TaskBlock orientation;
  OrientationTask(0.0).evaluate(arm, q, {}, orientation);
  expectNoAllocationsAtTheFirstSingularity([&](const Eigen::MatrixXd& j) {
    solver.solve(j, taskRate, orientation, result);
    return result.ok();
  });
}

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
