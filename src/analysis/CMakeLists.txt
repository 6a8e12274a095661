add_library(vesicle_analysis STATIC
  icosphere_nesting.cpp
  linear_reference_norm.cpp
  convergence_study.cpp
  study_progress.cpp
)
target_link_libraries(vesicle_analysis PUBLIC vesicle_time)
