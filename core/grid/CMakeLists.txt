# Structured grids: airfoil geometry, C-mesh generation, PLOT3D/NMF I/O,
# extrusion, quality checks and VTK output (thesis Section 2.2.4).
rotorflow_core_module(NAME grid
  SOURCES
    src/structured_grid.cpp
    src/airfoil.cpp
    src/grid_quality.cpp
    src/c_mesh.cpp
    src/plot3d.cpp
    src/nmf.cpp
    src/extrude.cpp
    src/vtk_writer.cpp
    src/airfoil_grid.cpp
    src/blade_planform.cpp
    src/blade_mesh.cpp
    src/blade_mesh_params.cpp
  TESTS
    tests/test_airfoil.cpp
    tests/test_c_mesh.cpp
    tests/test_c_mesh_blunt.cpp
    tests/test_plot3d.cpp
    tests/test_extrude_vtk.cpp
    tests/test_airfoil_grid.cpp
    tests/test_blade_planform.cpp
    tests/test_blade_mesh.cpp
)
