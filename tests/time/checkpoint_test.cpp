// Checkpoint and restart at the level of the time loop: a run continued from a checkpoint file
// reproduces the uninterrupted run bitwise (the lagged factorizations are refreshed at every
// checkpoint, as a restarted process has none), the controller state included; a failed step
// leaves the last good state and a checkpoint of it.
#include "time/checkpoint.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "mesh/icosphere.hpp"
#include "run_fixtures.hpp"
#include "temporary_folder.hpp"
#include "time/run_loop.hpp"

namespace vesicle {
namespace {

class CheckpointTest : public testing::TemporaryFolderTest {
 protected:
  static SimulationSettings settings() {
    SimulationSettings s = testing::coarse_settings(0.01);
    s.linear_solver = "lagged_mumps_single";  // the default: history-dependent solves, the hard case
    return s;
  }
  static TimeStepSettings adaptive() {
    TimeStepSettings t;
    t.adaptive = true;
    t.tau = 0.01;
    t.tolerance = 1e-3;
    return t;
  }
  RunResult run(Simulation& simulation, TimeStepController& controller,
                const std::filesystem::path& dir, Index max_steps, bool fresh) {
    std::optional<SimulationOutput> output;
    if (fresh) {
      simulation.initialize();
      output.emplace(dir, 1);
      output->record(simulation);
    } else {
      output.emplace(SimulationOutput::resume(dir, 1, simulation));
    }
    CheckpointWriter checkpoints(dir, "config = 'test'\n", 2);
    StopCriteria stop;
    stop.t_end = 1;
    stop.max_steps = max_steps;
    RunHooks hooks;
    hooks.checkpoints = &checkpoints;
    return run_simulation(simulation, *output, stop, controller, hooks);
  }
  // Runs 6 steps at once and 4 + 2 with a restart from the checkpoint file of step 4.
  void expect_bitwise_restart(const SurfaceMeshData& surface, const SimulationSettings& s,
                              const TimeStepSettings& time_step = adaptive());
};

void expect_same_state(const SimulationState& a, const SimulationState& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.t, b.t);
  EXPECT_TRUE(a.nodes == b.nodes);
  EXPECT_TRUE(a.fields.phi == b.fields.phi);
  EXPECT_TRUE(a.fields.mu == b.fields.mu);
  EXPECT_TRUE(a.fields.u == b.fields.u);
  EXPECT_TRUE(a.fields.p == b.fields.p);
  EXPECT_TRUE(a.fields.H == b.fields.H);
  EXPECT_TRUE(a.fields.Y == b.fields.Y);
  EXPECT_TRUE(a.w == b.w);
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_EQ(a.diagnostics.E_total, b.diagnostics.E_total);
  EXPECT_EQ(a.diagnostics.energy_residual, b.diagnostics.energy_residual);
  EXPECT_EQ(a.diagnostics.K_min, b.diagnostics.K_min);
  EXPECT_EQ(a.diagnostics.flow_iterations, b.diagnostics.flow_iterations);
}

void CheckpointTest::expect_bitwise_restart(const SurfaceMeshData& surface,
                                            const SimulationSettings& s,
                                            const TimeStepSettings& time_step) {
  const auto full = folder_ / "full", part = folder_ / "part";
  Simulation a(surface, s);
  TimeStepController ca(time_step);
  EXPECT_EQ(run(a, ca, full, 6, true).reason, StopReason::max_steps);

  Simulation b(surface, s);
  TimeStepController cb(time_step);
  run(b, cb, part, 4, true);
  ASSERT_EQ(list_checkpoints(part).size(), 2u);  // steps 4 and 2: the last two kept
  const Checkpoint c = read_checkpoint(list_checkpoints(part).front());
  EXPECT_EQ(c.state.step, 4);
  Simulation restarted(surface, s);
  if (!c.bisection_history.empty()) {
    restarted.restore_mesh(c.bisection_history, c.state.nodes, "checkpoint of step 4");
  }
  check_checkpoint_mesh(c, restarted.surface().mesh(), part);
  restarted.restore(c.state);
  TimeStepController cr(time_step);
  cr.restore(c.controller);
  run(restarted, cr, part, 6, false);

  expect_same_state(a.state(), restarted.state());
  EXPECT_EQ(ca.tau(), cr.tau());
  if (time_step.adaptive) {
    EXPECT_NE(a.diagnostics().tau, 0.01);  // the controller did change tau on the way
  }
  // The diagnostics files agree except for the wall-time columns (named *_s).
  const auto strip_times = [](const std::string& csv) {
    std::string out, line;
    std::istringstream in(csv);
    std::vector<bool> wall_time;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::string cell;
      std::istringstream l(line);
      while (std::getline(l, cell, ',')) cells.push_back(cell);
      if (wall_time.empty()) {
        for (const std::string& name : cells) wall_time.push_back(name.ends_with("_s"));
      }
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (!wall_time[k]) out += cells[k] + ",";
      }
      out += "\n";
    }
    return out;
  };
  EXPECT_EQ(strip_times(testing::read_file(full / "diagnostics.csv")),
            strip_times(testing::read_file(part / "diagnostics.csv")));
  EXPECT_EQ(testing::read_file(full / "fields_000006.vtu"),
            testing::read_file(part / "fields_000006.vtu"));
}

