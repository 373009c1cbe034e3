find_package(Threads REQUIRED)
# The default scenario (paper S2) is embedded in the executable so that `srpgnc run` works with
# no argument; its relative paths resolve against the scenario's folder in this source tree.
set(SRPGNC_DEFAULT_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/paper/s2_stationkeeping_qlaw.yaml)
set(SRPGNC_EMBED ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_default_scenario.inc)
add_custom_command(OUTPUT ${SRPGNC_EMBED}
    COMMAND ${CMAKE_COMMAND} -DIN=${SRPGNC_DEFAULT_SCENARIO} -DOUT=${SRPGNC_EMBED}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_scenario.cmake
    DEPENDS ${SRPGNC_DEFAULT_SCENARIO} ${PROJECT_SOURCE_DIR}/cmake/embed_scenario.cmake)

add_executable(srpgnc_cli srpgnc/main.cpp srpgnc/cmd_basic.cpp srpgnc/cmd_gravity.cpp srpgnc/cmd_run.cpp srpgnc/cmd_campaign.cpp srpgnc/data_dir.cpp srpgnc/cmd_tools.cpp ${SRPGNC_EMBED})
# The build-tree fallback of data_dir.cpp: the source tree, for this build folder's executable only.
target_compile_definitions(srpgnc_cli PRIVATE SRPGNC_SOURCE_TREE="${PROJECT_SOURCE_DIR}"
                           SRPGNC_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_include_directories(srpgnc_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_target_properties(srpgnc_cli PROPERTIES OUTPUT_NAME srpgnc)
find_package(CLI11 REQUIRED)  # Debian libcli11-dev (header only)
target_link_libraries(srpgnc_cli PRIVATE srpgnc::io srpgnc_warnings srpgnc_product_options srpgnc_ground_io_options Threads::Threads CLI11::CLI11)
# MPI campaigns (docs/campaigns.md): on when OpenMPI is found.
find_package(MPI COMPONENTS CXX)
option(SRPGNC_MPI "Run campaigns under mpirun" ${MPI_CXX_FOUND})
if(SRPGNC_MPI)
  target_link_libraries(srpgnc_cli PRIVATE MPI::MPI_CXX)
  # The C API only: without the deprecated C++ bindings' header, and with --as-needed, the
  # executable does not load libmpi_cxx (each shared library costs every run's start).
  target_compile_definitions(srpgnc_cli PRIVATE SRPGNC_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_options(srpgnc_cli PRIVATE $<$<PLATFORM_ID:Linux>:LINKER:--as-needed>)
endif()

# Studies behind the numbers in docs/ (run by hand; not part of ctest, nor of `all`, but for
# escape_predictor, whose input checks ctest runs):
# `cmake --build build --target studies`; CI builds them after the tests (.ci/run).
option(SRPGNC_BUILD_STUDIES "Build the studies behind docs/ (capture_study, work_precision)" ON)
if(SRPGNC_BUILD_STUDIES)
  add_executable(capture_study EXCLUDE_FROM_ALL studies/capture_study.cpp)
  target_link_libraries(capture_study PRIVATE srpgnc::io srpgnc_warnings Threads::Threads)
  # In `all`: ctest checks how it answers bad arguments and rows (tests/unit/io/reliability_test.cpp).
  add_executable(escape_predictor studies/escape_predictor.cpp)
  target_link_libraries(escape_predictor PRIVATE srpgnc::io srpgnc_warnings)
  add_executable(work_precision EXCLUDE_FROM_ALL studies/work_precision.cpp)
  target_link_libraries(work_precision PRIVATE srpgnc::io srpgnc_warnings)
  add_custom_target(studies DEPENDS capture_study escape_predictor work_precision)
endif()

# Install: the executable, and under share/srpgnc the shipped scenarios, campaigns, body files,
# gravity fields and plot tools (found by data_dir.cpp relative to the executable); the docs.
include(GNUInstallDirs)
install(TARGETS srpgnc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/data DESTINATION ${CMAKE_INSTALL_DATADIR}/srpgnc)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot_run.py ${PROJECT_SOURCE_DIR}/tools/plot_campaign.py ${PROJECT_SOURCE_DIR}/tools/plot_common.py
                 ${PROJECT_SOURCE_DIR}/tools/plot_work_precision.py ${PROJECT_SOURCE_DIR}/tools/capture_sweep.sh
        DESTINATION ${CMAKE_INSTALL_DATADIR}/srpgnc/tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/third_party_notes.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
