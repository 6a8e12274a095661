# tests for src/analysis
vesicle_add_test(analysis_test LABEL quick
  SOURCES icosphere_nesting_test.cpp linear_reference_norm_test.cpp study_progress_test.cpp
  LIBS vesicle_analysis)
# The reduced convergence study (levels 3, 4 against 5, 64 level-5 steps): minutes, 3 GB.
vesicle_add_test(analysis_validation_test LABEL validation
  SOURCES convergence_study_validation_test.cpp
  LIBS vesicle_analysis)
