# tests for src/cli: the built `vesicle` program run as a user runs it (exit status and output).
#
# vesicle_cli_test(<name> [EXIT <code>|nonzero] [ONE_LINE_STDERR] [STDOUT_FILE <file>]
#                  [STDOUT <regex>...] [STDERR <regex>...]
#                  [FIXTURES_SETUP <f>] [FIXTURES_REQUIRED <f>]
#                  ARGS <vesicle arguments>...)
# One CTest test (label quick) running `vesicle ARGS` in ${CMAKE_CURRENT_BINARY_DIR}/work
# through run_cli.cmake: the exit status must be EXIT (default 0), every regex (CMake syntax,
# no ';') must match its stream, and with ONE_LINE_STDERR stderr is exactly one line.
set(cli_work_dir ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${cli_work_dir})
set(cli_data ${PROJECT_SOURCE_DIR}/tests/data)

function(vesicle_cli_test name)
  cmake_parse_arguments(ARG "ONE_LINE_STDERR" "EXIT;STDOUT_FILE;FIXTURES_SETUP"
                        "STDOUT;STDERR;ARGS;FIXTURES_REQUIRED" ${ARGN})
  set(definitions)
  if(DEFINED ARG_EXIT)
    list(APPEND definitions -DEXIT=${ARG_EXIT})
  endif()
  if(ARG_ONE_LINE_STDERR)
    list(APPEND definitions -DONE_LINE_STDERR=ON)
  endif()
  if(ARG_STDOUT_FILE)
    list(APPEND definitions -DSTDOUT_FILE=${ARG_STDOUT_FILE})
  endif()
  foreach(stream STDOUT STDERR)
    set(i 0)
    foreach(regex IN LISTS ARG_${stream})
      list(APPEND definitions "-D${stream}_${i}=${regex}")
      math(EXPR i "${i} + 1")
    endforeach()
    list(APPEND definitions -DN_${stream}=${i})
  endforeach()
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} ${definitions} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake
                   -- $<TARGET_FILE:vesicle> ${ARG_ARGS}
           WORKING_DIRECTORY ${cli_work_dir})
  set_tests_properties(${name} PROPERTIES LABELS quick)
  foreach(property FIXTURES_SETUP FIXTURES_REQUIRED)
    if(ARG_${property})
      set_tests_properties(${name} PROPERTIES ${property} "${ARG_${property}}")
    endif()
  endforeach()
endfunction()

# A Python check of a file written by an earlier test (fixture `fixture`), label quick.
function(vesicle_cli_python_check name fixture)
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${ARGN} WORKING_DIRECTORY ${cli_work_dir})
  set_tests_properties(${name} PROPERTIES LABELS quick FIXTURES_REQUIRED ${fixture})
endfunction()

# ---- vesicle mesh: generators ----
vesicle_cli_test(cli_mesh_icosphere
  ARGS mesh icosphere --level 3 --output sphere.vtu
  STDOUT "triangles +1280 " "vertices +642\n" "P2 nodes +2562\n" "min angle +[0-9.]+ deg"
         "area +12\\.56" "Euler characteristic +2 \\(genus 0\\)" "wrote sphere\\.vtu"
  FIXTURES_SETUP cli_sphere_vtu)
# The real VTK library reads it: 1280 cells of type 22 (quadratic triangle), cell data min_angle.
vesicle_cli_python_check(cli_mesh_icosphere_vtu_parses cli_sphere_vtu
  ${PROJECT_SOURCE_DIR}/tests/io/check_vtu.py sphere.vtu 1280 min_angle)

vesicle_cli_test(cli_mesh_icosphere_json
  ARGS mesh icosphere --level 3 --json
  STDOUT "^{\n.*\n}\n$" STDOUT_FILE sphere.json FIXTURES_SETUP cli_sphere_json)
vesicle_cli_python_check(cli_mesh_icosphere_json_parses cli_sphere_json
  ${CMAKE_CURRENT_SOURCE_DIR}/check_mesh_json.py sphere.json --triangles 1280 --vertices 642
  --p2-nodes 2562 --euler 2 --genus 0 --area 12.566370614359172 --volume 4.1887902047863905)

vesicle_cli_test(cli_mesh_ellipsoid
  ARGS mesh ellipsoid --level 2 --axes 1.2 1 0.8
  STDOUT "triangles +320 " "Euler characteristic +2 \\(genus 0\\)")

# Torus R = 1, r = 0.4: area 4 pi^2 R r, volume 2 pi^2 R r^2.
vesicle_cli_test(cli_mesh_torus
  ARGS mesh torus --R 1 --r 0.4 --n-major 48 --n-minor 16 --output torus.vtu
  STDOUT "triangles +1536 " "Euler characteristic +0 \\(genus 1\\)"
  FIXTURES_SETUP cli_torus_vtu)
vesicle_cli_python_check(cli_mesh_torus_vtu_parses cli_torus_vtu
  ${PROJECT_SOURCE_DIR}/tests/io/check_vtu.py torus.vtu 1536 min_angle)
vesicle_cli_test(cli_mesh_torus_json
  ARGS mesh torus --json
  STDOUT_FILE torus.json FIXTURES_SETUP cli_torus_json)
vesicle_cli_python_check(cli_mesh_torus_json_parses cli_torus_json
  ${CMAKE_CURRENT_SOURCE_DIR}/check_mesh_json.py torus.json --triangles 1536 --vertices 768
  --p2-nodes 3072 --euler 0 --genus 1 --area 15.791367041742973 --volume 3.158273408348595)

