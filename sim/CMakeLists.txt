# srpgnc::sim: the closed loop (truth dynamics, events, zero-order hold, samples, convergence,
# CVODE) and the allocating ground tools (polyhedron tables, shape harmonics). No YAML, no files.
find_package(SUNDIALS 6.4 REQUIRED)
add_library(srpgnc_sim
    src/cvode_integrator.cpp
    src/sim_config.cpp
    src/events.cpp
    src/truth_dynamics.cpp
    src/zero_order_hold.cpp
    src/sample.cpp
    src/convergence.cpp
    src/simulate.cpp
    src/polyhedron_model.cpp
    src/shape_harmonics.cpp)
add_library(srpgnc::sim ALIAS srpgnc_sim)
set_target_properties(srpgnc_sim PROPERTIES EXPORT_NAME sim POSITION_INDEPENDENT_CODE ON)
target_include_directories(srpgnc_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:include>)
target_link_libraries(srpgnc_sim PUBLIC srpgnc::srpgnc PRIVATE $<BUILD_INTERFACE:srpgnc_warnings>
    SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunnonlinsolfixedpoint_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
