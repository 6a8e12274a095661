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
  cmake_parse_arguments(ARG "ONE_LINE_STDERR" "EXIT;STDOUT_FILE;FIXTURES_SETUP;FIXTURES_REQUIRED"
                        "STDOUT;STDERR;ARGS" ${ARGN})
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
      set_tests_properties(${name} PROPERTIES ${property} ${ARG_${property}})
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
vesicle_cli_test(cli_run_refuses_existing_output EXIT 1 ONE_LINE_STDERR
  STDERR "output folder 'run_short' already holds a run"
  FIXTURES_REQUIRED cli_run_short_done
  ARGS run --output run_short --set level=2 --set t_end=0.003)
set_tests_properties(cli_run_short PROPERTIES FIXTURES_SETUP cli_run_short_done)
vesicle_cli_test(cli_run_bad_key EXIT 1 ONE_LINE_STDERR
  STDERR "--set epss=0.1: unknown key 'epss' \\(did you mean 'eps'\\?\\)"
  ARGS run --output run_bad --set epss=0.1)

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
  STDERR "^vesicle: error: --set eps=0\\.1: 'eps' cannot change on restart"
  ARGS run --restart restart_half --set eps=0.1 FIXTURES_REQUIRED cli_restart_half)
vesicle_cli_test(cli_restart_second_half ARGS run --restart restart_half --set max_steps=8
  STDOUT "restarting from restart_half/checkpoints/checkpoint_000004\\.vckp"
         "continuing at step 4" "stopped: max_steps at t = 0\\.008 after 8 steps"
  FIXTURES_REQUIRED cli_restart_half FIXTURES_SETUP cli_restart_continued)
set_tests_properties(cli_restart_refuses_physics_key PROPERTIES DEPENDS cli_restart_first_half)
set_tests_properties(cli_restart_second_half PROPERTIES DEPENDS cli_restart_refuses_physics_key)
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
# SIGKILL during steps and output; restart from the last checkpoint; damaged checkpoints.
add_test(NAME cli_kill_and_restart
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_and_restart.py
                 $<TARGET_FILE:vesicle> ${cli_work_dir})
set_tests_properties(cli_kill_and_restart PROPERTIES LABELS quick)
