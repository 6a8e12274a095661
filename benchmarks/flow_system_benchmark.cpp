// Direct factorization of the two step systems as a run assembles them: the coupled flow system
// (u (P2)^3, p P1, H P2, Y (P2)^3; nonsymmetric, indefinite, zero diagonal blocks) and the
// Cahn-Hilliard system (phi P2, mu P2), on icosphere levels 2 to 4, factorized by every sparse
// direct solver Debian 12 ships, with their ordering and control options:
//   UMFPACK 5.7 (SuiteSparse 5.12) through its C API (strategy, ordering, BLAS block size,
//     iterative refinement), Eigen SparseLU (COLAMD, METIS), MUMPS 5.5 sequential (orderings
//     AMD, AMF, SCOTCH, PORD, QAMD, automatic; METIS is not compiled in:
//     ICNTL(7) = 5 falls back to the automatic choice), KLU (AMD, COLAMD),
//   and the library's own LinearSolver classes by their make_linear_solver names.
// Each benchmark is one fresh analyze + factorize + solve on the same matrix and right-hand
// side; the counters give each phase in seconds, the peak memory the solver reports (MiB), the
// entries in the factors and the relative residual. Run with repetitions and read the medians:
//
//   flow_system_benchmark --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//                         --benchmark_filter='flow/L4/blocked/'
//
// Names: <system>/L<level>/<unknown order>/<solver>[:options]. "blocked" is the order a run
// uses (all DoFs of field 0 component 0, then component 1, ...); "interleaved" renumbers the
// unknowns node by node (all fields at P2 node 0, then node 1, ...), which fill-reducing
// orderings should not care about.
//
// The systems are built once per level, as Simulation::initialize() and the first step() do,
// with two shortcuts that do not change the pattern and barely change the values: relax_mesh
// does one relaxation iteration (not up to 100), and the flow step is assembled with a solver
// that does not solve (the benchmark factorizes the assembled matrix itself).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#ifdef VESICLE_BENCHMARK_HAVE_METIS
#include <iostream>  // Eigen/MetisSupport uses std::cerr without including it

#include <Eigen/MetisSupport>
#endif

#include <dmumps_c.h>
#include <klu.h>
#include <umfpack.h>

#include "common/error.hpp"
#include "linalg/direct_solver.hpp"
#include "linalg/make_linear_solver.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/cahn_hilliard_step.hpp"
#include "models/discrete_surface.hpp"
#include "models/initial_conditions.hpp"
#include "models/model_parameters.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
constexpr double kNotReported = std::numeric_limits<double>::quiet_NaN();
constexpr double kMiB = 1024.0 * 1024.0;

// ---------------------------------------------------------------------------------------------
// The systems

/// Lets a step assemble without solving: x = 0. The benchmark takes the step's matrix().
class AssembleOnlySolver final : public LinearSolver {
 public:
  void analyze(const SparseMatrix&) override {}
  void factorize(const SparseMatrix&) override {}
  SolveStats solve(const VecX& b, VecX& x) override {
    x = VecX::Zero(b.size());
    return {};
  }
  std::string name() const override { return "assemble_only"; }
};

struct StepSystem {
  SparseMatrix A;
  VecX b;
  /// P2 node (= vertex for P1 fields) of every unknown, in the blocked order.
  std::vector<Index> node;
};

std::vector<Index> node_of_unknowns(const BlockLayout& layout) {
  std::vector<Index> node(static_cast<std::size_t>(layout.size()));
  for (Index f = 0; f < layout.n_fields(); ++f) {
    const FieldBlock& field = layout.field(f);
    for (int c = 0; c < field.components; ++c) {
      for (Index d = 0; d < field.space->n_dofs(); ++d) node[layout.global(f, c, d)] = d;
    }
  }
  return node;
}

/// The same system with the unknowns renumbered node by node (stable: field and component order
/// within a node is kept).
StepSystem interleaved(const StepSystem& s) {
  const Index n = static_cast<Index>(s.A.rows());
  std::vector<Index> order(static_cast<std::size_t>(n));  // order[new] = old
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Index a, Index b) { return s.node[a] < s.node[b]; });
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, Index> P(n);  // P(old) = new
  for (Index k = 0; k < n; ++k) P.indices()[order[k]] = k;
  StepSystem r;
  r.A = s.A.twistedBy(P);
  r.A.makeCompressed();
  r.b = P * s.b;
  r.node.resize(s.node.size());
  for (Index k = 0; k < n; ++k) r.node[k] = s.node[order[k]];
  return r;
}

