#include "time/simulation_keys.hpp"

#include "common/error.hpp"
#include "io/config/config.hpp"

namespace vesicle {

namespace {

using R = ValueRange;

ConfigSchema make_simulation_schema() {
  ConfigSchema s;
  // clang-format off
  s.begin_group("surface");
  s.declare_choice ("surface",     "icosphere", {"icosphere", "ellipsoid", "torus", "file"},
                    "initial surface: sphere of `radius`, ellipsoid `ellipsoid_a/b/c` (or of `ellipsoid_reduced_volume`), torus `torus_R/r`, or `mesh_file`");
  s.declare_integer("level",       4,    R::closed(0, 8),      "", "icosphere refinement level (20 * 4^level triangles), also for the ellipsoid; eps = 0.02 keeps the energy law from 4 on but needs 5 for the flow (docs/validation.md 4)");
  s.declare_real   ("radius",      1.0,  R::greater_than(0),   "1", "sphere radius (surface = icosphere)");
  s.declare_real   ("ellipsoid_a", 1.2,  R::greater_than(0),   "1", "ellipsoid semi-axis along x (surface = ellipsoid)");
  s.declare_real   ("ellipsoid_b", 1.0,  R::greater_than(0),   "1", "ellipsoid semi-axis along y (surface = ellipsoid)");
  s.declare_real   ("ellipsoid_c", 0.8,  R::greater_than(0),   "1", "ellipsoid semi-axis along z (surface = ellipsoid)");
  s.declare_real   ("ellipsoid_reduced_volume", 0.0, R::closed(0, 1), "1", "0 = the semi-axes ellipsoid_a/b/c; else, replacing them, the spheroid of area 4 pi (the unit sphere's) with this reduced volume v = 6 sqrt(pi) V / A^(3/2), symmetric about the x axis (surface = ellipsoid)");
  s.declare_choice ("ellipsoid_spheroid", "prolate", {"prolate", "oblate"},
                    "shape of the spheroid of ellipsoid_reduced_volume: elongated (a > b = c) or flattened (a < b = c) along x, the axis of phi0 = tanh(alpha x_1)");
  s.declare_real   ("torus_R",     1.0,  R::greater_than(0),   "1", "torus major radius, centre to tube axis (surface = torus)");
  s.declare_real   ("torus_r",     0.4,  R::greater_than(0),   "1", "torus minor (tube) radius, < torus_R (surface = torus)");
  s.declare_integer("torus_n_major", 64, R::at_least(3),       "", "torus cells around the z axis (surface = torus)");
  s.declare_integer("torus_n_minor", 24, R::at_least(3),       "", "torus cells around the tube (surface = torus)");
  s.declare_string ("mesh_file",   "",
                    "closed, outward-oriented triangle mesh to start from (surface = file)");

  s.begin_group("model");
  s.declare_choice ("model",       "full", {"full", "one_component", "stationary_two_phase", "stationary_one_phase", "overdamped"},
                    "full two-phase model, or a reduced one (MODEL.md 6): constant phi; fixed surface with u.nu = 0 with or without phase field; or the overdamped limit without hydrodynamics (paper appendix, docs/model.md): u = -grad_S p - p H nu + b_T + b_N with div_P u = 0, no inertia, no viscosity, friction 1, and sigma, k1, k2, m the rescaled sigma~, k~, m~");
  s.declare_choice ("area_constraint", "local", {"local", "global"},
                    "model = overdamped: local inextensibility div_P u = 0 with a surface pressure p (the paper's model), or only the total area, by one constant multiplier p (u_T = mu grad phi, u_N = -p H + b_N; Wang-Du, Elliott-Stinner; docs/model.md)");
  s.declare_real   ("eps",         0.02, R::greater_than(0),   "1", "phase-field interface width");
  s.declare_real   ("m",           1e-3, R::greater_than(0),   "1", "Cahn-Hilliard mobility");
  s.declare_real   ("sigma",       1.0,  R::at_least(0),       "1", "line tension; the Ginzburg-Landau energy uses s~ = 3/(2 sqrt 2) sigma (the paper's '3/2 sqrt 2' is a typo)");
  s.declare_real   ("Re",          3.0,  R::greater_than(0),   "1", "Reynolds number (viscous term (2/Re) div_C sigma(u)); unused by model = overdamped");
  s.declare_real   ("gamma",       0.0,  R::at_least(0),       "1", "friction coefficient (force -gamma u); 0 with model = overdamped, whose friction is 1");
  s.declare_real   ("k1",          0.02, R::at_least(0),       "1", "bending stiffness of the phase phi = +1");
  s.declare_real   ("k2",          0.02, R::at_least(0),       "1", "bending stiffness of the phase phi = -1");
  s.declare_real   ("H0_1",        0.0,  R::any(),             "1", "spontaneous curvature of the phase phi = +1 (H = tr B: -2 on the unit sphere)");
  s.declare_real   ("H0_2",        0.0,  R::any(),             "1", "spontaneous curvature of the phase phi = -1");
  s.declare_boolean("volume_constraint", false,
                    "on a moving surface, hold the enclosed volume at its initial value by a Lagrange multiplier, an osmotic pressure lambda with the force lambda nu (docs/model.md), as for a vesicle in water; needs an initial reduced volume v < 0.999, since a sphere cannot deform at fixed area and volume; false = the paper's model, which keeps only the area");

  s.begin_group("initial condition");
  s.declare_choice ("initial_phase", "phi0", {"phi0", "phi1", "constant"},
                    "phi0 = tanh(alpha x_1); phi1 = clip(-1 + sum of Gaussians, -1, 1) at seeded random points; or phi_constant");
  s.declare_real   ("alpha",       100.0, R::greater_than(0),  "1", "steepness of phi0 = tanh(alpha x_1)");
  s.declare_real   ("beta",        100.0, R::greater_than(0),  "1", "Gaussian sharpness of phi1: exp(-beta/2 |x - x_i|^2)");
  s.declare_integer("n_gaussians", 0,    R::at_least(0),       "", "number of Gaussians of phi1 (N + 1 in MODEL.md 5); 0 = the smallest giving phi1 > 0 on half the area (reported)");
  s.declare_integer("seed",        1,    R::at_least(0),       "", "seed of the std::mt19937_64 drawing the Gaussian centres of phi1");
  s.declare_real   ("phi_constant", 1.0, R::closed(-1, 1),     "1", "phi for initial_phase = constant and for the one-phase models (one_component, stationary_one_phase)");
  s.declare_real   ("initial_rotation", 0.0, R::any(),         "1", "angular velocity omega of an initial rigid rotation u0 = omega e_z x x (0: start at rest)");

  s.begin_group("time");
  s.declare_real   ("tau",         1e-3, R::greater_than(0),   "1", "time step");
  s.declare_real   ("t_end",       0.2,  R::at_least(0),       "1", "end time (stop_reason end_time; the default example reaches 0.2 in about 5 minutes on 2 cores); 0 = none: run to the critical time, equilibrium or t_max");
  s.declare_integer("max_steps",   0,    R::at_least(0),       "steps", "stop after this many time steps; 0 = no limit");
  s.declare_real   ("K0",          -10.0, R::less_than(0),     "1", "critical Gaussian curvature: stop at the critical time T = first t with min K < K0");
  s.declare_real   ("equilibrium_kinetic_tol",     1e-8, R::at_least(0), "1", "equilibrium when E_K is below this and the energy rate below equilibrium_energy_rate_tol; 0 = never");
  s.declare_real   ("equilibrium_energy_rate_tol", 1e-7, R::at_least(0), "1", "equilibrium when |d E_total / dt| is below this and E_K below equilibrium_kinetic_tol; 0 = never");
  s.declare_real   ("equilibrium_window", 1.0, R::at_least(0), "1", "equilibrium only when both tolerances hold in every step of the last window of this length, so that one step whose energy rate happens to be small does not stop a drifting run; 0 = the last step alone");
  s.declare_real   ("t_max",       500.0, R::greater_than(0),  "1", "time cap of a run without critical time (T = infinity is then reported)");

  s.begin_group("time step control");
  s.declare_boolean("adaptive_tau", false,
                    "adapt tau to the local error estimate of phi and u (docs/model.md \"Time step control\"); false = fixed tau");
  s.declare_real   ("tau_tolerance", 1e-3, R::greater_than(0), "1", "adaptive_tau: allowed local error per step, max norm of the change of phi and of the velocity");
  s.declare_choice ("tau_rule",    "elementary", {"elementary", "pi"}, "adaptive_tau: the step size update: elementary = tau sqrt(0.81 tau_tolerance / e); pi = a PI controller, smooth and with no growth right after a rejection (half the rejections, but T no closer) (docs/model.md \"Time step control\")");
  s.declare_real   ("tau_min",     1e-7, R::greater_than(0),   "1", "smallest time step (adaptive_tau), and the floor of the retries of failed steps");
  s.declare_real   ("tau_max",     0.1,  R::greater_than(0),   "1", "largest time step (adaptive_tau)");
  s.declare_integer("max_retries", 3,    R::at_least(0),       "", "a failed step (solver failure, NaN, folded or degenerate mesh) is retried this often, each time with half the time step");
  s.declare_real   ("min_angle_limit", 2.0, R::closed(0, 60),  "deg", "a step that leaves a mesh angle below this fails (moving surfaces)");

  s.begin_group("output");
  s.declare_integer("output_interval", 10, R::at_least(0),     "steps", "write a VTU snapshot every this many steps (and the first and last); 0 = first and last only");
  s.declare_integer("checkpoint_interval", 100, R::at_least(0), "steps", "write a checkpoint (for `vesicle run --restart`) every this many steps and at every stop; 0 = at the stop only. The last two are kept");

  s.begin_group("scheme");
  s.declare_boolean("gl_normal_force", true,
                    "include the Ginzburg-Landau normal force in b_N (MODEL.md 3.3 (b)); false = the paper's printed Problem 4");
  s.declare_boolean("conserve_momentum", true,
                    "on a moving surface, hold momentum and angular momentum at their initial values decayed by friction, as in the continuous model, by six Lagrange multipliers in the flow solve: the discrete forces have a net force and torque of discretization size that accelerate and spin the whole vesicle (docs/model.md); false = the paper's scheme");
  s.declare_choice ("shape_operator", "projected_normal", {"p2_map", "projected_normal"},
                    "B_h from the P2 map's second derivatives, or -P grad of the L2-projected P2 normal (MODEL.md 3.3)");
  s.declare_choice ("redistribution", "balance", {"balance", "incremental"},
                    "tangential node motion of the mesh equation: the new nodes in BGN balance on S^{n-1} every step (the paper's scheme), or that balance up to the tangential defect of the previous step, so that a vesicle at rest keeps its nodes (MODEL.md 3.3, docs/results/equilibrium.md)");
  s.declare_integer("quadrature_degree", 8, R::closed(1, 17),  "", "exact degree of the triangle quadrature rule (>= 8 advised, MODEL.md 3.1)");
  s.declare_integer("pre_relax_steps", 100, R::at_least(0),    "", "at most this many mesh relaxation solves (u = 0, no normal motion) before step 1; 0 = no pre-relaxation");
  s.declare_real   ("pre_relax_tol", 1e-5, R::greater_than(0), "1", "pre-relaxation stops once the largest node displacement of a solve is below this times the longest edge");

  s.begin_group("mesh adaptation");
  s.declare_boolean("adapt",       false,
                    "adapt the mesh to the fields (MODEL.md 8, docs/model.md \"Mesh adaptation\"): refine the band around the interface to adapt_interface_spacing and where the curvature needs it, coarsen back elsewhere (never below the base mesh of `level`), swap edges of thin triangles; every adapt_interval steps and whenever the interface leaves the band. Use it with redistribution = incremental (the balance jolts the nodes after every modification)");
  s.declare_integer("adapt_max_level", 6, R::closed(1, 12),   "", "adapt: finest level in the band, as an icosphere level (two bisections per level above `level`; for a torus or a mesh_file, levels above the mesh given)");
  s.declare_integer("adapt_interval", 10, R::at_least(1),     "steps", "adapt: adapt the mesh every this many steps (and whenever the interface leaves the refined band)");
  s.declare_real   ("adapt_interface_spacing", 0.5, R::greater_than(0), "eps", "adapt: target P2 node spacing h/2 in the interface band, in units of eps (h the longest vertex edge of a triangle)");
  s.declare_real   ("adapt_band_delta", 0.1, R::greater_than(0).and_less_than(1),    "1", "adapt: the interface band holds the triangles with a P2 node where |phi| < 1 - adapt_band_delta");
  s.declare_integer("adapt_buffer_layers", 2, R::at_least(0),  "", "adapt: triangle layers (sharing a vertex) added around the band, so that the interface stays inside it between adaptations");
  s.declare_real   ("adapt_curvature_bound", 1.0, R::greater_than(0), "1", "adapt: refine triangles where h |B_h| exceeds this (necks; |B_h| = sqrt(2) on the unit sphere)");
  s.declare_real   ("adapt_swap_angle", 15.0, R::closed(0, 60), "deg", "adapt: swap edges whose triangles have an angle below this, if the swap raises it; 0 = no swaps");
  s.declare_real   ("adapt_swap_bend", 10.0, R::closed(0, 180), "deg", "adapt: swap only edges whose two flat triangles' normals differ by at most this: a swap moves the P2 surface by its interpolation error, which at a neck moves min K and can fold the mesh in the next step (docs/results/adaptive_meshes.md); 180 = any");

  s.begin_group("linear solver");
  s.declare_choice ("linear_solver", "lagged_mumps_single", {"lagged_mumps_single", "lagged_mumps", "lagged_umfpack", "lagged_sparselu", "mumps", "umfpack", "sparselu"},
                    "solver of each step's linear systems: GMRES (residual in double) preconditioned by an earlier single-precision MUMPS (double-precision MUMPS, UMFPACK, SparseLU) factorization, refactorized when GMRES slows down; or a fresh direct factorization every step (docs/benchmarks.md)");
  // clang-format on

  s.add_check("torus_r < torus_R (an embedded torus)", [](const Config& c) {
    VESICLE_CHECK(c.get_real("torus_r") < c.get_real("torus_R"),
                  "torus_r must be smaller than torus_R: " << c.describe("torus_r") << ", "
                                                           << c.describe("torus_R"));
  });
  s.add_check("volume_constraint needs a moving surface", [](const Config& c) {
    const std::string& model = c.get_string("model");
    VESICLE_CHECK(!c.get_bool("volume_constraint") || model == "full" ||
                      model == "one_component" || model == "overdamped",
                  "volume_constraint needs a moving surface (model full, one_component or "
                  "overdamped): "
                      << c.describe("volume_constraint") << ", " << c.describe("model"));
  });
  s.add_check("no gamma or initial_rotation in the overdamped limit", [](const Config& c) {
    if (c.get_string("model") != "overdamped") return;
    // The limit's friction is 1 by its rescaling of time, and u is a rate, not a state. (Re
    // cannot be checked by value: a resolved config.toml repeats its default; it is unused.)
    for (const char* key : {"gamma", "initial_rotation"}) {
      VESICLE_CHECK(c.get_real(key) == 0,
                    key << " has no meaning in the overdamped limit (no inertia, no viscosity, "
                           "friction 1, u not a state; give the rescaled sigma~, k~, m~ as "
                           "sigma, k1, k2, m): "
                        << c.describe(key) << ", " << c.describe("model"));
    }
  });
  s.add_check("area_constraint = global needs the overdamped limit", [](const Config& c) {
    VESICLE_CHECK(c.get_string("area_constraint") == "local" ||
                      c.get_string("model") == "overdamped",
                  "area_constraint = \"global\" is a variant of the overdamped limit only (the "
                  "other models keep the area by their surface pressure): "
                      << c.describe("area_constraint") << ", " << c.describe("model"));
  });
  s.add_check("adapt_max_level > level", [](const Config& c) {
    VESICLE_CHECK(!c.get_bool("adapt") || c.get_int("adapt_max_level") > c.get_int("level"),
                  "adapt_max_level must exceed the base mesh's level: " << c.describe("adapt_max_level")
                      << ", " << c.describe("level"));
  });
  s.add_check("surface = file needs a mesh_file", [](const Config& c) {
    VESICLE_CHECK(c.get_string("surface") != "file" || !c.get_string("mesh_file").empty(),
                  "surface = \"file\" needs a mesh_file: " << c.describe("surface") << ", "
                                                           << c.describe("mesh_file"));
  });
  s.add_check("t_end <= t_max", [](const Config& c) {
    VESICLE_CHECK(c.get_real("t_end") <= c.get_real("t_max"),
                  "t_end must not exceed t_max: " << c.describe("t_end") << ", "
                                                  << c.describe("t_max"));
  });
  s.add_check("tau_min <= tau <= tau_max", [](const Config& c) {
    VESICLE_CHECK(c.get_real("tau_min") <= c.get_real("tau") &&
                      (!c.get_bool("adaptive_tau") || c.get_real("tau") <= c.get_real("tau_max")),
                  "the time steps must satisfy tau_min <= tau (<= tau_max when adaptive_tau): "
                      << c.describe("tau_min") << ", " << c.describe("tau") << ", "
                      << c.describe("tau_max"));
  });
  s.add_check("tau <= t_end when an end time is set", [](const Config& c) {
    VESICLE_CHECK(c.get_real("t_end") == 0 || c.get_real("tau") <= c.get_real("t_end"),
                  "the time step must not exceed the end time: " << c.describe("tau") << ", "
                                                                 << c.describe("t_end"));
  });
  return s;
}

}  // namespace

const ConfigSchema& simulation_schema() {
  static const ConfigSchema schema = make_simulation_schema();
  return schema;
}

}  // namespace vesicle
