add_executable(vesicle
  main.cpp
  verify_command.cpp
  simulation_keys.cpp
)
target_link_libraries(vesicle PRIVATE vesicle_models vesicle_io CLI11::CLI11 nlohmann_json::nlohmann_json)
