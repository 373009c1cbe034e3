find_package(yaml-cpp REQUIRED)

# App layer shared by the executable and its tests: YAML, units, errors with file/key/value.
add_library(srpgnc_app STATIC
    common/yaml_reader.cpp
    common/epoch_parse.cpp
    common/body_file.cpp
    common/cli_args.cpp
    common/sha256.cpp
    common/mesh_file.cpp
    common/sh_file.cpp
    common/shape_field.cpp
)
target_include_directories(srpgnc_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(srpgnc_app PUBLIC srpgnc::srpgnc yaml-cpp PRIVATE srpgnc_warnings)

add_executable(srpgnc_cli srpgnc/main.cpp srpgnc/cmd_basic.cpp srpgnc/cmd_gravity.cpp)
set_target_properties(srpgnc_cli PROPERTIES OUTPUT_NAME srpgnc)
target_link_libraries(srpgnc_cli PRIVATE srpgnc_app srpgnc_warnings)
