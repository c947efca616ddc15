add_library(macrocrash_lib
  core/cfc_filter.cpp
  core/occupant_load.cpp
  core/units.cpp
  core/yaml_input.cpp
  material/material.cpp
  section/geometry.cpp
  section/superfolding.cpp
  section/analysis.cpp
  section/design_checks.cpp
  section/section_reader.cpp
  section/section_report.cpp
  output/atomic_file.cpp
  output/svg_plot.cpp
  model/beam_section.cpp
  model/model_reader.cpp
  elements/corotational.cpp
  elements/beam.cpp
  elements/joint_core.cpp
  elements/spring.cpp
  elements/superbeam.cpp
  solver/worker_pool.cpp
  solver/simulation.cpp
  solver/assembly.cpp
  solver/constraints.cpp
  solver/contact.cpp
  solver/barrier.cpp
  solver/body_contact.cpp
  output/history_file.cpp
  output/run_output.cpp
  output/crash_pulse.cpp
  output/report.cpp
  validation/axial_validation.cpp
  validation/superbeam_runs.cpp
  validation/validation_report.cpp
  validation/calibration.cpp
)
target_include_directories(macrocrash_lib PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
target_link_libraries(macrocrash_lib PUBLIC Threads::Threads Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt NLopt::nlopt Spectra::Spectra)

add_executable(macrocrash app/main.cpp app/section_command.cpp app/validate_command.cpp app/run_command.cpp
  app/plot_command.cpp app/report_command.cpp)
target_link_libraries(macrocrash PRIVATE macrocrash_lib CLI11::CLI11)