TEST_F(CheckpointTest, RestartFromFileIsBitwiseTheUninterruptedRun) {
  expect_bitwise_restart(make_icosphere(2), settings());
}

// The target volume V^0 is part of the state: it comes from the checkpoint, not from S^4.
TEST_F(CheckpointTest, RestartWithTheVolumeConstraintIsBitwiseTheUninterruptedRun) {
  SimulationSettings s = settings();
  s.model.volume_constraint = true;
  const Vec3 axes = spheroid_semi_axes(0.95, SpheroidShape::oblate);
  expect_bitwise_restart(make_ellipsoid(2, axes[0], axes[1], axes[2]), s);
}

// A level-1 sphere rotating at 8 rad/s with phi0 (eps 0.1) and the band to generation 2: the mesh
// changes before steps 3 to 6 (200 -> 308 triangles); the checkpoint of step 4 holds the mesh
// of two adaptations, the restarted run makes the next two.
TEST_F(CheckpointTest, RestartAcrossMeshAdaptationsIsBitwiseTheUninterruptedRun) {
  const SimulationSettings s = testing::rotating_with_adaptation(settings(), 0.1, 8, 2, 0, 0.1);
  Simulation probe(make_icosphere(1), s);
  const Index initial = probe.initialize().triangles;
  // A fixed step: the adaptive one follows the rotation with steps of 1e-4.
  TimeStepSettings fixed;
  fixed.tau = 0.02;
  expect_bitwise_restart(make_icosphere(1), s, fixed);
  // The restart did cross adaptations: the mesh of step 6 is not the initial one.
  const Checkpoint last = read_checkpoint(list_checkpoints(folder_ / "part").front());
  EXPECT_NE(static_cast<Index>(last.triangles.size() / 3), initial);
  EXPECT_FALSE(last.bisection_history.empty());
}

// The double-precision factors of lagged_mumps restart bitwise too, across adaptations.
TEST_F(CheckpointTest, RestartWithDoublePrecisionFactorsIsBitwiseTheUninterruptedRun) {
  SimulationSettings s = testing::rotating_with_adaptation(settings(), 0.1, 8, 2, 0, 0.1);
  s.linear_solver = "lagged_mumps";
  TimeStepSettings fixed;
  fixed.tau = 0.02;
  expect_bitwise_restart(make_icosphere(1), s, fixed);
}

