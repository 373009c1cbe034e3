# srpgnc::sim: the closed loop (truth dynamics, events, zero-order hold, samples, convergence,
# the SUNDIALS integrators CVODE and ARKODE). No YAML, no files.
find_package(SUNDIALS 6.4 REQUIRED)
srpgnc_add_layer(sim SOURCES
    src/sundials_integrator.cpp
    src/dormand_prince.cpp
    src/sim_config.cpp
    src/events.cpp
    src/truth_dynamics.cpp
    src/zero_order_hold.cpp
    src/navigation.cpp
    src/sample.cpp
    src/convergence.cpp
    src/simulate.cpp)
target_link_libraries(srpgnc_sim PUBLIC srpgnc::ground PRIVATE
    SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunnonlinsolfixedpoint_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared $<BUILD_INTERFACE:srpgnc_product_options>)
