# srpgnc::io: YAML scenarios -> sim::SimConfig, body, mesh and coefficient files, epochs,
# SHA-256, output writers. Exceptions (InputError: file, key, value) live here.
find_package(yaml-cpp REQUIRED)
add_library(srpgnc_io
    src/yaml_reader.cpp
    src/epoch_parse.cpp
    src/body_file.cpp
    src/sha256.cpp
    src/mesh_file.cpp
    src/sh_file.cpp
    src/shape_field.cpp
    src/scenario.cpp
    src/run_outputs.cpp)
add_library(srpgnc::io ALIAS srpgnc_io)
set_target_properties(srpgnc_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_include_directories(srpgnc_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:include>)
target_link_libraries(srpgnc_io PUBLIC srpgnc::sim yaml-cpp PRIVATE $<BUILD_INTERFACE:srpgnc_warnings>)
