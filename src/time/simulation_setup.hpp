#pragma once
// Configuration -> the parameter structs of a run (surface, model, scheme, stopping rules).
#include <optional>

#include "io/config/config.hpp"
#include "time/run_loop.hpp"

namespace vesicle {

struct SimulationSetup {
  SurfaceMeshData surface;
  SimulationSettings settings;
  StopCriteria stop;
  TimeStepSettings time_step;
  int output_interval = 10;
  int checkpoint_interval = 100;
};

/// Translates every key of simulation_schema(); the surface is `surface` if given (one made
/// by the caller, e.g. from arrays), else the one the surface keys describe (built or read).
SimulationSetup make_simulation_setup(const Config& config,
                                      std::optional<SurfaceMeshData> surface = std::nullopt);

}  // namespace vesicle
