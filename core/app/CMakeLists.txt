# The `rotorflow` executable. The case-kind registrars of all core modules are
# collected from the global property set by rotorflow_core_module().
get_property(modules GLOBAL PROPERTY ROTORFLOW_CORE_MODULES)
get_property(registrars GLOBAL PROPERTY ROTORFLOW_CASE_KIND_REGISTRARS)
set(decls "")
set(calls "")
foreach(fn IN LISTS registrars)
  string(APPEND decls "void ${fn}(CaseKindTable&);\n")
  string(APPEND calls "  ${fn}(table);\n")
endforeach()
configure_file(registered_case_kinds.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/registered_case_kinds.cpp @ONLY)

add_executable(rotorflow main.cpp cli.cpp ${CMAKE_CURRENT_BINARY_DIR}/registered_case_kinds.cpp)
target_include_directories(rotorflow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorflow PRIVATE rf_framework ${modules} Boost::program_options)
target_compile_definitions(rotorflow PRIVATE ROTORFLOW_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(rotorflow PROPERTIES ENABLE_EXPORTS ON)
install(TARGETS rotorflow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# python/rotorflow (plot.py): run by `rotorflow plot` and at the end of a run.
target_compile_definitions(rotorflow PRIVATE ROTORFLOW_PYTHON_SOURCE_DIR="${PROJECT_SOURCE_DIR}/python")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/rotorflow DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorflow/python
  PATTERN __pycache__ EXCLUDE)
