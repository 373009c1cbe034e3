find_package(yaml-cpp REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)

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
    common/cvode_integrator.cpp
    common/scenario.cpp
    common/simulation.cpp
    common/run_outputs.cpp
)
target_include_directories(srpgnc_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(srpgnc_app PUBLIC srpgnc::srpgnc yaml-cpp PRIVATE srpgnc_warnings
    SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunnonlinsolfixedpoint_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)

# The default scenario (paper S2) is embedded in the executable so that `srpgnc run` works with
# no argument; its relative paths resolve against the scenario's folder in this source tree.
set(SRPGNC_DEFAULT_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/paper/s2_stationkeeping_qlaw.yaml)
set(SRPGNC_EMBED ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_default_scenario.inc)
add_custom_command(OUTPUT ${SRPGNC_EMBED}
    COMMAND ${CMAKE_COMMAND} -DIN=${SRPGNC_DEFAULT_SCENARIO} -DOUT=${SRPGNC_EMBED}
            -DDIR=${PROJECT_SOURCE_DIR}/scenarios/paper -P ${PROJECT_SOURCE_DIR}/cmake/embed_scenario.cmake
    DEPENDS ${SRPGNC_DEFAULT_SCENARIO} ${PROJECT_SOURCE_DIR}/cmake/embed_scenario.cmake)

add_executable(srpgnc_cli srpgnc/main.cpp srpgnc/cmd_basic.cpp srpgnc/cmd_gravity.cpp srpgnc/cmd_run.cpp ${SRPGNC_EMBED})
target_include_directories(srpgnc_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_target_properties(srpgnc_cli PROPERTIES OUTPUT_NAME srpgnc)
target_link_libraries(srpgnc_cli PRIVATE srpgnc_app srpgnc_warnings)
