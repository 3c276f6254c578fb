include(GoogleTest)

# Shared sample arms and helpers for every test program.
add_library(redlab_test_support INTERFACE)
target_include_directories(redlab_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(redlab_test_support INTERFACE redlab::core GTest::gtest)

add_executable(core_tests
  core/book_examples_test.cpp
  core/position_examples_test.cpp
  core/kinematics_test.cpp
  core/jacobian_analysis_test.cpp
  core/solver_properties_test.cpp
  core/costs_test.cpp
  core/scenario_test.cpp
  core/collision_check_test.cpp
  core/live_step_test.cpp
  core/comparison_test.cpp
  core/obstacle_motion_test.cpp
  core/self_motion_test.cpp
)
target_link_libraries(core_tests PRIVATE redlab_test_support GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# Replaces the global operator new to count allocations, so it is a program of its own.
add_executable(no_allocation_test core/no_allocation_test.cpp)
target_link_libraries(no_allocation_test PRIVATE redlab_test_support GTest::gtest_main)
gtest_discover_tests(no_allocation_test DISCOVERY_TIMEOUT 60)

add_subdirectory(cli)

if(REDLAB_BUILD_GUI)
  add_subdirectory(widgets)
endif()

if(REDLAB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
