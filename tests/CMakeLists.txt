# Catch2 v2 tests: unit tests one file per header, regression cases with their reference data, CLI tests.
add_library(hydrobem_test_main STATIC test_main.cpp)
target_link_libraries(hydrobem_test_main PUBLIC Catch2::Catch2)
target_compile_definitions(hydrobem_test_main PUBLIC
  HYDROBEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDROBEM_CLI="$<TARGET_FILE:hydrobem>")

# Per test; the checking builds run several times slower (the thesis' wave test: 190 s in Release).
set(hydrobem_test_timeout 600)
if(NOT HYDROBEM_SANITIZE STREQUAL "")
  set(hydrobem_test_timeout 2400)
endif()

function(hydrobem_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hydrobem_test_main hydrobem::io)
  # Passive OpenMP waits: under ctest -j2 on 2 cores, spinning barriers of one test's threads starve the
  # other test (the unsteady model synchronises every step).
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT ${hydrobem_test_timeout} ENVIRONMENT "OMP_WAIT_POLICY=passive")
endfunction()

hydrobem_test(unit_tests
  unit/test_brent.cpp
  unit/test_interp.cpp
  unit/test_viterna.cpp
  unit/test_element_polar.cpp
  unit/test_element.cpp
  unit/test_solve.cpp
  unit/test_polar_file.cpp
  unit/test_blade_file.cpp
  unit/test_aerodyn_blade.cpp
  unit/test_current.cpp
  unit/test_off_axis.cpp
  unit/test_cavitation.cpp
  unit/test_rotational.cpp
  unit/test_warm_start.cpp
  unit/test_reynolds.cpp
  unit/test_blade_elements.cpp
  unit/test_discretisation.cpp
  unit/test_design.cpp
  unit/test_simulation_case.cpp
  unit/test_study_file.cpp
  unit/test_waves.cpp
  unit/test_tide.cpp
  unit/test_channel_disc.cpp
  unit/test_file_access.cpp
  unit/test_error.cpp
  unit/test_json_object.cpp
  unit/test_fuzz_findings.cpp)
hydrobem_test(unsteady_tests unsteady/test_steady_limit.cpp unsteady/test_oye_filter.cpp unsteady/test_unsteady_model.cpp
  unsteady/test_wave_sampling.cpp)
hydrobem_test(moored_tests moored/test_catenary.cpp moored/test_lumped_line.cpp moored/test_body.cpp
  moored/test_dynamics.cpp moored/test_coupled.cpp)
target_link_libraries(moored_tests PRIVATE hydrobem::moored)
add_dependencies(moored_tests hydrobem)
hydrobem_test(optimize_tests optimize/test_optimize.cpp)
target_link_libraries(optimize_tests PRIVATE OpenMP::OpenMP_CXX)
hydrobem_test(regression_tests regression/test_shipped_elements.cpp regression/test_nrel5mw_ccblade.cpp regression/test_studies.cpp
  regression/test_transients.cpp regression/test_thesis_reproduction.cpp)
hydrobem_test(cli_tests cli/test_elements.cpp cli/test_cli.cpp cli/test_output_format.cpp cli/test_cli_errors.cpp cli/test_power_curve.cpp cli/test_polar_tools.cpp cli/test_polar_xfoil.cpp
  cli/test_simulate_cli.cpp cli/test_moored_cli.cpp cli/test_model_block.cpp cli/test_model_limits.cpp cli/test_design_export.cpp cli/test_optimize_cli.cpp cli/test_waves_cli.cpp cli/test_tide_cli.cpp cli/cli_run.cpp)
add_dependencies(cli_tests hydrobem)
