// The kernels of one time step of the full model (MODEL.md 3.4) on icosphere levels 3 and 4,
// each timed alone on the systems of the first two steps of the default example (phi0,
// Re 3, k 0.02, tau 1e-3; shortcut: one pre-relaxation iteration instead of up to 100):
//   geometry/L<l>            move all P2 nodes (DiscreteSurface::move_nodes: the per-quadrature-
//                            point cache) and update the projected-normal shape operator
//   cahn_hilliard_assembly/L<l>, flow_assembly/L<l>   one assembly of each step system
//   <system>_solve/L<l>/fresh   one numeric MUMPS factorization (analysis reused) + solve
//   <system>_solve/L<l>/lagged  the configured lagged_mumps: GMRES on the step-2 system,
//                               preconditioned by the step-1 factorization, started from the
//                               step-1 solution as a run does (counter `iterations`)
//   <system>_solve/L<l>/lagged_single  the same with single-precision factors
//                               (lagged_mumps_single)
// Run with repetitions and read the medians:
//
//   step_kernels_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "common/stopwatch.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/cahn_hilliard_step.hpp"
#include "models/discrete_surface.hpp"
#include "models/initial_conditions.hpp"
#include "models/surface_fields.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle {
namespace {

constexpr Real kTau = 1e-3;

/// While recording: keeps the system of each solve and answers with a fresh MUMPS solve, so
/// that the steps advance as a run does. Afterwards: does nothing (x = 0), so that a step's
/// solve() times its assembly alone.
class RecordingSolver final : public LinearSolver {
 public:
  /// border: the constraint rows the MUMPS factorization eliminates (make_linear_solver)
  explicit RecordingSolver(int border = 0) : mumps_(make_linear_solver("mumps", border)) {}
  void analyze(const SparseMatrix& A) override { mumps_->analyze(A); }
  void factorize(const SparseMatrix& A) override {
    if (!recording) return;
    matrices.push_back(A);
    mumps_->factorize(A);
  }
  SolveStats solve(const VecX& b, VecX& x) override {
    if (!recording) {
      x = VecX::Zero(b.size());
      return {};
    }
    rhs.push_back(b);
    const SolveStats stats = mumps_->solve(b, x);
    solutions.push_back(x);
    return stats;
  }
  std::string name() const override { return "recording"; }

  bool recording = true;
  std::vector<SparseMatrix> matrices;
  std::vector<VecX> rhs, solutions;

 private:
  std::unique_ptr<LinearSolver> mumps_;
};

/// The surface, the fields and the systems of steps 1 and 2 of one level.
struct Level {
  explicit Level(int level)
      : surface(make_icosphere(level), triangle_quadrature(8), parameters.shape_operator) {
    const Real h = mesh_quality(surface.mesh(), surface.geometry().nodes()).max_edge_length;
    const MeshRelaxation relaxed = relax_mesh(surface, 1e-5 * h, 1);
    const Index n = surface.mesh().n_p2_nodes();
    auto ch_solver = std::make_unique<RecordingSolver>();
    auto flow_solver =
        std::make_unique<RecordingSolver>(SurfaceFlowStep::eliminable_constraints(parameters));
    ch = &*ch_solver;
    flow = &*flow_solver;
    cahn_hilliard =
        std::make_unique<CahnHilliardStep>(surface, parameters, std::move(ch_solver));
    flow_step = std::make_unique<SurfaceFlowStep>(surface, parameters, std::move(flow_solver));
    phi = phi0(surface.geometry().nodes(), 100.0);
    H = relaxed.H;
    u = VecX::Zero(3 * n);
    w = VecX::Zero(3 * n);
    for (int step = 0; step < 2; ++step) {
      const CahnHilliardResult c = cahn_hilliard->solve(phi, H, w, kTau);
      phi = c.phi;
      mu = c.mu;
      const FlowStepResult f = flow_step->solve({&phi, &mu, &u, &w, kTau});
      Y = f.Y;
      // The step-2 systems live on S^1; the surface stays there.
      if (step == 0) surface.move_nodes(to_points(f.Y));
      H = f.H;
      w = f.u - f.Y / kTau;
      u = f.u;
    }
    ch->recording = false;
    flow->recording = false;
  }

