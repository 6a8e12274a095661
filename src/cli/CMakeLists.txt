add_executable(vesicle main.cpp)
target_link_libraries(vesicle PRIVATE vesicle_mesh vesicle_fe CLI11::CLI11)
