# Framework: plugin loader, case files and their validation, progress, outputs.
add_library(rf_framework STATIC
  src/case.cpp
  src/case_kind.cpp
  src/plugin_loader.cpp
  src/progress.cpp
  src/output.cpp
  src/csv_columns.cpp
  src/parameter_docs.cpp)
target_include_directories(rf_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rf_framework PUBLIC Rotorflow::sdk Boost::filesystem
  nlohmann_json::nlohmann_json fmt::fmt TBB::tbb Eigen3::Eigen)
target_compile_definitions(rf_framework PRIVATE
  ROTORFLOW_BUILD_PLUGIN_DIR="${ROTORFLOW_PLUGIN_OUTPUT_DIR}"
  ROTORFLOW_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${ROTORFLOW_PLUGIN_INSTALL_DIR}")