  ModelParameters parameters;  // the defaults are the default example's
  DiscreteSurface surface;
  std::unique_ptr<CahnHilliardStep> cahn_hilliard;
  std::unique_ptr<SurfaceFlowStep> flow_step;
  RecordingSolver* ch = nullptr;
  RecordingSolver* flow = nullptr;
  VecX phi, mu, H, u, w, Y;
};

Level& level(int l) {
  static std::map<int, std::unique_ptr<Level>> levels;
  auto it = levels.find(l);
  if (it == levels.end()) it = levels.emplace(l, std::make_unique<Level>(l)).first;
  return *it->second;
}

void geometry_update(benchmark::State& state, int l) {
  Level& s = level(l);
  Points Y = to_points(s.Y);
  for (auto _ : state) {
    const auto start = Clock::now();
    s.surface.move_nodes(Y);
    s.surface.shape_operator();  // B_h is refreshed on its first use after the move
    state.SetIterationTime(seconds_since(start));
    Y = -Y;  // back and forth between S^1 and S^2
  }
  state.counters["elements"] = static_cast<double>(s.surface.geometry().n_elements());
}

void cahn_hilliard_assembly(benchmark::State& state, int l) {
  Level& s = level(l);
  for (auto _ : state) {
    const CahnHilliardResult r = s.cahn_hilliard->solve(s.phi, s.H, s.w, kTau);
    state.SetIterationTime(r.assembly_seconds);
  }
  state.counters["elements"] = static_cast<double>(s.surface.geometry().n_elements());
}

void flow_assembly(benchmark::State& state, int l) {
  Level& s = level(l);
  for (auto _ : state) {
    const FlowStepResult r = s.flow_step->solve({&s.phi, &s.mu, &s.u, &s.w, kTau});
    state.SetIterationTime(r.assembly_seconds);
  }
  state.counters["elements"] = static_cast<double>(s.surface.geometry().n_elements());
}

/// Solves system 2 of `recorded` with the solver `name`: fresh ("mumps": a numeric
/// factorization of it) or lagged (GMRES with the factorization of system 1, initial guess the
/// solution of system 1).
void solve(benchmark::State& state, int l, bool flow, const std::string& name) {
  const bool lagged = name != "mumps";
  Level& s = level(l);
  const RecordingSolver& r = flow ? *s.flow : *s.ch;
  const SparseMatrix& A1 = r.matrices[0];
  const SparseMatrix& A2 = r.matrices[1];
  const VecX& b2 = r.rhs[1];
  const auto solver = make_linear_solver(name);
  solver->factorize(A1);  // analysis; the lagged solver's preconditioner
  SolveStats stats;
  for (auto _ : state) {
    VecX x = lagged ? r.solutions[0] : VecX();
    const auto start = Clock::now();
    solver->factorize(A2);
    stats = solver->solve(b2, x);
    state.SetIterationTime(seconds_since(start));
    if (lagged) solver->factorize(A1);  // keep the step-1 factors (no solve: no refactorization)
  }
  state.counters["unknowns"] = static_cast<double>(A2.rows());
  state.counters["iterations"] = stats.iterations;
  state.counters["residual"] = stats.relative_residual;
}

void register_benchmarks() {
  for (const int l : {3, 4}) {
    const std::string L = "/L" + std::to_string(l);
    const auto add = [](const std::string& name, auto&&... args) {
      benchmark::RegisterBenchmark(name.c_str(), args...)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    };
    add("geometry" + L, geometry_update, l);
    add("cahn_hilliard_assembly" + L, cahn_hilliard_assembly, l);
    add("flow_assembly" + L, flow_assembly, l);
    for (const auto& [variant, name] :
         {std::pair<std::string, std::string>{"/fresh", "mumps"}, {"/lagged", "lagged_mumps"},
          {"/lagged_single", "lagged_mumps_single"}}) {
      add("cahn_hilliard_solve" + L + variant, solve, l, false, name);
      add("flow_solve" + L + variant, solve, l, true, name);
    }
  }
}

}  // namespace
}  // namespace vesicle

int main(int argc, char** argv) {
  vesicle::register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