// The PI rule carries its previous error estimate through the checkpoint.
TEST_F(CheckpointTest, RestartWithThePiRuleIsBitwiseTheUninterruptedRun) {
  TimeStepSettings pi = adaptive();
  pi.rule = StepSizeRule::pi;
  Simulation a(make_icosphere(1), settings());
  TimeStepController ca(pi);
  run(a, ca, folder_ / "full", 6, true);
  Simulation b(make_icosphere(1), settings());
  TimeStepController cb(pi);
  run(b, cb, folder_ / "part", 4, true);
  const Checkpoint c = read_checkpoint(list_checkpoints(folder_ / "part").front());
  ASSERT_EQ(c.state.step, 4);
  EXPECT_GT(c.controller.previous_error, 0.0);
  Simulation restarted(make_icosphere(1), settings());
  restarted.restore(c.state);
  TimeStepController cr(pi);
  cr.restore(c.controller);
  run(restarted, cr, folder_ / "part", 6, false);
  expect_same_state(a.state(), restarted.state());
  EXPECT_EQ(ca.tau(), cr.tau());
}

// A run stopped between output steps writes the stop's snapshot; a restart from the stop's
// checkpoint that stops again at once (or goes on) must not list that snapshot twice.
TEST_F(CheckpointTest, RestartAtTheStopSnapshotDoesNotWriteItAgain) {
  Simulation a(make_icosphere(1), settings());
  TimeStepController ca(adaptive());
  run(a, ca, folder_, 3, true);
  const auto snapshots = [this] {
    return PvdWriter::reopen(folder_ / "fields.pvd").entries().size();
  };
  ASSERT_EQ(snapshots(), 4u);  // steps 0 to 3
  for (const Index max_steps : {3, 4}) {
    Simulation b(make_icosphere(1), settings());
    b.restore(read_checkpoint(list_checkpoints(folder_).front()).state);
    TimeStepController cb(adaptive());
    EXPECT_NO_THROW(run(b, cb, folder_, max_steps, false));
    EXPECT_EQ(snapshots(), static_cast<std::size_t>(max_steps) + 1);
  }
}

// The start of the equilibrium rule's window goes through a checkpoint, bitwise, and a
// checkpoint without one reads back without one.
TEST_F(CheckpointTest, EquilibriumWindowStartIsKept) {
  Simulation a(make_icosphere(1), settings());
  a.initialize();
  CheckpointWriter writer(folder_, "config = 'test'\n", 0, Clock::now(), 0, 2);
  const TimeStepController controller(adaptive());
  const Real since = 0.1 * 3;
  EXPECT_EQ(read_checkpoint(writer.write(a, controller, since)).equilibrium_since, since);
  a.step();
  EXPECT_FALSE(read_checkpoint(writer.write(a, controller)).equilibrium_since.has_value());
}

TEST_F(CheckpointTest, CheckpointOfAnotherMeshIsRefused) {
  Simulation a(make_icosphere(1), settings());
  TimeStepController ca(adaptive());
  run(a, ca, folder_, 2, true);
  const Checkpoint c = read_checkpoint(list_checkpoints(folder_).front());
  Simulation other(make_icosphere(2), settings());
  try {
    check_checkpoint_mesh(c, other.surface().mesh(), folder_);
    FAIL() << "a level-1 checkpoint was accepted for a level-2 mesh";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("was written on another mesh (80 triangles) than the "
                                         "configuration's (320 triangles)"),
              std::string::npos)
        << e.what();
  }
}

// A step that cannot succeed (tau far beyond what the mesh motion allows: the retries at
// smaller tau fail too) ends the run with the reason, leaves the state of the last good step
// and a checkpoint of it.
TEST_F(CheckpointTest, FailedStepKeepsTheLastGoodStateAndItsCheckpoint) {
  SimulationSettings s = settings();
  s.min_angle_limit = 60;  // every moved mesh fails the quality check
  Simulation a(make_icosphere(2), s);
  TimeStepSettings t;
  t.tau = 0.01;
  t.max_retries = 2;
  TimeStepController c(t);
  a.initialize();
  const SimulationState initial = a.state();
  SimulationOutput output(folder_, 1);
  output.record(a);
  CheckpointWriter checkpoints(folder_, "", 10);
  RunHooks hooks;
  hooks.checkpoints = &checkpoints;
  int notices = 0;
  hooks.on_notice = [&](const std::string&) { ++notices; };
  StopCriteria stop;
  stop.t_end = 1;
  const RunResult r = run_simulation(a, output, stop, c, hooks);
  EXPECT_EQ(r.reason, StopReason::failure);
  EXPECT_EQ(r.retries, 2);
  EXPECT_EQ(notices, 2);
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_DOUBLE_EQ(r.failed_t, 0.0025);
  EXPECT_NE(r.message.find("mesh quality collapsed"), std::string::npos) << r.message;
  expect_same_state(a.state(), initial);
  const Checkpoint saved = read_checkpoint(list_checkpoints(folder_).front());
  EXPECT_EQ(saved.state.step, 0);
  EXPECT_TRUE(saved.state.nodes == initial.nodes);
}

