# Rotor wake coupled with the lifting line (thesis 2.2.5, 2.4.6): library
# functions (wake_coupling.hpp) and the `wake_rotor` case kind (hover).
rotorflow_core_module(NAME wake_rotor
  SOURCES src/wake_coupling.cpp src/wake_plugins.cpp src/wake_rotor_case.cpp
  LINK rf_liftingline
  REGISTER register_wake_rotor_case_kinds
  TESTS tests/test_wake_rotor.cpp)
if(TARGET test_rf_wake_rotor)
  # The tests load the built plugins through the real loader.
  foreach(p wake/direct wake/fmm wake/divide_conquer wake/free_wake wake/prescribed_wake)
    if(EXISTS ${PROJECT_SOURCE_DIR}/plugins/${p}/CMakeLists.txt)
      get_filename_component(leaf ${p} NAME)
      if(leaf STREQUAL "free_wake" OR leaf STREQUAL "prescribed_wake")
        add_dependencies(test_rf_wake_rotor rf_wake_model_${leaf})
      else()
        add_dependencies(test_rf_wake_rotor rf_wake_${leaf})
      endif()
    endif()
  endforeach()
  add_dependencies(test_rf_wake_rotor rotorflow)
  target_compile_definitions(test_rf_wake_rotor PRIVATE ROTORFLOW_EXE="$<TARGET_FILE:rotorflow>")
endif()
