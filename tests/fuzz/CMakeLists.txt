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

# The command line of redundancy-cli: runCli() from the redlab_cli library, fed argument
# vectors (the input split at NUL bytes and newlines).
add_executable(cli_args_fuzzer cli_args_fuzzer.cpp)
target_link_libraries(cli_args_fuzzer PRIVATE redlab_cli)
target_compile_options(cli_args_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(cli_args_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