struct LevelSystems {
  StepSystem flow, cahn_hilliard;
};

LevelSystems build_systems(int level) {
  const auto start = Clock::now();
  const ModelParameters par;  // defaults: Re 3, k 0.02, eps 0.02, ...
  const Real tau = 1e-3;
  DiscreteSurface surface(make_icosphere(level), triangle_quadrature(8), par.shape_operator);
  const Real h = mesh_quality(surface.mesh(), surface.geometry().nodes()).max_edge_length;
  const MeshRelaxation relaxed = relax_mesh(surface, 1e-5 * h, /*max_iterations=*/1);
  const Index n = surface.mesh().n_p2_nodes();
  const VecX phi_old = phi0(surface.geometry().nodes(), 100.0);
  const VecX zero_vector = VecX::Zero(3 * n);  // u^0 = w^0 = 0

  LevelSystems systems;
  CahnHilliardStep cahn_hilliard(surface, par, make_linear_solver("umfpack"));
  const CahnHilliardResult ch = cahn_hilliard.solve(phi_old, relaxed.H, zero_vector, tau);
  systems.cahn_hilliard = {cahn_hilliard.matrix(), cahn_hilliard.rhs(),
                           node_of_unknowns(cahn_hilliard.layout())};

  SurfaceFlowStep flow(surface, par, std::make_unique<AssembleOnlySolver>());
  flow.solve({&ch.phi, &ch.mu, &zero_vector, &zero_vector, tau});
  systems.flow = {flow.matrix(), flow.rhs(), node_of_unknowns(flow.layout())};
  systems.flow.A.makeCompressed();
  systems.cahn_hilliard.A.makeCompressed();
  fprintf(stderr, "# level %d: flow %d unknowns, %ld nonzeros; Cahn-Hilliard %d unknowns, %ld "
                  "nonzeros; built in %.1f s\n",
          level, static_cast<int>(systems.flow.A.rows()),
          static_cast<long>(systems.flow.A.nonZeros()),
          static_cast<int>(systems.cahn_hilliard.A.rows()),
          static_cast<long>(systems.cahn_hilliard.A.nonZeros()), seconds_since(start));
  return systems;
}

enum class System { flow, cahn_hilliard };

const StepSystem& step_system(int level, System system, bool interleave) {
  static std::map<int, LevelSystems> blocked;
  static std::map<std::pair<int, int>, StepSystem> renumbered;
  auto it = blocked.find(level);
  if (it == blocked.end()) it = blocked.emplace(level, build_systems(level)).first;
  const StepSystem& s = system == System::flow ? it->second.flow : it->second.cahn_hilliard;
  if (!interleave) return s;
  const auto key = std::make_pair(level, static_cast<int>(system));
  auto jt = renumbered.find(key);
  if (jt == renumbered.end()) jt = renumbered.emplace(key, interleaved(s)).first;
  return jt->second;
}

// ---------------------------------------------------------------------------------------------
// The solvers, each one fresh analyze + factorize + solve

struct Phases {
  double analyze_s = 0, factorize_s = 0, solve_s = 0;
  double peak_mib = kNotReported;    ///< as the solver reports it
  double factor_nnz = kNotReported;  ///< entries in L and U
  double residual = kNotReported;    ///< ||b - A x|| / ||b||
  double ordering_used = kNotReported;
};
using Runner = std::function<Phases(const SparseMatrix&, const VecX&)>;

double relative_residual(const SparseMatrix& A, const VecX& x, const VecX& b) {
  return (b - A * x).norm() / b.norm();
}

struct UmfpackOptions {
  double strategy = UMFPACK_DEFAULT_STRATEGY;
  double ordering = UMFPACK_DEFAULT_ORDERING;
  double block_size = UMFPACK_DEFAULT_BLOCK_SIZE;
  double irstep = UMFPACK_DEFAULT_IRSTEP;
};

