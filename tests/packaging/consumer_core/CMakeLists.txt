# A downstream project that needs the flight core and the ground tools only
# (tests/packaging/check.sh configures it with SUNDIALS and yaml-cpp made unfindable).
cmake_minimum_required(VERSION 3.25)
project(srpgnc_consumer_core LANGUAGES CXX)
find_package(srpgnc 0.1 REQUIRED COMPONENTS ground)
add_executable(consumer_core ../consumer/main.cpp)
target_link_libraries(consumer_core PRIVATE srpgnc::srpgnc)
add_executable(consumer_ground ground.cpp)
target_link_libraries(consumer_ground PRIVATE srpgnc::ground)
