# Compressible flow solver (thesis Sections 2.2.1-2.2.3, App. B): Euler and
# thin-layer Navier-Stokes with a turbulence plugin, finite-volume metrics,
# ghost cells (halo exchange + boundary-condition objects), residual assembly
# over grid lines, point/line LU-SGS, dual time, loads, checkpoints, the
# FlowSession API and the `airfoil` case kind.
rotorflow_core_module(NAME flow
  SOURCES
    src/metrics.cpp
    src/boundary_conditions.cpp
    src/bc/bc_registry.cpp
    src/bc/bc_slip_wall.cpp
    src/bc/bc_no_slip_wall.cpp
    src/bc/bc_symmetry.cpp
    src/bc/bc_far_field.cpp
    src/bc/bc_extrapolate.cpp
    src/bc/bc_pressure_outflow.cpp
    src/halo_exchange.cpp
    src/ghost_cells.cpp
    src/flow_solver.cpp
    src/inviscid_residual.cpp
    src/residual_norms.cpp
    src/lusgs.cpp
    src/rotating_frame.cpp
    src/line_implicit.cpp
    src/dual_time.cpp
    src/loads.cpp
    src/checkpoint.cpp
    src/viscous_setup.cpp
    src/viscous_terms.cpp
    src/steady_driver.cpp
    src/unsteady_driver.cpp
    src/flow_session.cpp
    src/flow_params.cpp
    src/flow_outputs.cpp
    src/airfoil_case.cpp
    src/airfoil_unsteady.cpp
  LINK rf_grid rf_motion
  REGISTER register_flow_case_kinds
  TESTS
    tests/test_metrics.cpp
    tests/test_freestream.cpp
    tests/test_rotating_frame.cpp
    tests/test_boundary_conditions.cpp
    tests/test_vortex_order.cpp
    tests/test_naca0012.cpp
    tests/test_naca0012_high_incidence.cpp
    tests/test_extruded.cpp
    tests/test_restart.cpp
    tests/test_airfoil_case.cpp
    tests/test_unsteady_gcl.cpp
    tests/test_indicial_step.cpp
    tests/test_laminar_plate.cpp
    tests/test_viscous_coupling.cpp
    tests/test_viscous_unsteady.cpp
    tests/test_parallel_sweep.cpp
    tests/test_flow_session.cpp
    tests/test_flow_params.cpp
)
if(TARGET test_rf_flow)
  target_include_directories(test_rf_flow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
endif()

# The viscous coupling tests and bench_flow_viscous_sa load the
# spalart_allmaras plugin library: build it first. The plugins are added after
# core/, so the dependency is set at the end of the top-level directory.
function(rotorflow_flow_plugin_dependencies)
  foreach(t test_rf_flow bench_flow_viscous_sa)
    if(TARGET ${t} AND TARGET rf_turbulence_spalart_allmaras)
      add_dependencies(${t} rf_turbulence_spalart_allmaras)
    endif()
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL rotorflow_flow_plugin_dependencies)

# The line-implicit inner solver's tests in a binary of their own (each test
# binary stays < 30 s): block-tridiagonal solve, Jacobians, laminar plate.
if(TARGET test_rf_flow)
  add_executable(test_rf_flow_line tests/test_line_implicit.cpp)
  target_link_libraries(test_rf_flow_line PRIVATE rf_flow GTest::gtest_main)
  target_include_directories(test_rf_flow_line PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(test_rf_flow_line PRIVATE ROTORFLOW_SHARED_DIR="${ROTORFLOW_SHARED_DIR}"
                             ROTORFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROTORFLOW_PLUGIN_DIR="${ROTORFLOW_PLUGIN_OUTPUT_DIR}")
  gtest_discover_tests(test_rf_flow_line DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "flow")
endif()
