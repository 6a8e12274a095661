// TEMPORARY exploration driver (removed before hand-off).
#include <cstdio>
#include <cstdlib>
#include <string>
#include "mesh/icosphere.hpp"
#include "mesh/ellipsoid.hpp"
#include "time/simulation.hpp"
#include "models/material_functions.hpp"
using namespace vesicle;
double gl_work(const Simulation& sim) {
  const auto& g = sim.geometry(); const auto& f = sim.fields(); const auto& par = sim.settings().model;
  const Index n = g.mesh().n_p2_nodes(); double W = 0;
  for (Index t = 0; t < g.n_elements(); ++t) { auto dofs = g.mesh().p2_nodes(t);
    for (Index q = 0; q < g.n_quadrature_points(); ++q) { const auto& G = g.at(t, q); const auto& N = g.tables().p2_values[q];
      double phi = 0, H = 0; Vec3 gp = Vec3::Zero(), u = Vec3::Zero();
      for (int a = 0; a < 6; ++a) { phi += N[a] * f.phi[dofs[a]]; H += N[a] * f.H[dofs[a]]; gp += f.phi[dofs[a]] * G.grad_p2.col(a); u += N[a] * node_vector(f.u, n, dofs[a]); }
      const Mat3& B = sim.shape_operator().at(t, q);
      double gg = 0.5 * par.eps * gp.squaredNorm() + double_well(phi) / par.eps;
      W += G.JxW * par.s_tilde() * (gg * H - par.eps * gp.dot(B * gp)) * u.dot(G.nu); } }
  return W; }
using namespace vesicle;
int main(int argc, char** argv) {
  auto arg = [&](int i, double d) { return argc > i ? std::atof(argv[i]) : d; };
  int level = (int)arg(1, 2);
  double tau = arg(2, 0.01);
  int steps = (int)arg(3, 20);
  double eps = arg(4, 0.2);
  int gl = (int)arg(5, 1);
  double k = arg(6, 0.1);
  double m = arg(7, 0.01);
  int init = (int)arg(8, 0);  // 0 phi0 smooth, 1 phi1
  double Re = arg(9, 1);
  SimulationSettings s;
  s.model.eps = eps; s.model.m = m; s.model.Re = Re; s.model.k = {k, k};
  s.model.gl_normal_force = gl;
  s.tau = tau;
  if (init == 0) { s.initial_phase = InitialPhase::phi0; s.alpha = 1.0 / (std::sqrt(2.0) * eps); }
  else { s.initial_phase = InitialPhase::phi1; s.beta = arg(10, 20); s.n_gaussians = (int)arg(11, 0);}
  double ea = arg(12, 1), eb = arg(13, 1), ec = arg(14, 1);
  SurfaceMeshData surf = ea == 1 && eb == 1 && ec == 1 ? make_icosphere(level) : make_ellipsoid(level, ea, eb, ec);
  surf.nodes.col(0).array() += arg(15, 0);
  Simulation sim(std::move(surf), s);
  auto d0 = sim.initialize();
  std::printf("relax %d, N %d, E0 %.6e area %.6f\n", sim.relaxation_iterations(), sim.n_gaussians(), d0.E_total, d0.area);
  std::printf("step t E_K E_GL E_H E D r r/D area phi_int unorm minang trBmH glwork\n");
  for (int i = 0; i < steps; ++i) {
    auto d = sim.step();
    std::printf("%3d %.4f %.3e %.6e %.6e %.8e %.3e %+.3e %+.3f %.8f %+.3e %.3e %.2f %.3e %+.3e\n", (int)d.step, d.t, d.E_K, d.E_GL, d.E_H, d.E_total,
                d.dissipation, d.energy_residual, d.energy_residual / d.dissipation, d.area, d.phi_integral, d.u_normal_l2, d.min_angle, d.trB_minus_H_l2, gl_work(sim));
  }
}
