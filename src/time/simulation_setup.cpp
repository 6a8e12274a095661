#include "time/simulation_setup.hpp"

#include "common/error.hpp"
#include "io/mesh_reader.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/exact_surface.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/torus.hpp"

namespace vesicle {

namespace {

Vec3 ellipsoid_axes(const Config& c) {
  const Real v = c.get_real("ellipsoid_reduced_volume");
  if (v > 0) {
    return spheroid_semi_axes(v, c.get_string("ellipsoid_spheroid") == "oblate"
                                     ? SpheroidShape::oblate
                                     : SpheroidShape::prolate);
  }
  return {c.get_real("ellipsoid_a"), c.get_real("ellipsoid_b"), c.get_real("ellipsoid_c")};
}

SurfaceMeshData make_surface(const Config& c) {
  const std::string& kind = c.get_string("surface");
  const int level = static_cast<int>(c.get_int("level"));
  if (kind == "icosphere") return make_icosphere(level, c.get_real("radius"));
  if (kind == "ellipsoid") {
    const Vec3 axes = ellipsoid_axes(c);
    return make_ellipsoid(level, axes[0], axes[1], axes[2]);
  }
  if (kind == "torus") {
    return make_torus(c.get_real("torus_R"), c.get_real("torus_r"),
                      static_cast<int>(c.get_int("torus_n_major")),
                      static_cast<int>(c.get_int("torus_n_minor")));
  }
  try {
    return read_mesh(c.get_string("mesh_file"));
  } catch (const Error& e) {
    VESICLE_THROW(c.describe("mesh_file") << ": " << e.what());
  }
}

// The analytic surface the surface keys describe; none for a mesh_file.
SurfaceRetraction exact_surface(const Config& c) {
  const std::string& kind = c.get_string("surface");
  if (kind == "icosphere") return sphere_retraction(c.get_real("radius"));
  if (kind == "ellipsoid") {
    const Vec3 axes = ellipsoid_axes(c);
    return ellipsoid_retraction(axes[0], axes[1], axes[2]);
  }
  if (kind == "torus") return torus_retraction(c.get_real("torus_R"), c.get_real("torus_r"));
  return {};
}

ReducedModel reduced_model(const std::string& name) {
  if (name == "one_component") return ReducedModel::one_component;
  if (name == "stationary_two_phase") return ReducedModel::stationary_two_phase;
  if (name == "stationary_one_phase") return ReducedModel::stationary_one_phase;
  if (name == "overdamped") return ReducedModel::overdamped;
  return ReducedModel::full;
}

InitialPhase initial_phase(const std::string& name) {
  if (name == "phi1") return InitialPhase::phi1;
  if (name == "constant") return InitialPhase::constant;
  return InitialPhase::phi0;
}

}  // namespace

SimulationSetup make_simulation_setup(const Config& c, std::optional<SurfaceMeshData> surface) {
  const bool surface_from_keys = !surface;
  SimulationSetup setup{surface ? std::move(*surface) : make_surface(c), {}, {}, {}};
  setup.output_interval = static_cast<int>(c.get_int("output_interval"));
  ModelParameters& m = setup.settings.model;
  m.eps = c.get_real("eps");
  m.m = c.get_real("m");
  m.sigma = c.get_real("sigma");
  m.Re = c.get_real("Re");
  m.gamma = c.get_real("gamma");
  m.k = {c.get_real("k1"), c.get_real("k2")};
  m.H0 = {c.get_real("H0_1"), c.get_real("H0_2")};
  m.gl_normal_force = c.get_bool("gl_normal_force");
  m.conserve_momentum = c.get_bool("conserve_momentum");
  m.volume_constraint = c.get_bool("volume_constraint");
  m.shape_operator = c.get_string("shape_operator") == "projected_normal"
                         ? ShapeOperatorMethod::projected_normal
                         : ShapeOperatorMethod::p2_map;
  m.redistribution = c.get_string("redistribution") == "incremental"
                         ? MeshRedistribution::incremental
                         : MeshRedistribution::balance;
  m.model = reduced_model(c.get_string("model"));
  m.area_constraint = c.get_string("area_constraint") == "global" ? AreaConstraint::global
                                                                  : AreaConstraint::local;

  SimulationSettings& s = setup.settings;
  s.initial_phase = initial_phase(c.get_string("initial_phase"));
  s.alpha = c.get_real("alpha");
  s.beta = c.get_real("beta");
  s.n_gaussians = static_cast<int>(c.get_int("n_gaussians"));
  s.seed = static_cast<std::uint64_t>(c.get_int("seed"));
  s.phi_constant = c.get_real("phi_constant");
  s.initial_rotation = c.get_real("initial_rotation");
  s.tau = c.get_real("tau");
  s.quadrature_degree = static_cast<int>(c.get_int("quadrature_degree"));
  s.linear_solver = c.get_string("linear_solver");
  s.relax_max_iterations = static_cast<int>(c.get_int("pre_relax_steps"));
  s.relax_tolerance = c.get_real("pre_relax_tol");
  s.min_angle_limit = c.get_real("min_angle_limit");
  if (c.get_bool("adapt")) {
    MeshAdaptationSettings a;
    a.interval = static_cast<int>(c.get_int("adapt_interval"));
    MarkingParameters& mark = a.marking;
    mark.delta = c.get_real("adapt_band_delta");
    mark.buffer_layers = static_cast<int>(c.get_int("adapt_buffer_layers"));
    // h_T is a vertex edge, twice the P2 node spacing.
    mark.interface_h = 2 * c.get_real("adapt_interface_spacing") * m.eps;
    mark.curvature_bound = c.get_real("adapt_curvature_bound");
    mark.max_generation = 2 * static_cast<int>(c.get_int("adapt_max_level") - c.get_int("level"));
    mark.min_angle_degrees = c.get_real("adapt_swap_angle");
    mark.max_swap_bend_degrees = c.get_real("adapt_swap_bend");
    if (surface_from_keys) a.initial_surface = exact_surface(c);
    s.adaptation = a;
  }

  TimeStepSettings& ts = setup.time_step;
  ts.adaptive = c.get_bool("adaptive_tau");
  ts.tau = s.tau;
  ts.tolerance = c.get_real("tau_tolerance");
  ts.velocity_is_state = m.has_inertia();
  ts.rule = c.get_string("tau_rule") == "pi" ? StepSizeRule::pi : StepSizeRule::elementary;
  ts.tau_min = c.get_real("tau_min");
  ts.tau_max = c.get_real("tau_max");
  ts.max_retries = static_cast<int>(c.get_int("max_retries"));
  setup.checkpoint_interval = static_cast<int>(c.get_int("checkpoint_interval"));

  StopCriteria& stop = setup.stop;
  const Real t_end = c.get_real("t_end");
  stop.t_end = t_end > 0 ? t_end : c.get_real("t_max");
  stop.max_steps = c.get_int("max_steps");
  stop.K0 = c.get_real("K0");
  stop.kinetic_tolerance = c.get_real("equilibrium_kinetic_tol");
  stop.energy_rate_tolerance = c.get_real("equilibrium_energy_rate_tol");
  stop.equilibrium_window = c.get_real("equilibrium_window");
  return setup;
}

}  // namespace vesicle
