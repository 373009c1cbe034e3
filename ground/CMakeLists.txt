# srpgnc::ground: the allocating ground tools of the flight core's models (polyhedron tables
# from a mesh, mass properties, spherical harmonics from a shape). Eigen only: no SUNDIALS, no
# YAML, no files.
srpgnc_add_layer(ground SOURCES
    src/polyhedron_model.cpp
    src/shape_harmonics.cpp
    src/shape_shadow.cpp
    src/shape_light.cpp)
target_link_libraries(srpgnc_ground PUBLIC srpgnc::srpgnc PRIVATE $<BUILD_INTERFACE:srpgnc_product_options>)
# File by file, like the core (CMakeLists.txt).
if(SRPGNC_CORE_FILE_BY_FILE)
  set_target_properties(srpgnc_ground PROPERTIES UNITY_BUILD OFF)
endif()
