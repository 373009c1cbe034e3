find_package(Threads REQUIRED)
# GoogleTest: the installed package, or built from its sources for a cross compile
# (SRPGNC_GTEST_SOURCE_DIR=/usr/src/googletest, Debian's libgtest-dev ships them).
set(SRPGNC_GTEST_SOURCE_DIR "" CACHE PATH "Build GoogleTest from these sources instead of find_package(GTest)")
if(SRPGNC_GTEST_SOURCE_DIR)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(${SRPGNC_GTEST_SOURCE_DIR} ${PROJECT_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)  # defines GTest::gtest_main
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# Extra compile options of the test executables only (the libraries they test keep the build
# type's): the release preset compiles the tests at -O1, which takes 40 % less time than -O3 and
# gives the same numbers (no fast-math, no contraction: the optimisation level does not change
# IEEE results), while the product they exercise stays as shipped.
set(SRPGNC_TEST_COMPILE_OPTIONS "" CACHE STRING "Compile options of the test executables only (e.g. -O1)")

# The headers nearly every test parses (GoogleTest, Eigen, the standard library: about 5 s of
# every compile) are compiled once, by this object library, and reused by every test executable
# (REUSE_FROM needs the same compile options: the tests' definitions and warnings are its own).
add_library(srpgnc_test_pch OBJECT support/pch_anchor.cpp)
target_link_libraries(srpgnc_test_pch PRIVATE srpgnc::srpgnc GTest::gtest srpgnc_warnings)
target_compile_options(srpgnc_test_pch PRIVATE ${SRPGNC_TEST_COMPILE_OPTIONS})
target_compile_definitions(srpgnc_test_pch PRIVATE SRPGNC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SRPGNC_SHARED_DIR="${SRPGNC_SHARED_DIR}"
                           SRPGNC_CLI="$<$<TARGET_EXISTS:srpgnc_cli>:$<TARGET_FILE:srpgnc_cli>>")
target_precompile_headers(srpgnc_test_pch PRIVATE
    <gtest/gtest.h> <Eigen/Dense> <algorithm> <array> <cmath> <cstdio> <filesystem> <fstream> <functional>
    <map> <memory> <random> <set> <sstream> <string> <vector>)

# One executable per domain keeps link times short and failures local.
function(srpgnc_add_test_exe name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE SRPGNC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SRPGNC_SHARED_DIR="${SRPGNC_SHARED_DIR}"
                             SRPGNC_CLI="$<$<TARGET_EXISTS:srpgnc_cli>:$<TARGET_FILE:srpgnc_cli>>")
  target_link_libraries(${name} PRIVATE srpgnc::srpgnc GTest::gtest_main srpgnc_warnings ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${SRPGNC_TEST_COMPILE_OPTIONS})
  target_precompile_headers(${name} REUSE_FROM srpgnc_test_pch)
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

srpgnc_add_test_exe(test_core LABEL unit SOURCES
    unit/core/epoch_test.cpp
    unit/core/math_test.cpp
    unit/core/assert_test.cpp
    unit/core/trailing_mean_test.cpp)
srpgnc_add_test_exe(test_ephemeris LABEL unit SOURCES
    unit/ephemeris/kepler_test.cpp
    unit/ephemeris/heliocentric_orbit_test.cpp)
srpgnc_add_test_exe(test_frames LABEL unit SOURCES
    unit/frames/ach_frame_test.cpp
    unit/frames/body_fixed_frame_test.cpp)
srpgnc_add_test_exe(test_srp LABEL unit SOURCES unit/srp/optical_srp_test.cpp
    unit/srp/facet_srp_test.cpp unit/srp/body_light_test.cpp)
srpgnc_add_test_exe(test_gravity LABEL unit LIBS srpgnc::ground SOURCES
    unit/gravity/point_mass_test.cpp
    unit/gravity/solar_tide_test.cpp
    unit/gravity/sh_gravity_test.cpp
    unit/gravity/polyhedron_gravity_test.cpp
    unit/gravity/shape_shadow_test.cpp
    unit/gravity/shape_light_test.cpp)
srpgnc_add_test_exe(test_orbit LABEL unit SOURCES
    unit/orbit/elements_test.cpp
    unit/orbit/gauss_equations_test.cpp
    unit/orbit/stark_gradient_test.cpp)
srpgnc_add_test_exe(test_control LABEL unit SOURCES
    unit/control/constant_gain_test.cpp
    unit/control/frozen_terminator_orbit_test.cpp
    unit/control/orbit_controller_test.cpp
    unit/control/deadband_test.cpp
    unit/control/energy_removal_test.cpp)
srpgnc_add_test_exe(test_nav LABEL unit SOURCES unit/nav/nav_filter_test.cpp)
# Brute-force oracles (attitude grids, shape quadratures, the shadow's ray trace, integrated
# Stark orbits): their cost is
# their own loops, which the sanitizer leg's unoptimised, instrumented build runs 10-20x slower
# (and compiled them apart, at -O1, for 45 CPU-seconds). The release leg runs them, with the
# physics verdicts; the sanitizer leg leaves both out: the code they check runs in its unit and
# closed-loop tests there.
if(SRPGNC_BUILD_PHYSICS_TESTS)
  srpgnc_add_test_exe(test_oracles LABEL unit LIBS srpgnc::ground SOURCES
      unit/control/attitude_law_test.cpp
      unit/control/qlaw_gain_test.cpp
      unit/srp/shadow_test.cpp
      unit/orbit/stark_test.cpp
      unit/sim/shape_harmonics_test.cpp)
endif()
# Allocation counting replaces the global operator new: its own executable.
srpgnc_add_test_exe(test_no_allocation LABEL unit SOURCES unit/control/no_allocation_test.cpp)

# A core-only build (cross compiles, tools/cross-check.sh) stops here: the tests below need
# SUNDIALS, yaml-cpp or the executable.
if(SRPGNC_CORE_ONLY)
  return()
endif()

srpgnc_add_test_exe(test_io LABEL unit LIBS srpgnc::io SOURCES
    unit/io/yaml_reader_test.cpp
    unit/io/epoch_parse_test.cpp
    unit/io/body_file_test.cpp
    unit/io/cli_test.cpp
    unit/io/mesh_file_test.cpp
    unit/io/sh_file_test.cpp
    unit/io/scenario_test.cpp
    unit/io/scenario_keys_test.cpp
    unit/io/campaign_test.cpp
    unit/io/ccsds_test.cpp
    unit/io/run_writer_test.cpp
    unit/io/input_robustness_test.cpp
    unit/io/reliability_test.cpp)
add_dependencies(test_io srpgnc_cli)
if(TARGET escape_predictor)
  add_dependencies(test_io escape_predictor)
  target_compile_definitions(test_io PRIVATE SRPGNC_ESCAPE_PREDICTOR="$<TARGET_FILE:escape_predictor>")
endif()
if(SRPGNC_MPI)
  find_program(SRPGNC_MPIRUN mpirun)
  if(SRPGNC_MPIRUN)
    target_compile_definitions(test_io PRIVATE SRPGNC_MPIRUN="${SRPGNC_MPIRUN}")
  endif()
endif()
srpgnc_add_test_exe(test_sim LABEL unit LIBS srpgnc::io SOURCES
    unit/sim/integrator_test.cpp
    unit/sim/convergence_test.cpp
    unit/sim/simulate_test.cpp
    unit/sim/shadow_sim_test.cpp
    unit/sim/body_light_sim_test.cpp
    unit/sim/navigation_sim_test.cpp)
add_dependencies(test_sim srpgnc_cli)

# Packaging: install, then find_package(srpgnc) from a separate project.
add_test(NAME packaging.find_package
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/packaging/check.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
# COST (seconds measured here): the long tests start first, as a fresh clone has no CTestCostData.txt.
set_tests_properties(packaging.find_package PROPERTIES LABELS packaging COST 20 PASS_REGULAR_EXPRESSION "closed loop: ok.*consumer: .* ok.*ground consumer: .* ok.*pkg-config: core and ground consumers ok.*installed: run, scenario and campaign from .* ok")

# summary.json and campaign.json of every shipped scenario and campaign against docs/schema/.
add_test(NAME schema.outputs COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/schema/check_outputs.py
         $<TARGET_FILE:srpgnc_cli> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/schema_outputs)
# The script's exit status decides (a PASS_REGULAR_EXPRESSION would override it: this test once
# passed while printing FAIL lines).
set_tests_properties(schema.outputs PROPERTIES LABELS physics FAIL_REGULAR_EXPRESSION "FAIL:")

# `pip install .` builds the whole project again inside pip (minutes): a packaging check run
# apart from the default test command, with -DSRPGNC_TEST_PIP=ON (CONTRIBUTING.md).
option(SRPGNC_TEST_PIP "Add the pip install . packaging test (PyPI, several minutes)" OFF)
if(SRPGNC_PYTHON AND SRPGNC_TEST_PIP)
  add_test(NAME packaging.pip COMMAND bash ${PROJECT_SOURCE_DIR}/tests/packaging/check_pip.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(packaging.pip PROPERTIES LABELS packaging SKIP_RETURN_CODE 77 TIMEOUT 900
                       PASS_REGULAR_EXPRESSION "pip: srpgnc .* converged: True")
endif()

find_program(SRPGNC_DPKG_DEB dpkg-deb)
if(SRPGNC_DPKG_DEB)
  add_test(NAME packaging.deb COMMAND bash ${PROJECT_SOURCE_DIR}/tests/packaging/check_deb.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(packaging.deb PROPERTIES LABELS packaging PASS_REGULAR_EXPRESSION "deb: S2 from the unpacked package ok"
                       RUN_SERIAL TRUE)
endif()


# Label `physics`: whole-model verdicts (35-day paper scenarios, coefficient files regenerated
# from the shapes), run by the Release leg only; the golden two-day run stays in every leg.
option(SRPGNC_BUILD_PHYSICS_TESTS "Build the physics verdicts (label physics; the sanitizer leg leaves them out)" ON)
if(SRPGNC_BUILD_PHYSICS_TESTS)
  srpgnc_add_test_exe(test_gravity_regression LABEL physics LIBS srpgnc::io SOURCES regression/gravity_fields_test.cpp)
  srpgnc_add_test_exe(test_paper_scenarios LABEL physics LIBS srpgnc::io SOURCES regression/paper_scenarios_test.cpp)
endif()
srpgnc_add_test_exe(test_golden LABEL regression LIBS srpgnc::io SOURCES regression/golden_test.cpp)

# Mutation fuzzing of the inputs through the real executable (tests/fuzz/mutate_inputs.cpp):
# SRPGNC_FUZZ_MUTANTS mutants here (800, about 100 per family; the sanitizer leg runs fewer, each
# process being ~20x slower); `build/bin/srpgnc_fuzz_inputs --mutants 10000` for a long run.
set(SRPGNC_FUZZ_MUTANTS 800 CACHE STRING "Mutants of the ctest fuzz.inputs")
add_executable(srpgnc_fuzz_inputs fuzz/mutate_inputs.cpp)
target_link_libraries(srpgnc_fuzz_inputs PRIVATE srpgnc::io srpgnc_warnings Threads::Threads)  # io: the journal format
target_compile_options(srpgnc_fuzz_inputs PRIVATE ${SRPGNC_TEST_COMPILE_OPTIONS})
add_dependencies(srpgnc_fuzz_inputs srpgnc_cli)
add_test(NAME fuzz.inputs COMMAND srpgnc_fuzz_inputs --cli $<TARGET_FILE:srpgnc_cli> --source ${PROJECT_SOURCE_DIR}
         --mutants ${SRPGNC_FUZZ_MUTANTS} --jobs 2 --keep ${PROJECT_BINARY_DIR}/fuzz_failures)
set_tests_properties(fuzz.inputs PROPERTIES LABELS fuzz TIMEOUT 600 COST 13)

# libFuzzer entry points (clang only): configure with CXX=clang++ -DSRPGNC_FUZZERS=ON.
if(SRPGNC_FUZZERS)
  foreach(target fuzz_scenario fuzz_mesh fuzz_campaign fuzz_journal)
    add_executable(${target} fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE srpgnc::io)
    target_compile_definitions(${target} PRIVATE SRPGNC_PAPER_DIR="${PROJECT_SOURCE_DIR}/scenarios/paper")
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
