# Core tests: parameter schemas, case files, the plugin loader, the command line,
# the corpus of bad case files, the smoke test of every plugin, and the
# out-of-tree example plugin built against the installed SDK.

# Two deliberately bad plugins, each in a folder of its own (never on the default path).
foreach(variant bad_abi duplicate)
  add_library(rf_test_${variant} MODULE plugins/test_plugin.cpp)
  target_link_libraries(rf_test_${variant} PRIVATE Rotorflow::sdk)
  set_target_properties(rf_test_${variant} PROPERTIES
    OUTPUT_NAME rf_turbulence_none
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test-plugins/${variant})
endforeach()
target_compile_definitions(rf_test_bad_abi PRIVATE ROTORFLOW_SDK_ABI_MAJOR=99)

add_executable(test_core
  test_params.cpp
  test_case_file.cpp
  test_plugin_loader.cpp
  test_output.cpp)
target_link_libraries(test_core PRIVATE rf_framework GTest::gtest_main)
add_dependencies(test_core rf_test_bad_abi rf_test_duplicate)
target_compile_definitions(test_core PRIVATE
  ROTORFLOW_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/test-plugins"
  ROTORFLOW_PLUGIN_DIR="${ROTORFLOW_PLUGIN_OUTPUT_DIR}")
if(TARGET rf_turbulence_none)
  add_dependencies(test_core rf_turbulence_none)
endif()
gtest_discover_tests(test_core DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "core")

# Command-line tests drive the real executable.
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE
  ROTORFLOW_EXE="$<TARGET_FILE:rotorflow>"
  ROTORFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROTORFLOW_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_cli rotorflow)
# A subset build (ROTORFLOW_ONLY, the sanitizer suite) lacks some case kinds:
# the bad-input corpus skips the files of kinds it does not have, and only there.
if(ROTORFLOW_ONLY)
  target_compile_definitions(test_cli PRIVATE ROTORFLOW_SUBSET_BUILD=1)
endif()
gtest_discover_tests(test_cli DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "core")

# Smoke test of every plugin: the real loader finds the built .so and reads its schema.
get_property(all_plugins GLOBAL PROPERTY ROTORFLOW_PLUGINS)
foreach(p IN LISTS all_plugins)
  string(REPLACE "/" "_" pname ${p})
  get_filename_component(leaf ${p} NAME)
  add_test(NAME smoke_${pname} COMMAND rotorflow describe ${p})
  set_tests_properties(smoke_${pname} PROPERTIES LABELS "smoke;${leaf}"
    PASS_REGULAR_EXPRESSION "library: [^\n]*librf_${pname}\\.so")
endforeach()

# The out-of-tree example plugin, configured and built against the *installed* SDK.
set(sdk_prefix ${PROJECT_BINARY_DIR}/sdk-install)
set(example_build ${PROJECT_BINARY_DIR}/sdk-example)
add_test(NAME sdk_install COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${sdk_prefix})
set_tests_properties(sdk_install PROPERTIES FIXTURES_SETUP sdk_installed LABELS "core;sdk")
add_test(NAME sdk_example_build COMMAND ${CMAKE_COMMAND}
  -DSOURCE=${PROJECT_SOURCE_DIR}/sdk/examples/rusanov_flux -DBUILD=${example_build}
  -DPREFIX=${sdk_prefix} -DGENERATOR=${CMAKE_GENERATOR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/build_example.cmake)
set_tests_properties(sdk_example_build PROPERTIES FIXTURES_REQUIRED sdk_installed
  FIXTURES_SETUP sdk_example LABELS "core;sdk")
add_test(NAME sdk_example_describe COMMAND rotorflow describe flux/rusanov --plugin-path ${example_build}/plugins)
set_tests_properties(sdk_example_describe PROPERTIES FIXTURES_REQUIRED sdk_example LABELS "core;sdk"
  PASS_REGULAR_EXPRESSION "flux/rusanov 0.1.0.*reconstruction")
if(TARGET rf_flow)
  add_test(NAME sdk_example_run COMMAND rotorflow run
    ${PROJECT_SOURCE_DIR}/sdk/examples/rusanov_flux/rusanov_demo.info
    --plugin-path ${example_build}/plugins --out ${PROJECT_BINARY_DIR}/sdk-example-run)
  set_tests_properties(sdk_example_run PROPERTIES FIXTURES_REQUIRED sdk_example LABELS "core;sdk"
    PASS_REGULAR_EXPRESSION "  cl +0\\.[0-9]+.*status (converged|max_iterations)")
endif()

# Every shipped case file stays valid: `rotorflow check` on each (cheap; the
# physics of the cases is tested by the modules' own tests).
file(GLOB shipped_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.info ${PROJECT_SOURCE_DIR}/cases/*.json)
foreach(case_file IN LISTS shipped_cases)
  get_filename_component(case_name ${case_file} NAME_WE)
  add_test(NAME case_check_${case_name} COMMAND rotorflow check ${case_file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(case_check_${case_name} PROPERTIES LABELS "core;cases")
endforeach()

# Parameter documentation generated from the schemas: docs/parameters.md and the
# tables of the plugin READMEs are what `rotorflow describe --markdown` prints
# (bash scripts/update_docs.sh rewrites them). A subset build lacks plugins.
if(NOT ROTORFLOW_ONLY)
  add_test(NAME docs_parameters_up_to_date COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rotorflow>
    -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake)
  set_tests_properties(docs_parameters_up_to_date PROPERTIES LABELS "core;docs" ENVIRONMENT "ROTORFLOW_PLUGIN_PATH=")
endif()

# The output contract (DESIGN.md §5) as Python's csv module reads it, on
# demo-size runs of several case kinds, then the matplotlib plots of the same
# folders (skipped without matplotlib). The runs need the whole tree.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND AND NOT ROTORFLOW_ONLY)
  set(outputs_work ${PROJECT_BINARY_DIR}/test-outputs)
  add_test(NAME outputs_csv_contract COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_outputs.py
    outputs $<TARGET_FILE:rotorflow> ${PROJECT_SOURCE_DIR} ${outputs_work})
  set_tests_properties(outputs_csv_contract PROPERTIES LABELS "core;outputs" FIXTURES_SETUP output_folders
    ENVIRONMENT "ROTORFLOW_PLUGIN_PATH=")
  add_test(NAME outputs_plots COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_outputs.py
    plots $<TARGET_FILE:rotorflow> ${PROJECT_SOURCE_DIR} ${outputs_work})
  set_tests_properties(outputs_plots PROPERTIES LABELS "core;outputs;plots" FIXTURES_REQUIRED output_folders
    SKIP_RETURN_CODE 77 ENVIRONMENT "ROTORFLOW_PLUGIN_PATH=")
endif()
