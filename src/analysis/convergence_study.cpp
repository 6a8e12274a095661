#include "analysis/convergence_study.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "analysis/icosphere_nesting.hpp"
#include "analysis/linear_reference_norm.hpp"
#include "analysis/study_progress.hpp"
#include "common/error.hpp"
#include "common/stopwatch.hpp"
#include "fe/quadrature.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "models/initial_conditions.hpp"

namespace vesicle {

namespace {

/// The compared fields of one state: node positions (blocked), u, phi, and the total energy.
struct Snapshot {
  VecX X, u, phi;
  Real E_total = 0;
};

Snapshot snapshot(const Simulation& s) {
  return {to_blocked(s.surface().geometry().nodes()), s.fields().u, s.fields().phi,
          s.diagnostics().E_total};
}

/// Number of steps of `level`: coarse_steps * tau_ratio^(level - coarsest).
Index steps_of(const ConvergenceStudySettings& c, int level) {
  Index n = c.coarse_steps;
  for (int l = c.levels.front(); l < level; ++l) n *= c.tau_ratio;
  return n;
}

/// Where a level's run starts: step 0, or (the reference of a restarted study) a checkpoint.
struct LevelStart {
  const StudyResumePoint* resume = nullptr;
  /// Called every checkpoint_interval steps before the last (the reference of a study with
  /// checkpoints): with the errors so far and the area at t = 0.
  std::function<void(Simulation&, const LevelErrors&, Real area0)> on_checkpoint;
};

/// A run of one level. `on_step` sees the state after initialize() (step 0, not on a restart)
/// and every step.
LevelErrors run_level(const ConvergenceStudySettings& c, const SimulationSettings& base,
                      int level, const std::function<void(const Simulation&)>& on_step,
                      const LevelStart& start_at = {}) {
  const auto start = Clock::now();
  SurfaceMeshData surface = make_icosphere(level, c.radius);
  LevelErrors e;
  e.level = level;
  e.h = mesh_quality(surface.mesh, surface.nodes).max_edge_length;
  e.steps = steps_of(c, level);
  e.tau = c.t_end / static_cast<Real>(e.steps);
  e.p2_nodes = surface.mesh.n_p2_nodes();
  SimulationSettings settings = base;
  settings.tau = e.tau;
  Simulation simulation(std::move(surface), settings);
  Real area0 = 0, wall_before = 0;
  if (start_at.resume) {
    const StudyResumePoint& r = *start_at.resume;
    check_checkpoint_mesh(r.checkpoint, simulation.surface().mesh(), c.directory);
    simulation.restore(r.checkpoint.state);
    area0 = r.progress.area0;
    e.e_A = r.progress.e_A;
    e.e_div = r.progress.e_div;
    wall_before = r.checkpoint.wall_s;
  } else {
    area0 = simulation.initialize().area;
    on_step(simulation);
  }
  const Index interval = c.checkpoint_interval;
  for (Index n = simulation.step_count() + 1; n <= e.steps; ++n) {
    try {
      simulation.step();
    } catch (const Error& error) {
      VESICLE_THROW("convergence study, level " << level << ": " << error.what());
    }
    e.e_A = std::max(e.e_A, std::abs(simulation.diagnostics().area - area0));
    e.e_div = std::max(e.e_div, simulation.diagnostics().div_u_l2);
    on_step(simulation);
    if (start_at.on_checkpoint && interval > 0 && n % interval == 0 && n < e.steps) {
      e.wall_s = wall_before + seconds_since(start);
      start_at.on_checkpoint(simulation, e, area0);
    }
  }
  e.wall_s = wall_before + seconds_since(start);
  return e;
}

/// The phi1 Gaussians of the reference level (MODEL.md 5: the smallest number covering half
/// the area), so that every level starts from the same function.
int reference_n_gaussians(const ConvergenceStudySettings& c) {
  const SimulationSettings& s = c.simulation;
  if (s.initial_phase != InitialPhase::phi1 || s.n_gaussians > 0) return s.n_gaussians;
  const SurfaceMeshData surface = make_icosphere(c.reference_level, c.radius);
  const SurfaceGeometry geometry(surface.mesh, surface.nodes,
                                 triangle_quadrature(s.quadrature_degree));
  return phi1(surface.nodes, &geometry, s.beta, 0, s.seed).n_gaussians;
}

}  // namespace

void check_convergence_study_settings(const ConvergenceStudySettings& c) {
  VESICLE_CHECK(!c.levels.empty(), "convergence study: no levels to compare");
  for (std::size_t i = 1; i < c.levels.size(); ++i) {
    VESICLE_CHECK(c.levels[i] > c.levels[i - 1],
                  "convergence study: levels must increase, got " << c.levels[i - 1] << " then "
                                                                  << c.levels[i]);
  }
  VESICLE_CHECK(c.reference_level > c.levels.back(),
                "convergence study: the reference level " << c.reference_level
                                                          << " must be finer than level "
                                                          << c.levels.back());
  VESICLE_CHECK(c.t_end > 0 && c.coarse_steps >= 1 && c.tau_ratio >= 1,
                "convergence study: needs t_end > 0, coarse_steps >= 1 and tau_ratio >= 1, got "
                "t_end = " << c.t_end << ", coarse_steps = " << c.coarse_steps
                           << ", tau_ratio = " << c.tau_ratio);
  VESICLE_CHECK(c.simulation.model.surface_moves(),
                "convergence study: the compared quantities (X, area) need a moving surface");
}

ConvergenceStudyResult run_convergence_study(const ConvergenceStudySettings& c,
                                             const std::function<void(const std::string&)>& log) {
  check_convergence_study_settings(c);
  // A restart finds its checkpoint first: a folder without one fails before any level runs.
  std::optional<StudyResumePoint> resume;
  if (c.restart) {
    resume = newest_study_resume_point(c.directory, c.levels.size(),
                                       [&](const std::string& w) { log("warning: " + w); });
    VESICLE_CHECK(resume->checkpoint.config == c.config,
                  "cannot continue the study in '"
                      << c.directory.string()
                      << "': its checkpoint was written with another configuration");
  }
  ConvergenceStudyResult result;
  SimulationSettings base = c.simulation;
  base.n_gaussians = reference_n_gaussians(c);
  result.n_gaussians = base.initial_phase == InitialPhase::phi1 ? base.n_gaussians : 0;

  // The compared levels, each keeping its states at its own step times.
  std::vector<std::vector<Snapshot>> states(c.levels.size());
  for (std::size_t i = 0; i < c.levels.size(); ++i) {
    result.levels.push_back(run_level(c, base, c.levels[i], [&](const Simulation& s) {
      states[i].push_back(snapshot(s));
    }));
    const LevelErrors& e = result.levels.back();
    log(fmt::format("level {}: {} steps of tau = {:.4e}, {:.1f} s", e.level, e.steps, e.tau,
                    e.wall_s));
  }

  // The reference level: compare at every step time of a compared level.
  const SurfaceMeshData reference_surface = make_icosphere(c.reference_level, c.radius);
  const LinearReferenceNorm norm(reference_surface.mesh, reference_surface.nodes);
  const Index reference_steps = steps_of(c, c.reference_level);
  // IcosphereNesting keeps a pointer to the coarse connectivity: the meshes live here.
  std::vector<SurfaceMeshData> coarse_meshes;
  for (int level : c.levels) coarse_meshes.push_back(make_icosphere(level, c.radius));
  std::vector<IcosphereNesting> nestings;
  std::vector<Index> stride;  // reference steps per step of compared level i
  for (std::size_t i = 0; i < c.levels.size(); ++i) {
    nestings.emplace_back(coarse_meshes[i].mesh, c.levels[i], reference_surface.mesh,
                          c.reference_level);
    stride.push_back(reference_steps / result.levels[i].steps);
  }
  const auto compare = [&](const Simulation& s) {
    const Snapshot fine = snapshot(s);
    for (std::size_t i = 0; i < c.levels.size(); ++i) {
      if (s.step_count() % stride[i] != 0) continue;
      const Snapshot& coarse = states[i][s.step_count() / stride[i]];
      result.levels[i].history.push_back(
          {s.time(), norm.l2_norm(nestings[i].prolongate(coarse.X, 3) - fine.X, 3),
           norm.l2_norm(nestings[i].prolongate(coarse.u, 3) - fine.u, 3),
           norm.l2_norm(nestings[i].prolongate(coarse.phi, 1) - fine.phi, 1),
           std::abs(coarse.E_total - fine.E_total)});
    }
  };

  LevelStart reference_start;
  if (resume) {
    for (std::size_t i = 0; i < c.levels.size(); ++i) {
      result.levels[i].history = resume->progress.history[i];
    }
    reference_start.resume = &*resume;
    log(fmt::format("reference level {}: continuing at step {} of {}", c.reference_level,
                    resume->checkpoint.state.step, reference_steps));
  }
  std::optional<CheckpointWriter> checkpoints;
  if (c.checkpoint_interval > 0 && !c.directory.empty()) {
    checkpoints.emplace(c.directory, c.config, c.checkpoint_interval, Clock::now(),
                        resume ? resume->checkpoint.wall_s : 0);
    reference_start.on_checkpoint = [&](Simulation& s, const LevelErrors& e, Real area0) {
      checkpoints->write(s, TimeStepController(TimeStepSettings{}));  // the study's tau is fixed
      s.refresh_solvers();  // as a restart from here does: bitwise the same continuation
      StudyProgress progress{s.step_count(), area0, e.e_A, e.e_div, {}};
      for (const LevelErrors& level : result.levels) progress.history.push_back(level.history);
      write_study_progress(c.directory, progress);
    };
  }
  result.reference = run_level(c, base, c.reference_level, compare, reference_start);
  for (LevelErrors& e : result.levels) {
    for (const ErrorsAtTime& a : e.history) {
      e.e_X = std::max(e.e_X, a.e_X);
      e.e_u = std::max(e.e_u, a.e_u);
      e.e_phi = std::max(e.e_phi, a.e_phi);
      e.e_E = std::max(e.e_E, a.e_E);
    }
  }
  log(fmt::format("reference level {}: {} steps of tau = {:.4e}, {:.1f} s", c.reference_level,
                  result.reference.steps, result.reference.tau, result.reference.wall_s));
  return result;
}

}  // namespace vesicle
