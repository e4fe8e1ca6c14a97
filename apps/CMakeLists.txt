add_executable(bendlab
  bendlab/main.cpp
  bendlab/material_options.cpp
  bendlab/models_command.cpp
  bendlab/energy_command.cpp
  bendlab/check_derivatives_command.cpp
  bendlab/calibrate_command.cpp
  bendlab/roll_demo_command.cpp
  bendlab/robustness_command.cpp
  bendlab/curvature_command.cpp
  bendlab/run_command.cpp
  bendlab/study_command.cpp
  bendlab/output_files.cpp
)
target_link_libraries(bendlab PRIVATE bendlab_energies bendlab_solvers bendlab_scene bendlab_study CLI11::CLI11 nlohmann_json::nlohmann_json)
