cmake_minimum_required(VERSION 3.20)
project(RedundancyLab VERSION 0.2.0 LANGUAGES CXX)
# The day this version was released, for the AppStream metainfo (cmake/install.cmake).
set(REDLAB_RELEASE_DATE 2026-12-25)

# The core, the CLI and the core tests need only Eigen (and later Box2D); the desktop app and
# its widget tests need Qt. REDLAB_BUILD_GUI=OFF builds everything that works without Qt.
option(REDLAB_BUILD_GUI "Build the Qt desktop app and its widget tests" ON)
option(REDLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(REDLAB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(REDLAB_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets (tests/fuzz); clang only. scripts/lab fuzz sets this with REDLAB_SANITIZE.
option(REDLAB_BUILD_FUZZERS "Build the libFuzzer targets (needs clang++)" OFF)
# Unity batches for the core and the test programs: their files instantiate the same Eigen
# decompositions and GoogleTest templates again and again, and a batch of files compiles them
# once, which takes minutes off a clean build (CI builds them twice). Files must therefore not
# define the same names in anonymous namespaces; configuring with REDLAB_UNITY_BATCH=0 (one
# batch per target) shows any clash at once.
option(REDLAB_UNITY "Compile the core and the tests in unity batches" ON)
set(REDLAB_UNITY_BATCH 8 CACHE STRING "Files per unity batch (0: one batch per target)")
function(redlab_unity target)
  if(REDLAB_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                                               UNITY_BUILD_BATCH_SIZE ${REDLAB_UNITY_BATCH})
  endif()
endfunction()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(REDLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# Coverage instrumentation for the libraries the fuzzers drive (the core and the CLI's), so
# that the fuzzer is steered by their branches too. Only there: the test programs share the
# sanitized build directory and need none, and instrumenting them cost CI minutes.
function(redlab_fuzz_coverage target)
  if(REDLAB_BUILD_FUZZERS)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(box2d 2.4 REQUIRED)
# The exercise checker evaluates typed expressions (a Jacobian in q1..qn, l1..ln) with muparser.
find_package(muparser 2.3 REQUIRED)
find_package(CLI11 REQUIRED)

if(REDLAB_BUILD_GUI)
  # Qt must be found before QCustomPlot, whose package config expects its targets.
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets PrintSupport Test)
  find_package(QCustomPlot REQUIRED)
endif()

# Install directories (bin/, share/, include/, lib/) as Debian and the GNU standards lay them out;
# the core needs them for finding its installed scenarios.
include(GNUInstallDirs)

add_subdirectory(core)
if(REDLAB_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(REDLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(REDLAB_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# cmake --install, the package config for other projects, the man pages and the .deb.
include(cmake/install.cmake)
