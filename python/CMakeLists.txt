# The Python package `srpgnc` (pybind11 + numpy): python/srpgnc/*.py and the extension _core,
# assembled in <build>/python/srpgnc so that PYTHONPATH=<build>/python imports it.
find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)  # Python_EXECUTABLE: CMakeLists.txt
find_package(pybind11 ${SRPGNC_PYBIND11_MIN} CONFIG REQUIRED)  # CMakeLists.txt: 2.12 for pip, 2.10 for Debian
# Defined (OFF), so pybind11 adds no link-time optimisation of its own: the module is glue over
# the static libraries, and the LTO link cost 10 s of every build.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(srpgnc_python MODULE src/module.cpp)
set_target_properties(srpgnc_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/srpgnc)
target_link_libraries(srpgnc_python PRIVATE srpgnc::io srpgnc_warnings srpgnc_ground_io_options)
set(SRPGNC_PY_FILES __init__.py _core.pyi py.typed)
foreach(f ${SRPGNC_PY_FILES})  # copied again whenever the source changes (configure_file)
  configure_file(srpgnc/${f} ${PROJECT_BINARY_DIR}/python/srpgnc/${f} COPYONLY)
endforeach()
# Where the data folder is for a build-tree import (the source tree) is written next to the module.
file(WRITE ${PROJECT_BINARY_DIR}/python/srpgnc/_paths.py "data_dir = r\"${PROJECT_SOURCE_DIR}\"\n")

# Installed: <prefix>/lib/python3/dist-packages/srpgnc (Debian's layout) unless a pip build
# (scikit-build-core) gives its own folder.
if(DEFINED SKBUILD_PLATLIB_DIR)
  set(SRPGNC_PYTHON_INSTALL_DIR ${SKBUILD_PLATLIB_DIR}/srpgnc)
else()
  set(SRPGNC_PYTHON_INSTALL_DIR lib/python3/dist-packages/srpgnc CACHE STRING "Install folder of the Python package")
endif()
install(TARGETS srpgnc_python LIBRARY DESTINATION ${SRPGNC_PYTHON_INSTALL_DIR} COMPONENT python)
list(TRANSFORM SRPGNC_PY_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/srpgnc/)
install(FILES ${SRPGNC_PY_FILES} DESTINATION ${SRPGNC_PYTHON_INSTALL_DIR} COMPONENT python)
if(DEFINED SKBUILD_PLATLIB_DIR)  # a wheel carries its data: srpgnc.data_dir() is <package>/share
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/data DESTINATION ${SRPGNC_PYTHON_INSTALL_DIR}/share
          COMPONENT python)
endif()

if(SRPGNC_BUILD_TESTS)
  # pytest (Debian python3-pytest) on the build-tree package; the executable is the oracle of run().
  set(SRPGNC_PY_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "SRPGNC_CLI=$<TARGET_FILE:srpgnc_cli>"
                    "SRPGNC_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "SRPGNC_DATA_DIR=")
  add_test(NAME python.pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_test(NAME example.python.fig8 COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/fig8_s2.py
                                            ${PROJECT_BINARY_DIR}/fig8_s2.png)
  add_test(NAME example.python.own_propagator
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/controller_in_own_propagator.py)
  add_test(NAME example.python.own_propagator_rk4
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/controller_in_own_propagator.py --rk4)
  set_tests_properties(python.pytest example.python.fig8 example.python.own_propagator example.python.own_propagator_rk4
                       PROPERTIES ENVIRONMENT "${SRPGNC_PY_ENV}" LABELS python)
  set_tests_properties(example.python.fig8 PROPERTIES PASS_REGULAR_EXPRESSION "converged=True")
  # The same suite and examples under numpy 2, and the CCSDS files through independent readers,
  # in one virtual environment from PyPI (tests/python/venv.sh; skipped when PyPI is out of reach).
  set(SRPGNC_VENV bash ${PROJECT_SOURCE_DIR}/tests/python/venv.sh ${PROJECT_BINARY_DIR})
  # The environment is made once, by a fixture test; the two tests that use it then run side by side.
  add_test(NAME python.venv COMMAND ${SRPGNC_VENV} true)
  set_tests_properties(python.venv PROPERTIES FIXTURES_SETUP pypi_venv LABELS python SKIP_RETURN_CODE 77 COST 40)
  add_test(NAME python.numpy2 COMMAND ${SRPGNC_VENV} bash ${PROJECT_SOURCE_DIR}/tests/python/numpy2.sh ${PROJECT_BINARY_DIR}
                                      ${PROJECT_SOURCE_DIR})
  add_test(NAME python.ccsds_readers COMMAND ${SRPGNC_VENV} python ${PROJECT_SOURCE_DIR}/tests/python/ccsds_readers.py
                                             $<TARGET_FILE:srpgnc_cli> ${PROJECT_BINARY_DIR}/ccsds_readers)
  set_tests_properties(python.numpy2 python.ccsds_readers PROPERTIES ENVIRONMENT "${SRPGNC_PY_ENV}" LABELS python
                       SKIP_RETURN_CODE 77 FIXTURES_REQUIRED pypi_venv)
  set_tests_properties(python.numpy2 PROPERTIES PASS_REGULAR_EXPRESSION "numpy2: the suite and both examples passed under numpy 2")
  set_tests_properties(python.ccsds_readers PROPERTIES PASS_REGULAR_EXPRESSION "ccsds readers: .* OEM states")
  # The longest chain of the suite: started first, as a fresh clone has no CTestCostData.txt to
  # order by (COST, in seconds measured here).
  set_tests_properties(python.numpy2 PROPERTIES COST 20)
  set_tests_properties(python.ccsds_readers PROPERTIES COST 12)
endif()
