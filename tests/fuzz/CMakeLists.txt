# libFuzzer targets. They need clang (-fsanitize=fuzzer); scripts/lab fuzz configures a build
# directory of its own with clang++ and builds the core with ASan and UBSan as well.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "REDLAB_BUILD_FUZZERS needs clang++ (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ in a separate build directory")
endif()

add_executable(scenario_fuzzer scenario_fuzzer.cpp)
target_link_libraries(scenario_fuzzer PRIVATE redlab::core)
target_compile_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
