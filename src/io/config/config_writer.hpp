#pragma once
// Writing a resolved configuration back as TOML (the `config.toml` of a run's output folder).
#include <string>

#include "io/config/config.hpp"

namespace vesicle {

/// Every declared key with its resolved value, as a flat TOML document, grouped by the
/// schema's groups in declaration order. Each key is preceded by one comment line: its doc, its
/// unit (when not empty) and the origin of the value, e.g.
///
///     # interface width of the phase field [unit: 1] (from run.toml:3)
///     eps = 0.03
///
/// Reals are written in their shortest exact form, so reading the text back with
/// apply_toml_text into a Config of the same schema reproduces every value exactly.
std::string to_toml(const Config& config);

}  // namespace vesicle
