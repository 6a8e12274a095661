#pragma once
// Configuration -> the parameter structs of a run (surface, model, scheme, stopping rules).
#include "io/config/config.hpp"
#include "time/run_loop.hpp"

namespace vesicle::cli {

struct SimulationSetup {
  SurfaceMeshData surface;
  SimulationSettings settings;
  StopCriteria stop;
  TimeStepSettings time_step;
  int output_interval = 10;
  int checkpoint_interval = 100;
};

/// Builds (or reads) the surface and translates every key of simulation_schema().
SimulationSetup make_simulation_setup(const Config& config);

}  // namespace vesicle::cli
