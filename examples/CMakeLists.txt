# The README's first programs, built against the targets a downstream project links; the
# packaging test builds the same sources against an installed srpgnc.
add_executable(example_stationkeeping_step stationkeeping_step.cpp)
target_link_libraries(example_stationkeeping_step PRIVATE srpgnc::srpgnc srpgnc_warnings)
add_executable(example_closed_loop closed_loop.cpp)
target_link_libraries(example_closed_loop PRIVATE srpgnc::sim srpgnc_warnings)
if(SRPGNC_BUILD_TESTS)
  add_test(NAME example.stationkeeping_step COMMAND example_stationkeeping_step)
  add_test(NAME example.closed_loop COMMAND example_closed_loop)
  set_tests_properties(example.stationkeeping_step PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "stationkeeping step: ok")
  set_tests_properties(example.closed_loop PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "closed loop: ok")
endif()
