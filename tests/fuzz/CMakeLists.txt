# libFuzzer targets, one per reader that takes bytes from a user (issue 18). Built only with
# -DHYDROBEM_FUZZ=ON (clang); tests/fuzz/run.sh runs them on their corpora.
add_library(hydrobem_fuzz_harness STATIC harness.cpp)
target_link_libraries(hydrobem_fuzz_harness PUBLIC hydrobem::io)
target_compile_definitions(hydrobem_fuzz_harness PRIVATE HYDROBEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(hydrobem_fuzz_target name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE hydrobem_fuzz_harness)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE ${ARGN})
endfunction()

hydrobem_fuzz_target(blade fuzz_blade.cpp)
hydrobem_fuzz_target(polar_json fuzz_polar.cpp HYDROBEM_FUZZ_POLAR_NAME="polar.json")
hydrobem_fuzz_target(polar_csv fuzz_polar.cpp HYDROBEM_FUZZ_POLAR_NAME="polar.csv")
hydrobem_fuzz_target(polar_aerodyn fuzz_polar.cpp HYDROBEM_FUZZ_POLAR_NAME="polar.dat")
hydrobem_fuzz_target(polar_aerodyn13 fuzz_polar.cpp HYDROBEM_FUZZ_POLAR_NAME="polar.dat")
hydrobem_fuzz_target(aerodyn_blade fuzz_aerodyn_blade.cpp)
hydrobem_fuzz_target(case fuzz_case.cpp)
hydrobem_fuzz_target(study fuzz_study.cpp)
foreach(table motion profile resource spectrum fit constituent)
  hydrobem_fuzz_target(${table}_table fuzz_tables.cpp HYDROBEM_FUZZ_TABLE="${table}")
endforeach()
hydrobem_fuzz_target(airfoil_coordinates fuzz_airfoil_coordinates.cpp)
hydrobem_fuzz_target(xfoil_output fuzz_xfoil_output.cpp)
hydrobem_fuzz_target(command_values fuzz_command_values.cpp)

# Every target above, for `cmake --build build-fuzz --target fuzz_targets` (the CLI is not needed).
get_property(hydrobem_fuzz_all DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
list(FILTER hydrobem_fuzz_all INCLUDE REGEX "^fuzz_")
add_custom_target(fuzz_targets DEPENDS ${hydrobem_fuzz_all})