Phases run_umfpack(const SparseMatrix& A, const VecX& b, const UmfpackOptions& o) {
  const int n = static_cast<int>(A.rows());
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  control[UMFPACK_STRATEGY] = o.strategy;
  control[UMFPACK_ORDERING] = o.ordering;
  control[UMFPACK_BLOCK_SIZE] = o.block_size;
  control[UMFPACK_IRSTEP] = o.irstep;
  Phases p;
  void* symbolic = nullptr;
  void* numeric = nullptr;
  auto start = Clock::now();
  int status = umfpack_di_symbolic(n, n, A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(),
                                   &symbolic, control, info);
  p.analyze_s = seconds_since(start);
  VESICLE_CHECK(status == UMFPACK_OK, "umfpack_di_symbolic: status " << status);
  p.ordering_used = info[UMFPACK_ORDERING_USED] + 10 * info[UMFPACK_STRATEGY_USED];
  start = Clock::now();
  status = umfpack_di_numeric(A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), symbolic,
                              &numeric, control, info);
  p.factorize_s = seconds_since(start);
  VESICLE_CHECK(status == UMFPACK_OK, "umfpack_di_numeric: status " << status);
  p.peak_mib = info[UMFPACK_PEAK_MEMORY] * info[UMFPACK_SIZE_OF_UNIT] / kMiB;
  p.factor_nnz = info[UMFPACK_LNZ] + info[UMFPACK_UNZ] - n;
  VecX x(n);
  start = Clock::now();
  status = umfpack_di_solve(UMFPACK_A, A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(),
                            x.data(), b.data(), numeric, control, info);
  p.solve_s = seconds_since(start);
  VESICLE_CHECK(status == UMFPACK_OK, "umfpack_di_solve: status " << status);
  p.residual = relative_residual(A, x, b);
  umfpack_di_free_numeric(&numeric);
  umfpack_di_free_symbolic(&symbolic);
  return p;
}

template <class Ordering>
Phases run_sparse_lu(const SparseMatrix& A, const VecX& b) {
  Eigen::SparseLU<SparseMatrix, Ordering> lu;
  Phases p;
  auto start = Clock::now();
  lu.analyzePattern(A);
  p.analyze_s = seconds_since(start);
  start = Clock::now();
  lu.factorize(A);
  p.factorize_s = seconds_since(start);
  VESICLE_CHECK(lu.info() == Eigen::Success, "SparseLU: " << lu.lastErrorMessage());
  start = Clock::now();
  const VecX x = lu.solve(b);
  p.solve_s = seconds_since(start);
  p.residual = relative_residual(A, x, b);
  return p;
}

struct MumpsOptions {
  int ordering = 7;  ///< ICNTL(7): 0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD, 7 automatic
};

Phases run_mumps(const SparseMatrix& A, const VecX& b, const MumpsOptions& o) {
  DMUMPS_STRUC_C id{};
  id.job = -1;  // initialize
  id.par = 1;   // the host works
  id.sym = 0;   // unsymmetric
  id.comm_fortran = -987654;  // MPI_COMM_WORLD of the sequential stub
  dmumps_c(&id);
  VESICLE_CHECK(id.infog[0] >= 0, "MUMPS init: INFOG(1) = " << id.infog[0]);
  id.icntl[0] = -1;  // ICNTL(1..4): no output
  id.icntl[1] = -1;
  id.icntl[2] = -1;
  id.icntl[3] = 0;
  id.icntl[6] = o.ordering;
  const Index n = static_cast<Index>(A.rows());
  std::vector<MUMPS_INT> irn(static_cast<std::size_t>(A.nonZeros()));
  std::vector<MUMPS_INT> jcn(irn.size());
  std::vector<double> values(A.valuePtr(), A.valuePtr() + A.nonZeros());
  for (Index j = 0; j < n; ++j) {
    for (Index k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
      irn[k] = A.innerIndexPtr()[k] + 1;
      jcn[k] = j + 1;
    }
  }
  id.n = n;
  id.nnz = A.nonZeros();
  id.irn = irn.data();
  id.jcn = jcn.data();
  id.a = values.data();
  Phases p;
  auto start = Clock::now();
  id.job = 1;
  dmumps_c(&id);
  p.analyze_s = seconds_since(start);
  VESICLE_CHECK(id.infog[0] >= 0, "MUMPS analysis: INFOG(1) = " << id.infog[0]);
  p.ordering_used = id.infog[6];
  start = Clock::now();
  id.job = 2;
  dmumps_c(&id);
  p.factorize_s = seconds_since(start);
  VESICLE_CHECK(id.infog[0] >= 0, "MUMPS factorization: INFOG(1) = " << id.infog[0]
                                      << ", INFOG(2) = " << id.infog[1]);
  p.peak_mib = id.infog[17] * 1e6 / kMiB;  // INFOG(18): MB allocated during the factorization
  p.factor_nnz = id.infog[28] >= 0 ? id.infog[28] : -1e6 * id.infog[28];  // INFOG(29)
  VecX x = b;
  start = Clock::now();
  id.job = 3;
  id.rhs = x.data();
  id.nrhs = 1;
  id.lrhs = n;
  dmumps_c(&id);
  p.solve_s = seconds_since(start);
  VESICLE_CHECK(id.infog[0] >= 0, "MUMPS solve: INFOG(1) = " << id.infog[0]);
  p.residual = relative_residual(A, x, b);
  id.job = -2;
  dmumps_c(&id);
  return p;
}

