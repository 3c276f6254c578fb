# A project of someone else's that uses the installed core: configured with
# -DCMAKE_PREFIX_PATH=<prefix> (scripts/lab install-check), it must find RedundancyLab::core
# and its dependencies through find_package alone, without this repository's sources.
cmake_minimum_required(VERSION 3.20)
project(RedundancyLabConsumer LANGUAGES CXX)

find_package(RedundancyLab 0.2 REQUIRED)

add_executable(consumer consumer.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
target_link_libraries(consumer PRIVATE RedundancyLab::core)

# A program written for 0.1, whose headers sat directly under redlab/: the forwarding headers
# installed at those paths keep it compiling.
add_executable(consumer_of_0_1_headers consumer_of_0_1_headers.cpp)
target_compile_features(consumer_of_0_1_headers PRIVATE cxx_std_17)
target_link_libraries(consumer_of_0_1_headers PRIVATE RedundancyLab::core)
