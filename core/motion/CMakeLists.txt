# Grid motion (thesis Section 2.2.7): rigid pitch / plunge / rotation about an
# axis, prescribed deformations with the cosine decay of Eq. 2.32; GCL time
# metrics from swept volumes (Eq. 2.24, extended to BDF2) and the field
# velocity approach (Eqs. 2.18-2.21), in core/flow's face and cell order.
rotorflow_core_module(NAME motion
  SOURCES
    src/rigid_motion.cpp
    src/deformation.cpp
    src/grid_motion.cpp
    src/face_geometry.cpp
    src/gcl_time_metrics.cpp
    src/field_velocity_sources.cpp
    src/motion_block.cpp
    src/indicial_exact.cpp
    src/rotating_frame.cpp
  LINK rf_grid
  TESTS
    tests/test_rigid_motion.cpp
    tests/test_deformation.cpp
    tests/test_gcl.cpp
    tests/test_field_velocity.cpp
    tests/test_field_velocity_sources.cpp
    tests/test_motion_block.cpp
    tests/test_indicial_exact.cpp
    tests/test_rotating_frame.cpp
)
if(TARGET test_rf_motion)
  # The face-order test reads core/flow's header-only BlockLayout (no link to
  # rf_flow), so a change of the solver's face order breaks this test first.
  target_include_directories(test_rf_motion PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/core/flow/include)
endif()

# Free-stream preservation through core/flow's metrics and the Roe FluxScheme
# (the unsteady solver's data path). Built when both are part of the build.
# The roe plugin is loaded from the build tree (tests/support/built_plugins.hpp).
rotorflow_selected(plugins/flux/roe roe_selected)
if(ROTORFLOW_BUILD_TESTS AND TARGET rf_flow AND roe_selected AND
   EXISTS ${PROJECT_SOURCE_DIR}/plugins/flux/roe/CMakeLists.txt)
  add_executable(test_rf_motion_freestream tests/test_freestream_roe.cpp)
  target_include_directories(test_rf_motion_freestream PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(test_rf_motion_freestream PRIVATE ROTORFLOW_PLUGIN_DIR="${ROTORFLOW_PLUGIN_OUTPUT_DIR}")
  target_link_libraries(test_rf_motion_freestream PRIVATE rf_motion rf_flow GTest::gtest_main)
  gtest_discover_tests(test_rf_motion_freestream DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "motion;modules")

  # Field velocity approach against the exact solutions of App. D (step in
  # alpha, travelling gust) and the airfoil-vortex interaction: Euler runs on
  # small C-meshes through core/flow's unsteady driver.
  add_executable(test_rf_motion_unsteady tests/test_indicial_cfd.cpp)
  target_include_directories(test_rf_motion_unsteady PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(test_rf_motion_unsteady PRIVATE ROTORFLOW_PLUGIN_DIR="${ROTORFLOW_PLUGIN_OUTPUT_DIR}")
  target_link_libraries(test_rf_motion_unsteady PRIVATE rf_motion rf_flow GTest::gtest_main)
  gtest_discover_tests(test_rf_motion_unsteady DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "motion;modules")
endif()
