add_executable(hydrobem hydrobem/main.cpp hydrobem/cli_common.cpp hydrobem/cmd_curve.cpp hydrobem/cmd_loads.cpp
               hydrobem/cmd_import.cpp hydrobem/cmd_power_curve.cpp hydrobem/cmd_polar.cpp
               hydrobem/cmd_polar_xfoil.cpp hydrobem/cmd_polar_tools.cpp hydrobem/table_output.cpp
               hydrobem/cmd_simulate.cpp hydrobem/cmd_waves.cpp hydrobem/cmd_tide.cpp hydrobem/cmd_design.cpp hydrobem/cmd_export.cpp
               hydrobem/cmd_optimize.cpp hydrobem/cmd_equilibrium.cpp)
target_link_libraries(hydrobem PRIVATE hydrobem::io CLI11::CLI11 OpenMP::OpenMP_CXX)

if(HYDROBEM_BUILD_BENCH)
  add_executable(hydrobem-bench bench/bench_steady.cpp)
  target_link_libraries(hydrobem-bench PRIVATE hydrobem::io)
  target_compile_definitions(hydrobem-bench PRIVATE HYDROBEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(hydrobem-bench-optimize bench/bench_optimize.cpp)
  target_link_libraries(hydrobem-bench-optimize PRIVATE hydrobem::io OpenMP::OpenMP_CXX)
  target_compile_definitions(hydrobem-bench-optimize PRIVATE HYDROBEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(hydrobem-bench-moored bench/bench_moored.cpp)
  target_link_libraries(hydrobem-bench-moored PRIVATE hydrobem::io OpenMP::OpenMP_CXX)
  target_compile_definitions(hydrobem-bench-moored PRIVATE HYDROBEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(hydrobem-bench-unsteady bench/bench_unsteady.cpp)
  target_link_libraries(hydrobem-bench-unsteady PRIVATE hydrobem::io OpenMP::OpenMP_CXX)
  target_compile_definitions(hydrobem-bench-unsteady PRIVATE HYDROBEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