Phases run_klu(const SparseMatrix& A, const VecX& b, int ordering) {
  klu_common common;
  klu_defaults(&common);
  common.ordering = ordering;  // 0 AMD, 1 COLAMD
  const int n = static_cast<int>(A.rows());
  // klu takes non-const pointers but does not write through them.
  int* Ap = const_cast<int*>(A.outerIndexPtr());
  int* Ai = const_cast<int*>(A.innerIndexPtr());
  double* Ax = const_cast<double*>(A.valuePtr());
  Phases p;
  auto start = Clock::now();
  klu_symbolic* symbolic = klu_analyze(n, Ap, Ai, &common);
  p.analyze_s = seconds_since(start);
  VESICLE_CHECK(symbolic != nullptr, "klu_analyze: status " << common.status);
  start = Clock::now();
  klu_numeric* numeric = klu_factor(Ap, Ai, Ax, symbolic, &common);
  p.factorize_s = seconds_since(start);
  VESICLE_CHECK(numeric != nullptr, "klu_factor: status " << common.status);
  p.peak_mib = static_cast<double>(common.mempeak) / kMiB;
  p.factor_nnz = numeric->lnz + numeric->unz - n;
  VecX x = b;
  start = Clock::now();
  klu_solve(symbolic, numeric, n, 1, x.data(), &common);
  p.solve_s = seconds_since(start);
  p.residual = relative_residual(A, x, b);
  klu_free_numeric(&numeric, &common);
  klu_free_symbolic(&symbolic, &common);
  return p;
}

/// One of the library's LinearSolver classes, through the interface a step uses.
Phases run_library_solver(const SparseMatrix& A, const VecX& b, const std::string& name) {
  const auto solver = make_linear_solver(name);
  Phases p;
  auto start = Clock::now();
  solver->analyze(A);
  p.analyze_s = seconds_since(start);
  start = Clock::now();
  solver->factorize(A);
  p.factorize_s = seconds_since(start);
  VecX x;
  start = Clock::now();
  p.residual = solver->solve(b, x).relative_residual;
  p.solve_s = seconds_since(start);
  return p;
}

// ---------------------------------------------------------------------------------------------
// Registration

struct SolverCase {
  std::string name;
  Runner run;
  int max_level;  ///< skip larger levels (a solver that is hopeless there)
};

