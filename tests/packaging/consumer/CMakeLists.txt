# A downstream project that finds an installed srpgnc and links it (tests/packaging/check.sh):
# the flight core alone, and a closed loop from C++ through srpgnc::sim without any YAML file
# (the same source as examples/closed_loop.cpp).
cmake_minimum_required(VERSION 3.25)
project(srpgnc_consumer LANGUAGES CXX)
find_package(srpgnc 0.1 REQUIRED COMPONENTS sim io)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE srpgnc::srpgnc)
set(examples ${CMAKE_CURRENT_SOURCE_DIR}/../../../examples)
add_executable(consumer_closed_loop ${examples}/closed_loop.cpp)
target_include_directories(consumer_closed_loop PRIVATE ${examples})
target_link_libraries(consumer_closed_loop PRIVATE srpgnc::sim)
