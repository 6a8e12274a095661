#pragma once
// The declaration of every key of a simulation configuration (MODEL.md, issue 3 point 1),
// with the paper's values as defaults.
#include "io/config/config_schema.hpp"

namespace vesicle {

/// The simulation schema, built once on first use. docs/configuration.md is
/// markdown_reference(simulation_schema()); a test checks the committed file matches.
const ConfigSchema& simulation_schema();

}  // namespace vesicle
