add_executable(vesicle
  main.cpp
  run_command.cpp
  simulation_setup.cpp
  verify_command.cpp
  mesh_command.cpp
  config_command.cpp
  simulation_keys.cpp
)
target_link_libraries(vesicle PRIVATE vesicle_time vesicle_models vesicle_io CLI11::CLI11 nlohmann_json::nlohmann_json)
