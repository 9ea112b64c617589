# One target per layer, dependencies pointing one way (style.md):
# core ← polar, geometry ← inflow ← bem ← control, unsteady ← optimize ← io ← apps.
find_package(Threads REQUIRED)  # io runs XFoil processes from a pool of std::threads
function(hydrobem_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(hydrobem_${name} STATIC ${L_SOURCES})
  add_library(hydrobem::${name} ALIAS hydrobem_${name})
  target_include_directories(hydrobem_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hydrobem_${name} PUBLIC ${L_DEPS} PRIVATE ${L_PRIVATE_DEPS})
endfunction()

hydrobem_layer(core SOURCES hydrobem/core/error.cpp)
hydrobem_layer(polar SOURCES hydrobem/polar/polar.cpp hydrobem/polar/viterna.cpp hydrobem/polar/element_polar.cpp hydrobem/polar/blend.cpp
               hydrobem/polar/rotational.cpp hydrobem/polar/polar_info.cpp
               DEPS hydrobem::core)
hydrobem_layer(geometry SOURCES hydrobem/geometry/blade.cpp hydrobem/geometry/rotor.cpp DEPS hydrobem::polar)
hydrobem_layer(inflow SOURCES hydrobem/inflow/current.cpp hydrobem/inflow/resource.cpp hydrobem/inflow/tide.cpp hydrobem/inflow/waves.cpp
               DEPS hydrobem::geometry)
hydrobem_layer(bem SOURCES hydrobem/bem/element.cpp hydrobem/bem/solve.cpp hydrobem/bem/off_axis.cpp
               hydrobem/bem/discretisation.cpp hydrobem/bem/channel_disc.cpp DEPS hydrobem::inflow)
hydrobem_layer(control SOURCES hydrobem/control/power_curve.cpp DEPS hydrobem::bem)
hydrobem_layer(unsteady SOURCES hydrobem/unsteady/body_motion.cpp hydrobem/unsteady/channels.cpp
               hydrobem/unsteady/simulation.cpp hydrobem/unsteady/wave_sampling.cpp hydrobem/unsteady/summary.cpp hydrobem/unsteady/run.cpp DEPS hydrobem::bem OpenMP::OpenMP_CXX)
# Moored turbine (model.md §10): lines and the rigid body beside the rotor layers, knowing nothing of rotors.
hydrobem_layer(mooring SOURCES hydrobem/mooring/catenary.cpp hydrobem/mooring/lumped_line.cpp DEPS hydrobem::inflow Eigen3::Eigen)
hydrobem_layer(body SOURCES hydrobem/body/rigid_body.cpp hydrobem/body/member.cpp DEPS hydrobem::inflow Eigen3::Eigen)
# The moored turbine's coupled loop and equilibrium, above the rotor and beside nothing (model.md §10).
hydrobem_layer(moored SOURCES hydrobem/moored/water.cpp hydrobem/moored/dynamics.cpp hydrobem/moored/run.cpp hydrobem/moored/equilibrium.cpp
               DEPS hydrobem::unsteady hydrobem::mooring hydrobem::body)
hydrobem_layer(optimize SOURCES hydrobem/optimize/design.cpp hydrobem/optimize/algorithms.cpp
               hydrobem/optimize/parametrization.cpp hydrobem/optimize/evaluate.cpp hydrobem/optimize/nlopt_adapter.cpp
               hydrobem/optimize/optimize.cpp hydrobem/optimize/transients.cpp DEPS hydrobem::control hydrobem::unsteady NLopt::nlopt)
hydrobem_layer(io SOURCES hydrobem/io/text.cpp hydrobem/io/file_access.cpp hydrobem/io/json_object.cpp hydrobem/io/polar_file.cpp
               hydrobem/io/polar_json.cpp hydrobem/io/polar_csv.cpp hydrobem/io/aerodyn_airfoil.cpp
               hydrobem/io/aerodyn_blade.cpp hydrobem/io/blade_file.cpp hydrobem/io/output.cpp
               hydrobem/io/profile_file.cpp hydrobem/io/resource_file.cpp hydrobem/io/constituent_file.cpp
               hydrobem/io/xfoil.cpp hydrobem/io/subprocess.cpp hydrobem/io/polar_write.cpp
               hydrobem/io/profile_spec.cpp hydrobem/io/motion_table.cpp hydrobem/io/simulation_case.cpp
               hydrobem/io/value_list.cpp hydrobem/io/control_settings.cpp hydrobem/io/coefficient_table.cpp
               hydrobem/io/study_file.cpp hydrobem/io/spectrum_table.cpp hydrobem/io/model_switches.cpp hydrobem/io/moored_blocks.cpp
               DEPS hydrobem::optimize hydrobem::moored nlohmann_json::nlohmann_json PRIVATE_DEPS Threads::Threads)
