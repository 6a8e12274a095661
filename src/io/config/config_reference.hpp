#pragma once
// Documentation of a schema: the table of `vesicle config --list` and the Markdown reference
// docs/configuration.md.
#include <string>

#include "io/config/config_schema.hpp"

namespace vesicle {

/// Plain-text table of every key, grouped, with aligned columns
/// name, type, default, allowed values, unit, doc; then the cross-key checks.
std::string list_keys(const ConfigSchema& schema);

/// Markdown reference of the schema: how to write a configuration (file format, overrides,
/// errors), then one table per group (key, type, default, allowed, unit, description) and the
/// list of cross-key checks. docs/configuration.md is this text for the simulation schema.
std::string markdown_reference(const ConfigSchema& schema);

}  // namespace vesicle
