# Case kind `rotor_cfd` (issue 16): 3-D blade CFD of a rotor, hover in the
# blade's rotating frame; sectional airloads, surface pressures and rotor
# totals from the flow solver's wall faces.
rotorflow_core_module(NAME rotor_cfd
  SOURCES src/blade_sections.cpp src/hover_wake.cpp src/rotor_cfd_case.cpp src/forward_flight.cpp
  LINK rf_flow rf_grid rf_wake_rotor
  REGISTER register_rotor_cfd_case_kinds
  TESTS tests/test_blade_sections.cpp tests/test_rotor_cfd_case.cpp tests/test_forward_flight.cpp)
