# io/config: typed configuration keys and the TOML reader; uses only common (docs/architecture.md).
add_library(vesicle_config STATIC
  config/config_value.cpp
  config/value_range.cpp
  config/suggestion.cpp
  config/config_schema.cpp
  config/config.cpp
  config/config_reader.cpp
  config/config_writer.cpp
  config/config_reference.cpp
)
target_link_libraries(vesicle_config PUBLIC vesicle_common tomlplusplus::tomlplusplus)

# io: mesh readers and output writers; uses mesh and common. It carries config/ along (a
# folder includes its own subfolders), so linking vesicle_io gives the configuration too.
add_library(vesicle_io STATIC
  # mesh readers
  line_reader.cpp
  surface_mesh_builder.cpp
  gmsh_reader.cpp
  off_reader.cpp
  obj_reader.cpp
  ply_reader.cpp
  mesh_reader.cpp
  # output
  atomic_file.cpp
  csv_writer.cpp
  pvd_writer.cpp
  vtk_writer.cpp
  record_file.cpp
)
target_link_libraries(vesicle_io PUBLIC vesicle_mesh vesicle_config)
target_link_libraries(vesicle_io PRIVATE ZLIB::ZLIB)
