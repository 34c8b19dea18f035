# The SDK: public headers of the six interfaces (WakeModel since 2.2), the parameter schema, the
# registry and the plugin export macro, plus the small shared library behind them.
add_library(rotorflow_sdk SHARED
  src/params.cpp
  src/registry.cpp
  src/input_file.cpp
  src/strings.cpp
  src/vortex_core.cpp)
add_library(Rotorflow::sdk ALIAS rotorflow_sdk)
target_include_directories(rotorflow_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rotorflow_sdk PUBLIC Boost::boost Boost::filesystem ${CMAKE_DL_LIBS})
target_compile_features(rotorflow_sdk PUBLIC cxx_std_20)
set_target_properties(rotorflow_sdk PROPERTIES EXPORT_NAME sdk VERSION ${PROJECT_VERSION})

include(CMakePackageConfigHelpers)
install(TARGETS rotorflow_sdk EXPORT RotorflowTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(ROTORFLOW_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Rotorflow)
install(EXPORT RotorflowTargets NAMESPACE Rotorflow:: DESTINATION ${ROTORFLOW_CMAKE_DIR})
configure_package_config_file(cmake/RotorflowConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/RotorflowConfig.cmake INSTALL_DESTINATION ${ROTORFLOW_CMAKE_DIR} PATH_VARS ROTORFLOW_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/RotorflowConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/RotorflowConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/RotorflowConfigVersion.cmake cmake/RotorflowPlugin.cmake
  DESTINATION ${ROTORFLOW_CMAKE_DIR})
