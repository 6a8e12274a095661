vesicle_add_test(time_test LABEL quick
  SOURCES energy_law_test.cpp gl_force_test.cpp reduced_models_test.cpp short_run_test.cpp rest_test.cpp
          time_step_controller_test.cpp checkpoint_test.cpp volume_constraint_run_test.cpp
          adaptive_run_test.cpp curvature_columns_test.cpp helfrich_phase_columns_test.cpp
          overdamped_test.cpp
  LIBS vesicle_time)
# Level-3 refinement runs and the level-4 default example: minutes.
vesicle_add_test(time_validation_test LABEL validation
  SOURCES default_run_validation_test.cpp refinement_validation_test.cpp
          volume_constraint_validation_test.cpp modification_jolt_test.cpp
          adapted_run_validation_test.cpp overdamped_limit_validation_test.cpp mesh_quality_run_test.cpp
          rest_validation_test.cpp
  LIBS vesicle_time)
