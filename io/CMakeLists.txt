# srpgnc::io: YAML scenarios -> sim::SimConfig, body, mesh and coefficient files, epochs,
# SHA-256, output writers. Exceptions (InputError: file, key, value) live here.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)  # Debian nlohmann-json3-dev, header only: summary.json, campaign.json
srpgnc_add_layer(io SOURCES
    src/yaml_reader.cpp
    src/input_file.cpp
    src/epoch_parse.cpp
    src/body_file.cpp
    src/sha256.cpp
    src/mesh_file.cpp
    src/sh_file.cpp
    src/shape_field.cpp
    src/scenario_keys.cpp
    src/scenario.cpp
    src/output_file.cpp
    src/run_outputs.cpp
    src/run_writer.cpp
    src/campaign.cpp
    src/campaign_runner.cpp
    src/ccsds.cpp)
target_link_libraries(srpgnc_io PUBLIC srpgnc::sim yaml-cpp)
# Used in .cpp files only, header only: consumers of the installed package need nothing of it.
target_link_libraries(srpgnc_io PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                      $<BUILD_INTERFACE:srpgnc_product_options> $<BUILD_INTERFACE:srpgnc_ground_io_options>)