# Generator errors (vesicle::Error) reach main: one line, exit status 1.
vesicle_cli_test(cli_mesh_icosphere_bad_level
  ARGS mesh icosphere --level -1
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: icosphere level must be >= 0, got -1")
vesicle_cli_test(cli_mesh_torus_bad_radii
  ARGS mesh torus --R 1 --r 2
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: torus .*radius")
vesicle_cli_test(cli_mesh_ellipsoid_two_axes
  ARGS mesh ellipsoid --axes 1 2
  EXIT nonzero STDERR "--axes")
vesicle_cli_test(cli_mesh_without_generator
  ARGS mesh
  EXIT nonzero STDERR "subcommand is required")
vesicle_cli_test(cli_mesh_unwritable_output
  ARGS mesh icosphere --level 1 --output no_such_folder/sphere.vtu
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: .*no_such_folder/sphere\\.vtu")

# ---- vesicle mesh load ----
vesicle_cli_test(cli_mesh_load_p2_gmsh
  ARGS mesh load ${cli_data}/meshes/icosphere1_p2_v41.msh --output loaded.vtu
  STDOUT "icosphere1_p2_v41\\.msh" "triangles +80 " "Euler characteristic +2 \\(genus 0\\)"
  FIXTURES_SETUP cli_loaded_vtu)
vesicle_cli_python_check(cli_mesh_load_vtu_parses cli_loaded_vtu
  ${PROJECT_SOURCE_DIR}/tests/io/check_vtu.py loaded.vtu 80 min_angle)
vesicle_cli_test(cli_mesh_load_open
  ARGS mesh load ${cli_data}/meshes/bad/open.off --output open.vtu
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: [^\n]*bad/open\\.off: [^\n]*not closed")
vesicle_cli_test(cli_mesh_load_malformed
  ARGS mesh load ${cli_data}/meshes/bad/malformed_number.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/malformed_number\\.off:6: malformed number '1\\.O'")
vesicle_cli_test(cli_mesh_load_truncated_gmsh
  ARGS mesh load ${cli_data}/meshes/bad/truncated.msh
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: [^\n]*bad/truncated\\.msh")
vesicle_cli_test(cli_mesh_load_missing_file
  ARGS mesh load no_such_mesh.off
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: cannot open mesh file 'no_such_mesh\\.off'")

# ---- vesicle config ----
vesicle_cli_test(cli_config_list
  ARGS config --list
  STDOUT "\n +eps +real" "\n +t_end +real" "\n +surface +choice")
vesicle_cli_test(cli_config_markdown
  ARGS config --markdown
  STDOUT "^# Configuration reference" "\\| `eps` \\|" "\\| `t_end` \\|")
vesicle_cli_test(cli_config_check_good
  ARGS config --check ${cli_data}/config/good.toml --set eps=0.03 --set t_end=1.5
  STDOUT "\nsurface = \"ellipsoid\"\n" "from [^\n]*good\\.toml:2\\)\nsurface = " "\neps = 0\\.03\n"
         "\nt_end = 1\\.5\n" "--set t_end=1\\.5")
vesicle_cli_test(cli_config_check_misspelled_key
  ARGS config --check ${cli_data}/config/unknown_key.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*unknown_key\\.toml:3: unknown key 'epss' \\(did you mean 'eps'\\?\\)")
vesicle_cli_test(cli_config_check_misspelled_t_end
  ARGS config --check ${cli_data}/config/misspelt_tend.toml
  EXIT 1 ONE_LINE_STDERR STDERR "misspelt_tend\\.toml:2: unknown key 'tend' \\(did you mean 't_end'\\?\\)")
vesicle_cli_test(cli_config_check_out_of_range
  ARGS config --check ${cli_data}/config/out_of_range.toml
  EXIT 1 ONE_LINE_STDERR STDERR "out_of_range\\.toml:4: key 'eps' = -1 is out of range")
vesicle_cli_test(cli_config_bad_override
  ARGS config --check ${cli_data}/config/good.toml --set epss=1
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: --set epss=1: unknown key 'epss'")
vesicle_cli_test(cli_config_missing_file
  ARGS config --check no_such_config.toml
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: cannot read configuration file 'no_such_config\\.toml'")
vesicle_cli_test(cli_config_without_action
  ARGS config
  EXIT nonzero STDERR "--list, --markdown or --check")
vesicle_cli_test(cli_config_list_and_markdown
  ARGS config --list --markdown
  EXIT nonzero STDERR "excludes")

# ---- --help on every command ----
vesicle_cli_test(cli_help
  ARGS --help
  STDOUT "Usage:" "\n  run " "\n  verify " "\n  mesh " "\n  config ")
vesicle_cli_test(cli_mesh_help
  ARGS mesh --help
  STDOUT "Usage: .* mesh " "\n  icosphere +[A-Z]" "\n  ellipsoid +[A-Z]" "\n  torus +[A-Z]"
         "\n  load +[A-Z]")
foreach(generator icosphere ellipsoid torus load)
  vesicle_cli_test(cli_mesh_${generator}_help
    ARGS mesh ${generator} --help
    STDOUT "Usage: .* mesh ${generator} " "--output" "--json")
endforeach()
vesicle_cli_test(cli_config_help
  ARGS config --help
  STDOUT "Usage: .* config " "--list" "--markdown" "--check" "--set")
vesicle_cli_test(cli_verify_help
  ARGS verify --help
  STDOUT "Usage: .* verify " "--json")
vesicle_cli_test(cli_run_help
  ARGS run --help
  STDOUT "Usage: .* run ")

# Every example configuration runs: two steps each, on icosphere level 2 (the examples' physics
# at a test-sized resolution), writing diagnostics.csv and summary.json.
file(GLOB example_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*/*.toml)
foreach(config IN LISTS example_configs)
  get_filename_component(example ${config} NAME_WLE)
  vesicle_cli_test(cli_example_${example}
    STDOUT "stopped: max_steps at t = .* after 2 steps"
    ARGS run ${config} --output example_${example} --overwrite
         --set max_steps=2 --set level=2)
endforeach()

# The run command: results in the output folder, a second run into it is refused, a bad key
# names the problem.
vesicle_cli_test(cli_run_short
  STDOUT "stopped: end_time at t = 0.00[0-9]* after 3 steps" "results in run_short"
  ARGS run --output run_short --overwrite --set level=2 --set eps=0.1 --set t_end=0.003)
# A run that ends at t_end with E_K below equilibrium_kinetic_tol but the energy still changing
# says why it did not stop at equilibrium, and with the balance redistribution what would; the
# short run is at rest only by the generous kinetic tolerance.
vesicle_cli_test(cli_run_notes_rest_without_equilibrium
  STDOUT "stopped: end_time" "note: the flow is at rest \\(E_K = [0-9.e-]+ < equilibrium_kinetic_tol\\) but E_total changes by [0-9.e+-]+ per unit time"
         "\"incremental\" keeps them"
  ARGS run --output run_rest_note --overwrite --set level=1 --set t_end=0.003
       --set equilibrium_kinetic_tol=1e3 --set equilibrium_energy_rate_tol=1e-12)
vesicle_cli_test(cli_run_refuses_existing_output EXIT 1 ONE_LINE_STDERR
  STDERR "output folder 'run_short' already holds a run"
  FIXTURES_REQUIRED cli_run_short_done
  ARGS run --output run_short --set level=2 --set t_end=0.003)
set_tests_properties(cli_run_short PROPERTIES FIXTURES_SETUP cli_run_short_done)
vesicle_cli_test(cli_run_bad_key EXIT 1 ONE_LINE_STDERR
  STDERR "--set epss=0.1: unknown key 'epss' \\(did you mean 'eps'\\?\\)"
  ARGS run --output run_bad --set epss=0.1)

# ---- bad-input catalogue (docs/errors.md) ----
# One test per bad input, run as a user runs vesicle: exit status 1 and the one-line message
# "vesicle: error: <file>:<line>: <what was wrong and what was expected>" (or the key, the
# --set assignment or the folder). Unit-level variants: tests/io/mesh_reader_errors_test.cpp,
# tests/io/config/ (config_reader_test.cpp; simulation_key_ranges_test.cpp has every key's range).
set(bad_config ${cli_data}/config)
set(bad_mesh ${cli_data}/meshes/bad)

# Malformed TOML: the parser's file:line:column.
vesicle_cli_test(cli_bad_toml_syntax
  ARGS run ${bad_config}/syntax_error.toml --output bad_input_run
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*syntax_error\\.toml:2:11: Error while parsing key-value pair: expected a comment or whitespace")
vesicle_cli_test(cli_bad_toml_duplicate_key
  ARGS config --check ${bad_config}/duplicate_key.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*duplicate_key\\.toml:2:7: [^\n]*cannot redefine existing [^\n]*'eps'")
vesicle_cli_test(cli_bad_toml_table
  ARGS config --check ${bad_config}/nested_table.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*nested_table\\.toml:2: 'model' is a table: nested tables and dotted keys are not supported")
# Unknown or misspelled key, in a file given to `vesicle run`.
vesicle_cli_test(cli_bad_key_in_run_file
  ARGS run ${bad_config}/unknown_key.toml --output bad_input_run
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*unknown_key\\.toml:3: unknown key 'epss' \\(did you mean 'eps'\\?\\)\n$")
# Wrong type.
vesicle_cli_test(cli_bad_type_string_for_real
  ARGS config --check ${bad_config}/wrong_type.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*wrong_type\\.toml:2: key 'eps' expects a real number, got string \"abc\"\n$")
vesicle_cli_test(cli_bad_type_real_for_integer
  ARGS run --output bad_input_run --set level=4.5
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: --set level=4\\.5: key 'level' expects an integer, got \"4\\.5\"\n$")
vesicle_cli_test(cli_bad_type_integer_for_boolean
  ARGS config --check ${bad_config}/integer_for_boolean.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*integer_for_boolean\\.toml:1: key 'gl_normal_force' expects a boolean \\(true or false\\), got integer 1\n$")
vesicle_cli_test(cli_bad_type_array
  ARGS config --check ${bad_config}/array_value.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*array_value\\.toml:1: key 'eps' expects a real number, got an array\n$")
vesicle_cli_test(cli_bad_type_infinite_real
  ARGS config --check ${bad_config}/infinite_real.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*infinite_real\\.toml:1: key 'eps' expects a finite real number, got real inf\n$")
vesicle_cli_test(cli_bad_choice
  ARGS run --output bad_input_run --set surface=icosphre
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: --set surface=icosphre: key 'surface' = \"icosphre\" is not an allowed value \\(did you mean \"icosphere\"\\?\\): expected one of icosphere, ellipsoid, torus, file\n$")
vesicle_cli_test(cli_bad_set_syntax
  ARGS run --output bad_input_run --set eps
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: --set eps: expected key=value \\(for example --set eps=0\\.02\\)\n$")
# Value out of range: the physical parameters the issue names, at and beyond their bound, given
# to `vesicle run` (every other numeric key: tests/io/config/simulation_key_ranges_test.cpp).
foreach(case "eps|0|> 0" "eps|-0.02|> 0" "tau|0|> 0" "tau|-0.001|> 0" "Re|0|> 0" "Re|-3|> 0"
             "k1|-0.02|>= 0" "k2|-1|>= 0" "K0|0|< 0" "K0|10|< 0")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 key)
  list(GET fields 1 value)
  list(GET fields 2 range)
  string(REGEX REPLACE "[^A-Za-z0-9]" "_" value_name "${value}")
  string(REPLACE "." "\\." value_regex "${value}")
  vesicle_cli_test(cli_bad_range_${key}_${value_name}
    ARGS run --output bad_input_run --set ${key}=${value}
    EXIT 1 ONE_LINE_STDERR
    STDERR "^vesicle: error: --set ${key}=${value_regex}: key '${key}' = ${value_regex} is out of range: expected ${range}\n$")
endforeach()
vesicle_cli_test(cli_bad_range_in_run_file
  ARGS run ${bad_config}/negative_stiffness.toml --output bad_input_run
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*negative_stiffness\\.toml:3: key 'k2' = -0\\.5 is out of range: expected >= 0\n$")
vesicle_cli_test(cli_bad_range_K0_in_file
  ARGS config --check ${bad_config}/out_of_range_upper.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*out_of_range_upper\\.toml:1: key 'K0' = 5 is out of range: expected < 0\n$")
# Checks across keys: both keys and where each value came from.
vesicle_cli_test(cli_bad_torus_radii
  ARGS config --check ${bad_config}/torus_radii.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: torus_r must be smaller than torus_R: torus_r = 1\\.5 \\([^\n]*torus_radii\\.toml:3\\), torus_R = 1 \\([^\n]*torus_radii\\.toml:2\\)\n$")
vesicle_cli_test(cli_bad_file_surface_without_mesh
  ARGS run --output bad_input_run --set surface=file
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: surface = \"file\" needs a mesh_file: surface = \"file\" \\(--set surface=file\\), mesh_file = \"\" \\(default\\)\n$")
vesicle_cli_test(cli_bad_tau_exceeds_t_end
  ARGS run --output bad_input_run --set tau=0.05 --set t_end=0.01
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: the time step must not exceed the end time: tau = 0\\.05 \\(--set tau=0\\.05\\), t_end = 0\\.01 \\(--set t_end=0\\.01\\)\n$")
vesicle_cli_test(cli_bad_adapt_max_level
  ARGS run --output bad_input_run --set adapt=true --set level=3 --set adapt_max_level=3
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: adapt_max_level must exceed the base mesh's level: adapt_max_level = 3 \\(--set adapt_max_level=3\\), level = 3 \\(--set level=3\\)\n$")
vesicle_cli_test(cli_bad_adapt_interval
  ARGS run --output bad_input_run --set adapt=true --set adapt_interval=0
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: --set adapt_interval=0: key 'adapt_interval' = 0 is out of range: expected >= 1\n$")
vesicle_cli_test(cli_bad_t_end_exceeds_t_max
  ARGS run --output bad_input_run --set t_end=600
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: t_end must not exceed t_max: t_end = 600 \\(--set t_end=600\\), t_max = 500 \\(default\\)\n$")
# Missing configuration file given to `vesicle run` (CLI11 checks it before vesicle reads it).
vesicle_cli_test(cli_bad_missing_config_run
  ARGS run no_such_config.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: cannot read configuration file 'no_such_config\\.toml': ")

# Bad meshes through `vesicle mesh load` (every defect of tests/data/meshes/bad/README.md that
# the issue lists; open.off, malformed and missing files are in the mesh load section above).
vesicle_cli_test(cli_bad_mesh_nonmanifold_edge
  ARGS mesh load ${bad_mesh}/nonmanifold_edge.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/nonmanifold_edge\\.off: non-manifold edge \\(0, 1\\) shared by 4 triangles")
vesicle_cli_test(cli_bad_mesh_nonmanifold_vertex
  ARGS mesh load ${bad_mesh}/nonmanifold_vertex.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/nonmanifold_vertex\\.off: non-manifold vertex 0")
vesicle_cli_test(cli_bad_mesh_inconsistent_orientation
  ARGS mesh load ${bad_mesh}/inconsistent_orientation.obj
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/inconsistent_orientation\\.obj: inconsistent orientation: triangles 0 and 3")
vesicle_cli_test(cli_bad_mesh_inward
  ARGS mesh load ${bad_mesh}/inward.ply
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/inward\\.ply: enclosed volume -1\\.33333 is negative: normals point inward")
vesicle_cli_test(cli_bad_mesh_duplicate_triangle
  ARGS mesh load ${bad_mesh}/duplicate_triangle.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/duplicate_triangle\\.off: duplicate triangle 8 \\(same vertices as triangle 0\\)")
vesicle_cli_test(cli_bad_mesh_repeated_vertex
  ARGS mesh load ${bad_mesh}/repeated_vertex.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/repeated_vertex\\.off:11: degenerate face 2: repeated vertex \\(1, 1, 4\\)")
vesicle_cli_test(cli_bad_mesh_zero_area
  ARGS mesh load ${bad_mesh}/zero_area.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/zero_area\\.off: degenerate triangle 5 \\(vertices 0, 4, 1\\) has \\(near\\) zero area")
vesicle_cli_test(cli_bad_mesh_isolated_vertex
  ARGS mesh load ${bad_mesh}/isolated_vertex.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/isolated_vertex\\.off: isolated vertex 6 \\(in no triangle\\)")
vesicle_cli_test(cli_bad_mesh_nan_coordinate
  ARGS mesh load ${bad_mesh}/nan_coordinate.obj
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/nan_coordinate\\.obj:3: non-finite coordinate 'nan' for y coordinate of vertex 3")
vesicle_cli_test(cli_bad_mesh_empty_file
  ARGS mesh load ${bad_mesh}/empty.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/empty\\.off:[0-9]+: unexpected end of file")
file(MAKE_DIRECTORY ${cli_work_dir}/a_folder.off)
vesicle_cli_test(cli_bad_mesh_is_a_folder
  ARGS mesh load a_folder.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: cannot open mesh file 'a_folder\\.off': Is a directory\n$")
# ... and as the initial surface of a run (checked before the first step).
vesicle_cli_test(cli_bad_mesh_in_run
  ARGS run --output bad_mesh_run --set surface=file --set mesh_file=${bad_mesh}/open.off
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: [^\n]*bad/open\\.off: surface is not closed: edge \\([0-9]+, [0-9]+\\) belongs to only triangle")
vesicle_cli_test(cli_bad_missing_mesh_in_run
  ARGS run ${bad_config}/missing_mesh_file.toml --output missing_mesh_run
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: mesh_file = \"no_such_mesh\\.off\" \\([^\n]*missing_mesh_file\\.toml:[0-9]+\\): [^\n]*cannot open mesh file 'no_such_mesh\\.off': No such file or directory\n$")

# Output folders: one that cannot be created, one that cannot be written, one that holds a
# run (refused; --overwrite replaces it).
vesicle_cli_test(cli_bad_output_not_creatable
  ARGS run --output ${bad_config}/good.toml/run --set level=1
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: cannot create output folder '[^\n]*good\\.toml/run': Not a directory\n$")
vesicle_cli_test(cli_bad_output_not_writable
  ARGS run --output /proc --set level=1
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: output folder '/proc' is not writable: ")
file(WRITE ${cli_work_dir}/held_run/diagnostics.csv "step,t\n1,0.001\n")
vesicle_cli_test(cli_bad_output_holds_run
  ARGS run --output held_run --set level=1
  EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: output folder 'held_run' already holds a run \\(diagnostics\\.csv\\)")
add_test(NAME cli_output_fake_run
  COMMAND /usr/bin/python3 -c "import json, os\nos.makedirs('overwritten_run', exist_ok=True)\njson.dump({'steps': 999}, open('overwritten_run/summary.json', 'w'))"
  WORKING_DIRECTORY ${cli_work_dir})
set_tests_properties(cli_output_fake_run PROPERTIES LABELS quick FIXTURES_SETUP cli_fake_run)
vesicle_cli_test(cli_output_overwrite_replaces_run
  ARGS run --output overwritten_run --overwrite --set level=1 --set max_steps=1
           --set pre_relax_steps=0
  STDOUT "stopped: max_steps at t = [^\n]* after 1 steps"
  FIXTURES_REQUIRED cli_fake_run FIXTURES_SETUP cli_overwritten_run)
vesicle_cli_python_check(cli_output_overwrite_replaced_summary cli_overwritten_run
  -c "import json, sys\nsteps = json.load(open('overwritten_run/summary.json'))['steps']\nsys.exit(0 if steps == 1 else f'summary.json not replaced: steps = {steps}')")

# ---- vesicle plot, render, sweep (tiny runs: icosphere level 2, a few steps) ----
set(tools_example ${PROJECT_SOURCE_DIR}/examples/paper/phi0_Re3_k0.02.toml)
# Level 2 does not resolve eps = 0.02 (h/2 = 0.162): the run says so on stderr.
vesicle_cli_test(cli_tools_run
  STDOUT "stopped: max_steps at t = .* after 4 steps"
  STDERR "^vesicle: note: the P2 node spacing h/2 = 0\\.162 at the interface is 8\\.1 eps \\(eps = 0\\.02\\): the interface is under-resolved"
  ARGS run ${tools_example} --output tools_run --overwrite
       --set level=2 --set max_steps=4 --set output_interval=2
  FIXTURES_SETUP cli_tools_run)

# plot: two PNGs of the requested size, not blank; a comparison of two runs with labels.
vesicle_cli_test(cli_plot
  STDOUT "wrote tools_plot/energies\\.png" "wrote tools_plot/curvature\\.png"
  ARGS plot tools_run tools_run --labels "constant k" "same run" --mark-times 0.002
       --output tools_plot --width 900 --height 600
  FIXTURES_REQUIRED cli_tools_run FIXTURES_SETUP cli_tools_plot)
foreach(image energies curvature)
  vesicle_cli_python_check(cli_plot_${image}_png cli_tools_plot
    ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py tools_plot/${image}.png --size 900x600)
endforeach()
# Without volume_constraint no osmotic-pressure plot; with it (a spheroid of v = 0.9) the third PNG.
vesicle_cli_python_check(cli_plot_no_osmotic_pressure cli_tools_plot
  -c "import os, sys\nsys.exit('osmotic_pressure.png written without volume_constraint' if os.path.exists('tools_plot/osmotic_pressure.png') else 0)")
vesicle_cli_test(cli_tools_volume_run
  STDOUT "stopped: max_steps at t = .* after 3 steps"
  ARGS run ${tools_example} --output tools_volume_run --overwrite --set level=2
       --set surface=ellipsoid --set ellipsoid_reduced_volume=0.9 --set volume_constraint=true
       --set max_steps=3
  FIXTURES_SETUP cli_tools_volume_run)
vesicle_cli_test(cli_plot_osmotic_pressure
  STDOUT "wrote tools_volume_plot/osmotic_pressure\\.png"
  ARGS plot tools_volume_run tools_run --output tools_volume_plot --width 900 --height 600
  FIXTURES_REQUIRED cli_tools_run cli_tools_volume_run FIXTURES_SETUP cli_tools_volume_plot)
vesicle_cli_python_check(cli_plot_osmotic_pressure_png cli_tools_volume_plot
  ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py tools_volume_plot/osmotic_pressure.png --size 900x600)
vesicle_cli_test(cli_plot_missing_folder
  ARGS plot no_such_run
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: run folder 'no_such_run' does not exist\n$")
vesicle_cli_test(cli_plot_not_a_run
  ARGS plot ${cli_data}
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: '[^\n]*tests/data' holds no diagnostics\\.csv")
vesicle_cli_test(cli_plot_label_count
  ARGS plot tools_run --labels a b
  EXIT 1 ONE_LINE_STDERR STDERR "--labels: 2 labels for 1 run folders"
  FIXTURES_REQUIRED cli_tools_run)

# render: every snapshot (steps 0, 2, 4) by phi and |P u|, at the requested size, not blank;
# the phi images show both phases (phi0 = tanh(alpha x_1)).
vesicle_cli_test(cli_render
  STDOUT "wrote tools_render/phi_000000\\.png" "wrote tools_render/abs_Pu_000002\\.png"
         "wrote tools_render/phi_000004\\.png" "wrote tools_render/abs_Pu_000004\\.png"
  ARGS render tools_run --steps all --output tools_render --width 480 --height 360
  FIXTURES_REQUIRED cli_tools_run FIXTURES_SETUP cli_tools_render)
foreach(image phi_000000 phi_000004)
  vesicle_cli_python_check(cli_render_${image}_png cli_tools_render
    ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py tools_render/${image}.png --size 480x360
    --red-and-blue)
endforeach()
vesicle_cli_python_check(cli_render_abs_Pu_000004_png cli_tools_render
  ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py tools_render/abs_Pu_000004.png --size 480x360)
vesicle_cli_test(cli_render_not_a_run
  ARGS render ${cli_data}
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: '[^\n]*tests/data' holds no fields\\.pvd")
vesicle_cli_test(cli_render_unknown_step
  ARGS render tools_run --steps 3
  EXIT 1 ONE_LINE_STDERR
  STDERR "--steps '3': not a snapshot of tools_run/fields\\.pvd .*steps 0, 2, 4\\)\n$"
  FIXTURES_REQUIRED cli_tools_run)

# sweep: a 2x1 grid (Re = 3, 1; k1 = k2 = 0.1, linked keys), 2 at a time, from an empty folder;
# then the same grid from a file, which finds both runs finished and only rewrites the tables.
add_test(NAME cli_sweep_clean COMMAND ${CMAKE_COMMAND} -E rm -rf tools_sweep tools_sweep_fail
                                      tools_sweep_restart
         WORKING_DIRECTORY ${cli_work_dir})
set_tests_properties(cli_sweep_clean PROPERTIES LABELS quick FIXTURES_SETUP cli_sweep_clean)
vesicle_cli_test(cli_sweep
  STDOUT "2 runs \\(0 already finished\\), 2 at a time" " Re=3_k1\\+k2=0\\.1: max_steps at t = "
         " Re=1_k1\\+k2=0\\.1: max_steps at t = " "tables in tools_sweep/sweep\\.csv"
  ARGS sweep ${tools_example} --grid Re=3,1 --grid k1+k2=0.1 --set level=2 --set max_steps=2
       --set output_interval=0 --jobs 2 --output tools_sweep
  FIXTURES_REQUIRED cli_sweep_clean FIXTURES_SETUP cli_sweep)
vesicle_cli_python_check(cli_sweep_table cli_sweep
  ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_table.py tools_sweep --keys Re k1+k2 --rows 2
  --expect Re=3_k1+k2=0.1,Re=3,k1+k2=0.1,stop_reason=max_steps,steps=2,T=
  --expect Re=1_k1+k2=0.1,Re=1,k1+k2=0.1,stop_reason=max_steps,steps=2)
vesicle_cli_test(cli_sweep_continue
  STDOUT "2 runs \\(2 already finished\\)" "tables in tools_sweep/sweep\\.csv"
  ARGS sweep ${tools_example} --grid-file ${CMAKE_CURRENT_SOURCE_DIR}/sweep_grid.toml
       --set level=2 --set max_steps=2 --set output_interval=0 --output tools_sweep
  FIXTURES_REQUIRED cli_sweep)
# An interrupted run of a sweep continues from its checkpoint with the sweep's overrides: the
# grid value and level repeat the run's own (accepted), max_steps = 4 moves its stop.
vesicle_cli_test(cli_sweep_restart_first_part
  ARGS run ${tools_example} --output tools_sweep_restart/Re=3 --overwrite --quiet --set Re=3
       --set level=2 --set max_steps=2 --set checkpoint_interval=1 --set output_interval=0
  FIXTURES_REQUIRED cli_sweep_clean FIXTURES_SETUP cli_sweep_restart_first_part)
vesicle_cli_python_check(cli_sweep_restart_mark_interrupted cli_sweep_restart_first_part -c
  "import json\np = 'tools_sweep_restart/Re=3/summary.json'\ns = json.load(open(p))\ns['stop_reason'] = 'interrupted'\njson.dump(s, open(p, 'w'))")
set_tests_properties(cli_sweep_restart_mark_interrupted PROPERTIES
                     FIXTURES_SETUP cli_sweep_restart_interrupted)
vesicle_cli_test(cli_sweep_restart
  STDOUT "1 runs \\(0 already finished\\)" " Re=3: max_steps at t = 0\\.004 "
  ARGS sweep ${tools_example} --grid Re=3 --set level=2 --set max_steps=4 --set output_interval=0
       --output tools_sweep_restart
  FIXTURES_REQUIRED cli_sweep_restart_interrupted FIXTURES_SETUP cli_sweep_restart)
vesicle_cli_python_check(cli_sweep_restart_continued cli_sweep_restart -c
  "import json\ns = json.load(open('tools_sweep_restart/Re=3/summary.json'))\nassert s['steps'] == 4 and s['restarted_at_step'] == 2, s\nassert len(open('tools_sweep_restart/Re=3/diagnostics.csv').readlines()) == 6")
set_tests_properties(cli_sweep_restart_continued PROPERTIES
                     FIXTURES_SETUP cli_sweep_restart_checked)
# A run that stopped at max_steps is finished for the same sweep, but continues from its last
# checkpoint when the sweep raises max_steps (here 4 -> 6).
vesicle_cli_test(cli_sweep_more_steps
  STDOUT "1 runs \\(0 already finished\\)" " Re=3: max_steps at t = 0\\.006 "
  ARGS sweep ${tools_example} --grid Re=3 --set level=2 --set max_steps=6 --set output_interval=0
       --output tools_sweep_restart
  FIXTURES_REQUIRED cli_sweep_restart_checked FIXTURES_SETUP cli_sweep_more_steps)
vesicle_cli_python_check(cli_sweep_more_steps_continued cli_sweep_more_steps -c
  "import json\ns = json.load(open('tools_sweep_restart/Re=3/summary.json'))\nassert s['steps'] == 6 and s['restarted_at_step'] == 4, s\nassert len(open('tools_sweep_restart/Re=3/diagnostics.csv').readlines()) == 8")
# A failing run (its mesh file does not exist) is a table row; the other run still runs.
vesicle_cli_test(cli_sweep_failure
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: 1 of 2 runs failed \\(see tools_sweep_fail/sweep\\.md\\)"
  STDOUT " surface=file: failure: mesh_file = \"no_such_mesh\\.off\" [^\n]*: cannot open mesh file 'no_such_mesh\\.off'"
  ARGS sweep ${tools_example} --grid surface=icosphere,file --set mesh_file=no_such_mesh.off
       --set level=2 --set max_steps=1 --set output_interval=0 --output tools_sweep_fail
  FIXTURES_REQUIRED cli_sweep_clean FIXTURES_SETUP cli_sweep_failure)
vesicle_cli_python_check(cli_sweep_failure_table cli_sweep_failure
  ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_table.py tools_sweep_fail --keys surface --rows 2
  --expect surface=icosphere,stop_reason=max_steps,steps=1
  --expect surface=file,stop_reason=failure,message~no_such_mesh.off)
# critical-times: synthetic runs with known crossings (make_critical_times_runs.py): T(K0) is
# the first time min K < K0, inf after equilibrium; an unfinished run is open (no CSV row).
add_test(NAME cli_critical_times_runs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_critical_times_runs.py
                 critical_times_runs
         WORKING_DIRECTORY ${cli_work_dir})
set_tests_properties(cli_critical_times_runs PROPERTIES LABELS quick
                     FIXTURES_SETUP cli_critical_times_runs)
vesicle_cli_test(cli_critical_times
  STDOUT "\\| 3 \\| 0\\.02 \\| -10 \\| 3 \\| 3 \\|" "\\| 1 \\| 0\\.02/0\\.5 \\| -5 \\| > 1 \\(running\\)"
  ARGS critical-times critical_times_runs --K0 -5,-10,-20 --output critical_times.csv
  FIXTURES_REQUIRED cli_critical_times_runs FIXTURES_SETUP cli_critical_times)
vesicle_cli_python_check(cli_critical_times_csv cli_critical_times
  ${CMAKE_CURRENT_SOURCE_DIR}/make_critical_times_runs.py --check critical_times.csv)
vesicle_cli_test(cli_critical_times_positive_K0
  ARGS critical-times critical_times_runs --K0 5
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: --K0 '5': every threshold must be < 0"
  FIXTURES_REQUIRED cli_critical_times_runs)

vesicle_cli_test(cli_sweep_bad_grid
  ARGS sweep --grid Re --output tools_sweep_bad
  EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: --grid Re: expected key=value1,value2")
vesicle_cli_test(cli_sweep_unknown_key
  ARGS sweep --grid epss=1,2 --output tools_sweep_bad
  EXIT 1 ONE_LINE_STDERR STDERR "unknown key 'epss' \\(did you mean 'eps'\\?\\)")
vesicle_cli_test(cli_sweep_bad_grid_file
  ARGS sweep --grid-file ${CMAKE_CURRENT_SOURCE_DIR}/sweep_grid_not_array.toml
  EXIT 1 ONE_LINE_STDERR
  STDERR "sweep_grid_not_array\\.toml:2: key 'Re' must be a non-empty array of values")

# ---- vesicle sweep --scheduler slurm (docs/slurm.md); the Slurm test itself is label slurm ----
vesicle_add_test(slurm_script_test LABEL quick SOURCES slurm_script_test.cpp
                 LIBS vesicle_slurm_script)
# --dry-run writes the run list and the array script (2 runs, tasks 0-1) and prints it.
add_test(NAME cli_sweep_slurm_clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf tools_sweep_slurm tools_sweep_no_sbatch
         WORKING_DIRECTORY ${cli_work_dir})
set_tests_properties(cli_sweep_slurm_clean PROPERTIES LABELS quick
                     FIXTURES_SETUP cli_sweep_slurm_clean)
set(slurm_sweep_args ${tools_example} --grid Re=3,1 --set level=1 --set pre_relax_steps=0
    --set max_steps=1 --set output_interval=0 --output tools_sweep_slurm)
vesicle_cli_test(cli_sweep_slurm_dry_run
  STDOUT "^#!/bin/bash\n" "\n#SBATCH --array=0-1%1\n" "\n#SBATCH --partition=short\n"
         "\n#SBATCH --time=30\n" "\n#SBATCH --account=membranes\n"
         "\n#SBATCH --output=[^\n]*/tools_sweep_slurm/slurm/%A_%a\\.out\n"
         "\nexec '[^\n]*/vesicle' sweep --task '[^\n]*/tools_sweep_slurm' --task-index \"\\$SLURM_ARRAY_TASK_ID\"\n"
         "wrote [^\n]*/tools_sweep_slurm/sweep\\.sbatch for 2 of 2 runs \\(0 already finished\\); submit it with: sbatch "
  ARGS sweep ${slurm_sweep_args} --scheduler slurm --dry-run --partition short --time 30
       --max-running 1 --sbatch-option=--account=membranes
  FIXTURES_REQUIRED cli_sweep_slurm_clean FIXTURES_SETUP cli_sweep_slurm_dry_run)
add_test(NAME cli_sweep_slurm_script_syntax COMMAND bash -n tools_sweep_slurm/sweep.sbatch
         WORKING_DIRECTORY ${cli_work_dir})
set_tests_properties(cli_sweep_slurm_script_syntax PROPERTIES LABELS quick
                     FIXTURES_REQUIRED cli_sweep_slurm_dry_run)
# The array task, run by hand as Slurm would: task 0 starts its run, then finds it finished;
# --collect sees one stopped run and one not run.
vesicle_cli_test(cli_sweep_task_runs
  STDOUT "^vesicle sweep task 0: run Re=3: starts \\(output in [^\n]*tools_sweep_slurm/Re=3/run\\.log\\)\n$"
  ARGS sweep --task tools_sweep_slurm --task-index 0
  FIXTURES_REQUIRED cli_sweep_slurm_dry_run FIXTURES_SETUP cli_sweep_task_runs)
vesicle_cli_test(cli_sweep_task_skips_finished
  STDOUT "^vesicle sweep task 0: run Re=3: finished, nothing to do\n$"
  ARGS sweep --task tools_sweep_slurm --task-index 0
  FIXTURES_REQUIRED cli_sweep_task_runs FIXTURES_SETUP cli_sweep_task_skips_finished)
vesicle_cli_test(cli_sweep_collect
  STDOUT "2 runs in tools_sweep_slurm: 1 stopped, 0 unfinished, 1 not run, 0 failed"
         "tables in tools_sweep_slurm/sweep\\.csv"
  ARGS sweep --collect tools_sweep_slurm
  FIXTURES_REQUIRED cli_sweep_task_skips_finished FIXTURES_SETUP cli_sweep_collect)
vesicle_cli_python_check(cli_sweep_collect_table cli_sweep_collect
  ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_table.py tools_sweep_slurm --keys Re --rows 2
  --expect Re=3,stop_reason=max_steps,steps=1 --expect Re=1,stop_reason=not_run,steps=)
set_tests_properties(cli_sweep_collect_table PROPERTIES FIXTURES_SETUP cli_sweep_collect_table)
# A run being run by another process (its run.log locked) is left alone by a task and by the
# local sweep.
vesicle_cli_python_check(cli_sweep_locked_run cli_sweep_collect_table
  ${CMAKE_CURRENT_SOURCE_DIR}/check_run_lock.py $<TARGET_FILE:vesicle> tools_sweep_slurm 1 Re=1
  -- ${slurm_sweep_args})
# Bad options: one line each (docs/errors.md, "Sweeps").
function(vesicle_sweep_bad_option name message)
  vesicle_cli_test(cli_sweep_bad_${name} EXIT 1 ONE_LINE_STDERR STDERR "^vesicle: error: ${message}"
                   ARGS sweep ${ARGN})
endfunction()
vesicle_sweep_bad_option(scheduler "--scheduler 'pbs': expected local or slurm\n$"
  ${slurm_sweep_args} --scheduler pbs)
vesicle_sweep_bad_option(slurm_option_locally "--partition is an option of --scheduler slurm\n$"
  ${slurm_sweep_args} --partition short)
vesicle_sweep_bad_option(jobs_on_slurm "--jobs runs that many runs at a time on this machine; with --scheduler slurm"
  ${slurm_sweep_args} --scheduler slurm --jobs 2)
vesicle_sweep_bad_option(time "--time '4h': expected minutes, minutes:seconds, hours:minutes:seconds"
  ${slurm_sweep_args} --scheduler slurm --dry-run --time 4h)
vesicle_sweep_bad_option(written_sbatch_option "--sbatch-option=--array=0-3: vesicle sweep writes #SBATCH --array itself"
  ${slurm_sweep_args} --scheduler slurm --dry-run --sbatch-option=--array=0-3)
vesicle_sweep_bad_option(vesicle_path "--vesicle 'no_such_vesicle': not an executable file"
  ${slurm_sweep_args} --scheduler slurm --dry-run --vesicle no_such_vesicle)
vesicle_sweep_bad_option(prologue "--prologue 'no_such_prologue\\.sh': cannot read it: No such file or directory\n$"
  ${slurm_sweep_args} --scheduler slurm --dry-run --prologue no_such_prologue.sh)
vesicle_sweep_bad_option(collect_with_grid "--collect reads the sweep from DIR/sweep\\.json: --grid cannot be given with it\n$"
  --collect tools_sweep_slurm --grid Re=1,2)
vesicle_sweep_bad_option(collect_not_a_sweep "cannot read the run list 'no_such_sweep/sweep\\.json': No such file or directory \\(is 'no_such_sweep' a folder written by vesicle sweep\\?\\)\n$"
  --collect no_such_sweep)
vesicle_sweep_bad_option(task_without_index "--task DIR and --task-index N go together"
  --task tools_sweep_slurm)
vesicle_sweep_bad_option(task_index "--task-index 2: the sweep in 'tools_sweep_slurm' has 2 runs \\(indices 0 to 1\\)\n$"
  --task tools_sweep_slurm --task-index 2)
set_tests_properties(cli_sweep_bad_task_index PROPERTIES FIXTURES_REQUIRED cli_sweep_slurm_dry_run)
# Without Slurm's commands in PATH (nothing is written).
add_test(NAME cli_sweep_bad_no_sbatch
         COMMAND ${CMAKE_COMMAND} -E env PATH=/nonexistent
                 ${CMAKE_COMMAND} -DEXIT=1 -DONE_LINE_STDERR=ON -DN_STDOUT=0 -DN_STDERR=1
                 "-DSTDERR_0=^vesicle: error: sbatch not found in PATH: run vesicle sweep --scheduler slurm where"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake
                 -- $<TARGET_FILE:vesicle> sweep ${tools_example} --grid Re=3,1
                 --scheduler slurm --output tools_sweep_no_sbatch
         WORKING_DIRECTORY ${cli_work_dir})
set_tests_properties(cli_sweep_bad_no_sbatch PROPERTIES LABELS quick
                     FIXTURES_REQUIRED cli_sweep_slurm_clean FIXTURES_SETUP cli_sweep_no_sbatch)
add_test(NAME cli_sweep_bad_no_sbatch_wrote_nothing
         COMMAND /usr/bin/python3 -c "import os, sys\nsys.exit('tools_sweep_no_sbatch was created' if os.path.exists('tools_sweep_no_sbatch') else 0)"
         WORKING_DIRECTORY ${cli_work_dir})
set_tests_properties(cli_sweep_bad_no_sbatch_wrote_nothing PROPERTIES LABELS quick
                     FIXTURES_REQUIRED cli_sweep_no_sbatch)

# The whole round trip on a real single-node Slurm (munged, slurmctld, slurmd started and
# stopped by the test; root): submit, resubmit to continue from checkpoints, collect, and
# compare with the same sweep run by --jobs. `ctest --preset slurm`.
add_test(NAME slurm_sweep
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.py
                 $<TARGET_FILE:vesicle> ${tools_example}
         WORKING_DIRECTORY ${cli_work_dir})
set_tests_properties(slurm_sweep PROPERTIES LABELS slurm TIMEOUT 900 RUN_SERIAL ON)

foreach(command sweep plot render)
  vesicle_cli_test(cli_${command}_help ARGS ${command} --help STDOUT "Usage: .* ${command} ")
endforeach()

# ---- vesicle bench: level 2 (flow system 7 * 642 + 162 + 6 momentum multipliers = 4662 unknowns), 2 steps ----
vesicle_cli_test(cli_bench_json
  ARGS bench --level 2 --steps 2 --json --csv bench.csv
  STDOUT "^{\n.*\n}\n$" STDOUT_FILE bench.json FIXTURES_SETUP cli_bench_json)
vesicle_cli_python_check(cli_bench_json_checks cli_bench_json
  ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.py bench.json bench.csv --level 2 --steps 2
  --unknowns-flow 4662)

# ---- checkpoint and restart (docs/checkpoints.md) ----
# A run of 8 steps, and a run of 4 steps restarted to 8, give identical diagnostics (but the
# wall times) and byte-identical snapshots.
set(restart_settings --quiet --overwrite --set level=2 --set checkpoint_interval=2
    --set output_interval=2)
vesicle_cli_test(cli_restart_reference ARGS run --output restart_full ${restart_settings}
  --set max_steps=8 FIXTURES_SETUP cli_restart_full)
vesicle_cli_test(cli_restart_first_half ARGS run --output restart_half ${restart_settings}
  --set max_steps=4 FIXTURES_SETUP cli_restart_half)
vesicle_cli_test(cli_restart_refuses_physics_key EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: --set eps=0\\.1: 'eps' is 0\\.02 in the checkpoint and cannot change on restart"
  ARGS run --restart restart_half --set eps=0.1 FIXTURES_REQUIRED cli_restart_half)
# level = 2 repeats the run's own value: accepted.
vesicle_cli_test(cli_restart_second_half ARGS run --restart restart_half --set max_steps=8
  --set level=2
  STDOUT "restarting from restart_half/checkpoints/checkpoint_000004\\.vckp"
         "continuing at step 4" "stopped: max_steps at t = 0\\.008 after 8 steps"
  FIXTURES_REQUIRED cli_restart_half FIXTURES_SETUP cli_restart_continued)
set_tests_properties(cli_restart_refuses_physics_key PROPERTIES DEPENDS cli_restart_first_half)
set_tests_properties(cli_restart_second_half PROPERTIES DEPENDS cli_restart_refuses_physics_key)
# summary.json's wall time adds the first process's (from the checkpoint) to the second's.
vesicle_cli_python_check(cli_restart_wall_time_adds_up cli_restart_continued -c
  "import json\ns = json.load(open('restart_half/summary.json'))\nassert s['restarted_at_step'] == 4 and s['wall_s'] > s['wall_s_this_process'] > 0, s")
vesicle_cli_python_check(cli_restart_is_bitwise cli_restart_full
  ${CMAKE_CURRENT_SOURCE_DIR}/compare_runs.py restart_full restart_half)
set_tests_properties(cli_restart_is_bitwise PROPERTIES
                     FIXTURES_REQUIRED "cli_restart_full;cli_restart_continued")
vesicle_cli_test(cli_restart_without_checkpoint EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: cannot restart: '[^']*' holds no checkpoints/checkpoint_\\*\\.vckp"
  ARGS run --restart ${cli_data})
vesicle_cli_test(cli_restart_with_config_file EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: --restart continues the run in its folder with its own configuration"
  ARGS run ${PROJECT_SOURCE_DIR}/examples/paper/phi0_Re3_k0.02.toml --restart ${cli_data})
# A step that keeps failing (every moved mesh is below min_angle_limit): retried with half the
# step, then the run stops with the reason in summary.json and on stderr, exit status 1.
vesicle_cli_test(cli_run_failure_is_reported EXIT 1
  STDERR "vesicle: step 1 \\(t = 0\\.001\\): mesh quality collapsed, min angle [0-9.]+ deg < min_angle_limit 60 deg; retrying with tau = 0\\.0005"
         "vesicle: error: run failed: step 1 \\(t = 0\\.0005\\): mesh quality collapsed[^\n]*checkpoint of the last good step \\(0\\) are in 'run_failure'"
  ARGS run --output run_failure --overwrite --quiet --set level=2 --set min_angle_limit=60
       --set max_retries=1
  FIXTURES_SETUP cli_run_failure)
vesicle_cli_python_check(cli_run_failure_summary cli_run_failure -c
  "import json\ns = json.load(open('run_failure/summary.json'))\nassert s['stop_reason'] == 'failure' and s['failed_step'] == 1 and s['failed_t'] == 0.0005 and s['retried_steps'] == 1 and 'mesh quality collapsed' in s['message'], s")
# SIGKILL during steps and output; restart from the last checkpoint; SIGINT; damaged checkpoints.
add_test(NAME cli_kill_and_restart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_and_restart.py
                 $<TARGET_FILE:vesicle> ${cli_work_dir})
set_tests_properties(cli_kill_and_restart PROPERTIES LABELS quick)

# ---- vesicle convergence: a tiny study (levels 0, 1 against 2, eps = 0.3: 4 CPU seconds), its
# files and plot ----
vesicle_cli_test(cli_convergence_tiny
  STDOUT "levels 0-1 against level 2" "reference level 2: 64 steps" "results in conv_tiny"
  ARGS convergence --levels 0-1 --reference-level 2 --t-end 0.002 --output conv_tiny --overwrite
       --set eps=0.3 --set beta=4
  FIXTURES_SETUP cli_convergence_tiny)
vesicle_cli_python_check(cli_convergence_tiny_files cli_convergence_tiny
  ${CMAKE_CURRENT_SOURCE_DIR}/check_convergence_output.py conv_tiny 0 1)
# SIGKILL during the reference run; --restart continues it to the same errors; damaged progress.
add_test(NAME cli_convergence_kill_and_restart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_study_and_restart.py
                 $<TARGET_FILE:vesicle> ${cli_work_dir})
set_tests_properties(cli_convergence_kill_and_restart PROPERTIES LABELS quick)
vesicle_cli_test(cli_convergence_restart_keeps_settings EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: --restart continues the study in its folder with its own settings"
  ARGS convergence --restart conv_none --levels 1-2)
vesicle_cli_test(cli_convergence_restart_needs_study EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: cannot continue the study in 'conv_none': cannot read 'conv_none/study.json'"
  ARGS convergence --restart conv_none)
vesicle_cli_test(cli_convergence_existing_study EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: output folder 'conv_tiny' already holds a study; continue it with --restart conv_tiny"
  ARGS convergence --levels 0-1 --reference-level 2 --output conv_tiny
  FIXTURES_REQUIRED cli_convergence_tiny)
vesicle_cli_test(cli_convergence_reference_not_finer EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: convergence study: the reference level 2 must be finer than level 2"
  ARGS convergence --levels 1-2 --reference-level 2 --output conv_bad)
vesicle_cli_test(cli_convergence_bad_levels EXIT 1 ONE_LINE_STDERR
  STDERR "^vesicle: error: --levels '3-1': expected FIRST-LAST"
  ARGS convergence --levels 3-1 --output conv_bad)
vesicle_cli_test(cli_convergence_help
  ARGS convergence --help
  STDOUT "Usage: .* convergence " "--levels" "--reference-level" "--t-end" "--tau-ratio"
         "--checkpoint-interval" "--restart")
