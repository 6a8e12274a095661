add_library(vesicle_models STATIC
  laplace_beltrami_problem.cpp
  discrete_surface.cpp
  surface_modification.cpp
  surface_adaptation.cpp
  adaptation_marking.cpp
  shape_operator.cpp
  flow_terms.cpp
  surface_flow_step.cpp
  bgn_defect.cpp
  cahn_hilliard_terms.cpp
  cahn_hilliard_step.cpp
  energies.cpp
  rigid_motion.cpp
  initial_conditions.cpp
)
target_link_libraries(vesicle_models PUBLIC vesicle_assembly vesicle_linalg)