std::vector<SolverCase> solver_cases() {
  using namespace std::placeholders;
  std::vector<SolverCase> cases;
  const auto umfpack = [&](const std::string& name, UmfpackOptions o) {
    cases.push_back({"umfpack:" + name, [o](const SparseMatrix& A, const VecX& b) {
                       return run_umfpack(A, b, o);
                     },
                     4});
  };
  umfpack("default", {});
  umfpack("irstep=0", {.irstep = 0});
  umfpack("strategy=unsymmetric", {.strategy = UMFPACK_STRATEGY_UNSYMMETRIC});
  umfpack("strategy=symmetric", {.strategy = UMFPACK_STRATEGY_SYMMETRIC});
  umfpack("ordering=metis", {.ordering = UMFPACK_ORDERING_METIS});
  umfpack("ordering=cholmod", {.ordering = UMFPACK_ORDERING_CHOLMOD});
  umfpack("strategy=symmetric,ordering=metis",
          {.strategy = UMFPACK_STRATEGY_SYMMETRIC, .ordering = UMFPACK_ORDERING_METIS});
  umfpack("strategy=unsymmetric,ordering=metis",
          {.strategy = UMFPACK_STRATEGY_UNSYMMETRIC, .ordering = UMFPACK_ORDERING_METIS});
  umfpack("ordering=best", {.ordering = UMFPACK_ORDERING_BEST});
  umfpack("ordering=metis,block_size=64", {.ordering = UMFPACK_ORDERING_METIS, .block_size = 64});
  umfpack("ordering=metis,block_size=16", {.ordering = UMFPACK_ORDERING_METIS, .block_size = 16});

  cases.push_back({"sparselu:colamd", run_sparse_lu<Eigen::COLAMDOrdering<Index>>, 3});
#ifdef VESICLE_BENCHMARK_HAVE_METIS
  // 570 s at level 3: partial pivoting wrecks the nested-dissection fill.
  cases.push_back({"sparselu:metis", run_sparse_lu<Eigen::MetisOrdering<Index>>, 2});
#endif

  const auto mumps = [&](const std::string& name, MumpsOptions o) {
    cases.push_back({"mumps:" + name, [o](const SparseMatrix& A, const VecX& b) {
                       return run_mumps(A, b, o);
                     },
                     4});
  };
  mumps("ordering=auto", {.ordering = 7});
  mumps("ordering=amd", {.ordering = 0});
  mumps("ordering=amf", {.ordering = 2});
  mumps("ordering=scotch", {.ordering = 3});
  mumps("ordering=pord", {.ordering = 4});
  mumps("ordering=qamd", {.ordering = 6});
  // Not measured: the block low-rank factorization (ICNTL(35) = 2): its clustering calls
  // SCOTCH's k-way partitioner, which crashes in Debian 12's libscotch 7.0.3 from level 3 on
  // (SIGSEGV in _SCOTCHthreadContextNbr, from dmumps_lr_grouping_new).

  cases.push_back({"klu:amd", std::bind(run_klu, _1, _2, 0), 3});
  cases.push_back({"klu:colamd", std::bind(run_klu, _1, _2, 1), 3});

  for (const auto& name : linear_solver_names()) {
    if (name.rfind("lagged_", 0) == 0) continue;  // same factorization as the plain solver
    cases.push_back({"vesicle:" + name, std::bind(run_library_solver, _1, _2, name),
                     name == "sparselu" ? 3 : 4});
  }
  return cases;
}

void run_case(benchmark::State& state, int level, System system, bool interleave,
              const Runner& run) {
  const StepSystem& s = step_system(level, system, interleave);
  Phases p;
  for (auto _ : state) {
    try {
      p = run(s.A, s.b);
    } catch (const Error& error) {
      state.SkipWithError(error.what());
      return;
    }
    state.SetIterationTime(p.analyze_s + p.factorize_s + p.solve_s);
  }
  state.counters["n"] = static_cast<double>(s.A.rows());
  state.counters["nnz"] = static_cast<double>(s.A.nonZeros());
  state.counters["analyze_s"] = p.analyze_s;
  state.counters["factorize_s"] = p.factorize_s;
  state.counters["solve_s"] = p.solve_s;
  state.counters["peak_MiB"] = p.peak_mib;
  state.counters["factor_nnz"] = p.factor_nnz;
  state.counters["residual"] = p.residual;
  state.counters["ordering"] = p.ordering_used;
}

void register_benchmarks() {
  const std::vector<SolverCase> cases = solver_cases();
  for (const System system : {System::flow, System::cahn_hilliard}) {
    const std::string system_name = system == System::flow ? "flow" : "cahn_hilliard";
    for (const int level : {2, 3, 4}) {
      for (const bool interleave : {false, true}) {
        for (const SolverCase& c : cases) {
          if (level > c.max_level) continue;
          const std::string name = system_name + "/L" + std::to_string(level) +
                                   (interleave ? "/interleaved/" : "/blocked/") + c.name;
          benchmark::RegisterBenchmark(name.c_str(), run_case, level, system, interleave, c.run)
              ->UseManualTime()
              ->Iterations(1)
              ->Unit(benchmark::kMillisecond);
        }
      }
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
