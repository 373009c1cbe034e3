# A downstream project that finds an installed srpgnc and links it (tests/packaging/check.sh).
cmake_minimum_required(VERSION 3.25)
project(srpgnc_consumer LANGUAGES CXX)
find_package(srpgnc 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE srpgnc::srpgnc)
