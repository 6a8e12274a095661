#pragma once
// The convergence study of the paper's section 4.2 (MODEL.md 5): the full model on nested
// icosphere levels with tau ~ h^3, errors against the finest level in L^inf in time of L2 on
// the linear reference surface, plus the area, inextensibility and total-energy errors.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "time/simulation.hpp"

namespace vesicle {

struct ConvergenceStudySettings {
  /// Everything but the surface and tau (those come from the levels below); n_gaussians = 0
  /// (automatic phi1) is resolved once, on the reference level, and used on every level.
  SimulationSettings simulation;
  Real radius = 1;
  std::vector<int> levels;  ///< compared icosphere levels, strictly increasing, coarsest first
  int reference_level = 0;  ///< > the last compared level
  Real t_end = 0;           ///< the fixed time interval [0, t_end]
  int coarse_steps = 1;     ///< steps of the coarsest level
  /// Each level divides tau by this: 8 gives tau ~ h^3 (the study); 1 the same tau on every
  /// level, which isolates the spatial error.
  int tau_ratio = 8;
  /// Checkpoints of the reference run, the long one: every `checkpoint_interval` reference
  /// steps into `directory`/checkpoints, with the comparisons so far (StudyProgress); 0 or an
  /// empty directory: none. `config` (TOML) is recorded in them.
  std::filesystem::path directory;
  int checkpoint_interval = 0;
  std::string config;
  /// Continue the reference from the newest valid checkpoint in `directory` (the compared
  /// levels run again); the checkpoint must record `config`.
  bool restart = false;
};

/// Errors of one level. e_X, e_u, e_phi: max over t in {0, tau_c, 2 tau_c, ..., t_end} (tau_c:
/// this level's step) of the L2 norm on the reference level's linear reference surface of the
/// difference to the reference solution, the coarse P2 field evaluated on the reference mesh
/// through the nested refinement (IcosphereNesting::prolongate, exact). e_A: max over the
/// level's steps of | |S_h(t)| - |S_h(0)| | (P2 surface area). e_div: max over the steps of
/// ||div_P u_h||_{L2(S_h)}. e_E: max over the coarse times of |E_total - E_total,ref|.
/// For the reference level itself only e_A and e_div are defined (the others are 0).
/// The compared errors at one step time of a level (their maximum over t gives LevelErrors).
struct ErrorsAtTime {
  Real t = 0;
  Real e_X = 0, e_u = 0, e_phi = 0, e_E = 0;
};

struct LevelErrors {
  int level = 0;
  Real h = 0;  ///< longest edge of the level's vertex triangulation
  Real tau = 0;
  Index steps = 0;
  Index p2_nodes = 0;
  Real e_X = 0, e_u = 0, e_phi = 0, e_A = 0, e_div = 0, e_E = 0;
  Real wall_s = 0;  ///< wall time of this level's run (initialization and all steps)
  std::vector<ErrorsAtTime> history;  ///< per step time t = 0, tau, ..., t_end (compared levels)
};

struct ConvergenceStudyResult {
  std::vector<LevelErrors> levels;  ///< the compared levels, coarsest first
  LevelErrors reference;            ///< e_A, e_div of the reference level
  int n_gaussians = 0;              ///< phi1 Gaussians used on every level (0 unless phi1)
};

/// Throws vesicle::Error naming the inconsistent settings (levels not increasing, a reference
/// not finer, t_end, coarse_steps or tau_ratio out of range, a fixed surface).
void check_convergence_study_settings(const ConvergenceStudySettings& settings);

/// Runs every compared level (their states at their own step times are kept), then the
/// reference level, comparing at each reference step that is a step time of a compared level.
/// `log` receives one line per finished level run (and warnings). Throws vesicle::Error for
/// inconsistent settings, a failing step (naming the level) or a restart without a valid
/// checkpoint.
ConvergenceStudyResult run_convergence_study(const ConvergenceStudySettings& settings,
                                             const std::function<void(const std::string&)>& log);

}  // namespace vesicle
