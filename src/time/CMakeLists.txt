add_library(vesicle_time STATIC
  run_loop.cpp
  simulation_run.cpp
  simulation_keys.cpp
  simulation_setup.cpp
  simulation.cpp
  simulation_output.cpp
  step_diagnostics.cpp
  time_step_controller.cpp
  checkpoint.cpp
)
target_link_libraries(vesicle_time PUBLIC vesicle_models vesicle_io PRIVATE nlohmann_json::nlohmann_json)
