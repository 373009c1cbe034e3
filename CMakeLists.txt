cmake_minimum_required(VERSION 3.25)
project(srpgnc VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "SRP-based orbit control GNC library for small bodies")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(SRPGNC_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SRPGNC_TOP_LEVEL ON)
endif()

option(SRPGNC_WERROR "Treat warnings as errors (CI)" OFF)
option(SRPGNC_PORTABLE "Flight core in plain C++20 only: no AVX2 kernel, no CPU detection (docs/conventions.md)" OFF)
option(SRPGNC_BUILD_TESTS "Build the tests" ${SRPGNC_TOP_LEVEL})
option(SRPGNC_BUILD_APPS "Build the srpgnc executable" ${SRPGNC_TOP_LEVEL})
option(SRPGNC_BUILD_BENCH "Build the benchmarks" ${SRPGNC_TOP_LEVEL})
set(SRPGNC_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Read-only reference material (paper, data); tests that need it skip when absent")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# libFuzzer builds (clang): every target instrumented for coverage and the sanitizers; the
# entry points are in tests/fuzz (docs/reliability.md).
# The Python package (python/): on when pybind11 and the Python headers are found; off in the
# sanitizer build (an instrumented extension cannot load into an uninstrumented interpreter).
if(NOT CMAKE_CROSSCOMPILING)
  # Debian's interpreter (numpy, matplotlib from apt), whatever python3 comes first on PATH.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  # A pip build (scikit-build-core) takes pybind11 2.12 or newer from PyPI (pyproject.toml), the
  # first built for numpy 2; the CMake build Debian's 2.10, whose arrays the module makes with
  # explicit strides (python/src/module.cpp, newVector) so that numpy 2 reads them right.
  if(DEFINED SKBUILD)
    set(SRPGNC_PYBIND11_MIN 2.12)
  else()
    set(SRPGNC_PYBIND11_MIN 2.10)
  endif()
  find_package(pybind11 ${SRPGNC_PYBIND11_MIN} CONFIG QUIET)
endif()
option(SRPGNC_PYTHON "Build the Python package srpgnc (pybind11)" ${pybind11_FOUND})
option(SRPGNC_FUZZERS "Build the libFuzzer entry points (needs clang)" OFF)
if(SRPGNC_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Extra compile options of the libraries and the srpgnc executable only, not of the tests: the
# sanitizer leg of tools/test.sh builds the tests at -O0 (fast to compile) and these at -O1
# (the code every test runs hot, a few times faster under the sanitizers: with the I/O layer
# and the executable at -O0 the process tests took 2.5 times as long, 65 s more than the 33 s of
# compile saved).
set(SRPGNC_PRODUCT_COMPILE_OPTIONS "" CACHE STRING "Compile options of the libraries and the executable only (e.g. -O1)")
add_library(srpgnc_product_options INTERFACE)
target_compile_options(srpgnc_product_options INTERFACE ${SRPGNC_PRODUCT_COMPILE_OPTIONS})
# The parsing and formatting code (the I/O layer, the executable, the Python module) at -O2 in
# Release, the numerics (flight core, simulation) at -O3: -O3 made the I/O layer's compile 27 %
# longer, and S2 as a whole process 1 % faster (median of 30 pairs, each within +-20 %).
add_library(srpgnc_ground_io_options INTERFACE)
target_compile_options(srpgnc_ground_io_options INTERFACE $<$<CONFIG:Release>:-O2>)

# Warnings for every target of this project (docs/conventions.md).
add_library(srpgnc_warnings INTERFACE)
target_compile_options(srpgnc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wconversion -Wshadow
                       $<$<BOOL:${SRPGNC_WERROR}>:-Werror>
                       # GCC 12 reports false -Wrestrict inside std::string concatenation (GCC bug 105651).
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/include/srpgnc/version.hpp @ONLY)

set(SRPGNC_CORE_SOURCES
    src/ephemeris/kepler.cpp
    src/ephemeris/heliocentric_orbit.cpp
    src/frames/body_fixed_frame.cpp
    src/srp/optical_srp.cpp
    src/srp/shadow.cpp
    src/srp/facet_srp.cpp
    src/srp/body_light.cpp
    src/orbit/elements.cpp
    src/orbit/gauss_equations.cpp
    src/orbit/stark.cpp
    src/control/attitude_law.cpp
    src/control/constant_gain.cpp
    src/control/energy_removal.cpp
    src/control/qlaw_gain.cpp
    src/control/frozen_terminator_orbit.cpp
    src/control/orbit_controller.cpp
    src/gravity/sh_gravity_avx2.cpp
    src/gravity/polyhedron_gravity.cpp
    src/nav/measurement_models.cpp
    src/nav/nav_filter.cpp
)

add_library(srpgnc ${SRPGNC_CORE_SOURCES})
add_library(srpgnc::srpgnc ALIAS srpgnc)
target_include_directories(srpgnc PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
    $<INSTALL_INTERFACE:include>)
target_link_libraries(srpgnc PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:srpgnc_warnings> $<BUILD_INTERFACE:srpgnc_product_options>)
target_compile_features(srpgnc PUBLIC cxx_std_20)
if(SRPGNC_PORTABLE)
  target_compile_definitions(srpgnc PUBLIC SRPGNC_PORTABLE)
endif()
# The presets build in batches (CMAKE_UNITY_BUILD: one compile parses the shared headers for up
# to eight sources, which halves the build); the flight core and the ground tools compile file by
# file, as a flight build would, so that each of their sources proves it includes what it uses
# and clang-tidy reads their own compile commands (tools/tidy.sh). The sanitizer leg, whose
# Release leg has proved that already, batches them too (40 s of its compile).
option(SRPGNC_CORE_FILE_BY_FILE "Compile the flight core and the ground tools file by file" ON)
set_target_properties(srpgnc PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(SRPGNC_CORE_FILE_BY_FILE)
  set_target_properties(srpgnc PROPERTIES UNITY_BUILD OFF)
endif()

# The flight core must build without exceptions (docs/conventions.md); this object library proves it on
# every build that checks it (the Release leg of tools/test.sh; the sanitizer leg skips the
# second compile of the core).
option(SRPGNC_CHECK_NOEXCEPT "Compile the flight core again with -fno-exceptions -fno-rtti" ON)
if(SRPGNC_CHECK_NOEXCEPT)
  # Every public header of the core, listed when CMake runs (a new header cannot be missed).
  file(GLOB_RECURSE SRPGNC_CORE_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/include/srpgnc/*.hpp)
  list(SORT SRPGNC_CORE_HEADERS)
  set(SRPGNC_ALL_HEADERS_TEXT "// Generated by CMakeLists.txt: every public header of the flight core.\n")
  foreach(h ${SRPGNC_CORE_HEADERS})
    string(APPEND SRPGNC_ALL_HEADERS_TEXT "#include \"${h}\"\n")
  endforeach()
  file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/generated/all_core_headers.inc CONTENT "${SRPGNC_ALL_HEADERS_TEXT}")
  add_library(srpgnc_core_noexcept OBJECT ${SRPGNC_CORE_SOURCES} tests/unit/core/all_headers_noexcept.cpp)
  target_include_directories(srpgnc_core_noexcept PRIVATE ${PROJECT_SOURCE_DIR}/include
                             ${PROJECT_BINARY_DIR}/generated/include ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(srpgnc_core_noexcept PRIVATE Eigen3::Eigen srpgnc_warnings)
  target_compile_options(srpgnc_core_noexcept PRIVATE -fno-exceptions -fno-rtti)
  target_compile_definitions(srpgnc_core_noexcept PRIVATE $<TARGET_PROPERTY:srpgnc,INTERFACE_COMPILE_DEFINITIONS>)
endif()

# One ground layer library: srpgnc_<name> exported as srpgnc::<name>, headers in <dir>/include.
function(srpgnc_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(srpgnc_${name} ${ARG_SOURCES})
  add_library(srpgnc::${name} ALIAS srpgnc_${name})
  set_target_properties(srpgnc_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(srpgnc_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                             $<INSTALL_INTERFACE:include>)
  target_link_libraries(srpgnc_${name} PRIVATE $<BUILD_INTERFACE:srpgnc_warnings>)
endfunction()

# The ground layers: ground tools (mesh tables, shape harmonics), simulation (closed loop,
# SUNDIALS), then I/O (files, YAML).
add_subdirectory(ground)
# A core-only build (the flight core, the ground tools and their unit tests; Eigen and
# GoogleTest only) is what a cross compile for a flight computer needs (tools/cross-check.sh).
option(SRPGNC_CORE_ONLY "Build the flight core, the ground tools and their unit tests only" OFF)
if(SRPGNC_CORE_ONLY)
  if(SRPGNC_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  return()
endif()
add_subdirectory(sim)
add_subdirectory(io)

if(SRPGNC_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SRPGNC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SRPGNC_PYTHON)
  add_subdirectory(python)
endif()
option(SRPGNC_BUILD_EXAMPLES "Build the C++ examples" ON)
if(SRPGNC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SRPGNC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Install and export: find_package(srpgnc) then target_link_libraries(... srpgnc::srpgnc).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# One export set per dependency level, so that a consumer of the core finds neither SUNDIALS
# nor yaml-cpp (cmake/srpgncConfig.cmake.in): core (srpgnc, ground: Eigen), sim (SUNDIALS),
# io (yaml-cpp).
install(TARGETS srpgnc srpgnc_ground EXPORT srpgncCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS srpgnc_sim EXPORT srpgncSimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS srpgnc_io EXPORT srpgncIoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/srpgnc ground/include/srpgnc sim/include/srpgnc io/include/srpgnc
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/include/srpgnc/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/srpgnc)
foreach(level Core Sim Io)
  install(EXPORT srpgnc${level}Targets NAMESPACE srpgnc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srpgnc)
endforeach()
# pkg-config for the flight core and the ground tools (Eigen through eigen3.pc).
set(SRPGNC_PC_CFLAGS "")
if(SRPGNC_PORTABLE)
  set(SRPGNC_PC_CFLAGS "-DSRPGNC_PORTABLE")
endif()
configure_file(cmake/srpgnc.pc.in ${PROJECT_BINARY_DIR}/srpgnc.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/srpgnc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
configure_package_config_file(cmake/srpgncConfig.cmake.in ${PROJECT_BINARY_DIR}/srpgncConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srpgnc)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/srpgncConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/srpgncConfig.cmake ${PROJECT_BINARY_DIR}/srpgncConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srpgnc)

# Debian package: `cpack -G DEB` in the build folder gives srpgnc_<version>_amd64.deb, its
# dependencies the Debian runtime packages it links (dpkg-shlibdeps).
set(CPACK_PACKAGE_NAME srpgnc)
set(CPACK_PACKAGE_VENDOR "srpgnc")
set(CPACK_PACKAGE_CONTACT "srpgnc developers")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SRP-based orbit control GNC library and tools for small bodies")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# `srpgnc plot` runs the installed plot tools: python3 with numpy and matplotlib.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy, python3-matplotlib")
if(SRPGNC_PYTHON)  # the module in /usr/lib/python3/dist-packages needs this interpreter's minor version
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), python3-numpy, python3-matplotlib")
endif()
# The headers and the CMake package (find_package(srpgnc COMPONENTS sim io)) compile against
# these: declared for a developer's install, not needed to run the tools.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libeigen3-dev, libsundials-dev, libyaml-cpp-dev")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
