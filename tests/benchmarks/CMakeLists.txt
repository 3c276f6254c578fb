# Google Benchmark timings of the kinematics and the velocity solvers (see the README's
# performance section). Timings are only meaningful in an optimised build.
find_package(benchmark REQUIRED)

if(NOT CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  message(WARNING "redlab_benchmarks is built with CMAKE_BUILD_TYPE='${CMAKE_BUILD_TYPE}'; "
                  "its timings only mean something in Release")
endif()

add_executable(redlab_benchmarks
  kinematics_benchmarks.cpp
  solver_benchmarks.cpp
  control_cycle_benchmarks.cpp
  trajectory_benchmarks.cpp
  session_benchmarks.cpp
  path_benchmarks.cpp
  broad_phase_benchmarks.cpp
)
# The sample arms, problems and scenes come from tests/support/, shared with the tests (the
# GoogleTest assertions live apart, in matrix_assertions.h, so the benchmarks need no gtest).
target_include_directories(redlab_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(redlab_benchmarks PRIVATE redlab::core benchmark::benchmark
                                                benchmark::benchmark_main)
# One batch: the timed code lives in the core library, compiled apart, so batching the
# files changes only how often Eigen's and Google Benchmark's headers are parsed.
redlab_unity(redlab_benchmarks)

# Only proves the program runs; a timed test on a shared machine would be flaky.
add_test(NAME redlab_benchmarks_smoke
         COMMAND redlab_benchmarks --benchmark_min_time=0.001)
set_tests_properties(redlab_benchmarks_smoke PROPERTIES LABELS benchmark TIMEOUT 120)

if(REDLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
