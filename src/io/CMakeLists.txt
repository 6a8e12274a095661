add_library(vesicle_io STATIC
  # mesh readers
  line_reader.cpp
  surface_mesh_builder.cpp
  gmsh_reader.cpp
  off_reader.cpp
  obj_reader.cpp
  ply_reader.cpp
  mesh_reader.cpp
  # configuration
  config/config_value.cpp
  config/value_range.cpp
  config/suggestion.cpp
  config/config_schema.cpp
  config/config.cpp
  config/config_reader.cpp
  config/config_writer.cpp
  config/config_reference.cpp
  # output
  atomic_file.cpp
  csv_writer.cpp
  pvd_writer.cpp
  vtk_writer.cpp
  record_file.cpp
)
target_link_libraries(vesicle_io PUBLIC vesicle_mesh)
target_link_libraries(vesicle_io PUBLIC tomlplusplus::tomlplusplus)
target_link_libraries(vesicle_io PRIVATE ZLIB::ZLIB)