// A step that fails for good right after an adaptation (injected: the controller is given a
// negative tau after step 2, and the adaptation comes before step 3) leaves the state of step 2
// from before the adaptation, on its mesh, and its checkpoint: a restart then adapts as the run
// did, where a checkpoint of the adapted mesh would be adapted once more into another mesh.
TEST_F(CheckpointTest, AStepFailingAfterAnAdaptationLeavesTheStateBeforeIt) {
  const SimulationSettings s = testing::rotating_with_adaptation(settings(), 0.1, 8, 2, 0, 0.1);
  TimeStepSettings fixed;
  fixed.tau = 0.02;
  fixed.max_retries = 0;
  Simulation reference(make_icosphere(1), s);
  reference.initialize();
  reference.step(fixed.tau);
  reference.step(fixed.tau);
  const SimulationState step2 = reference.state();

  Simulation a(make_icosphere(1), s);
  TimeStepController c(fixed);
  a.initialize();
  SimulationOutput output(folder_, 1);
  output.record(a);
  CheckpointWriter checkpoints(folder_, "", 10);
  RunHooks hooks;
  hooks.checkpoints = &checkpoints;
  std::vector<std::string> notices;
  hooks.on_notice = [&](const std::string& n) { notices.push_back(n); };
  hooks.on_step = [&](const Simulation& sim) {
    if (sim.step_count() != 2) return;
    TimeStepControllerState broken = c.state();
    broken.tau = -1;
    c.restore(broken);
  };
  StopCriteria stop;
  stop.t_end = 1;
  const RunResult r = run_simulation(a, output, stop, c, hooks);
  ASSERT_EQ(r.reason, StopReason::failure);
  EXPECT_EQ(r.failed_step, 3);
  EXPECT_NE(r.message.find("tau must be > 0"), std::string::npos) << r.message;
  ASSERT_FALSE(notices.empty());
  EXPECT_NE(notices.front().find("after step 2: mesh adapted"), std::string::npos)
      << notices.front();
  expect_same_state(a.state(), step2);
  EXPECT_EQ(a.surface().mesh().n_triangles(), reference.surface().mesh().n_triangles());
  const Checkpoint saved = read_checkpoint(list_checkpoints(folder_).front());
  EXPECT_EQ(saved.state.step, 2);
  EXPECT_TRUE(saved.state.nodes == step2.nodes);
  EXPECT_EQ(static_cast<Index>(saved.triangles.size() / 3),
            reference.surface().mesh().n_triangles());
  EXPECT_EQ(saved.bisection_history, reference.adaptation()->bisection().history());
}

// The recorded wall time adds the time of the processes before a restart to this one's, so a
// run continued across sessions reports the time of all of them.
TEST_F(CheckpointTest, WallTimeAddsUpAcrossRestarts) {
  Simulation a(make_icosphere(1), settings());
  a.initialize();
  const Clock::time_point start = Clock::now() - std::chrono::seconds(3);
  CheckpointWriter checkpoints(folder_, "", 0, start, 100.0);
  const TimeStepController controller(TimeStepSettings{});
  const Checkpoint c = read_checkpoint(checkpoints.write(a, controller));
  EXPECT_GE(c.wall_s, 103.0);
  EXPECT_LT(c.wall_s, 103.0 + 60.0);
  EXPECT_GE(checkpoints.wall_s(), c.wall_s);
}

}  // namespace
}  // namespace vesicle
