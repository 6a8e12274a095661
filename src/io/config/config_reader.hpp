#pragma once
// Reading a configuration: a flat TOML file of `key = value` lines (toml++) and command-line
// overrides `key=value`, each value checked against the key's declaration.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/config/config.hpp"

namespace vesicle {

/// Sets the keys of the TOML document `text` in `config`; `source` names the document in
/// messages and origins (the file path). Keys are applied in the order of their lines and the
/// first problem throws vesicle::Error:
///  - a TOML syntax error (including a key given twice): "<source>:<line>:<column>: <toml++'s
///    description>";
///  - an undeclared key: "<source>:<line>: unknown key 'epss' (did you mean 'eps'?)";
///  - a table (`[section]`, dotted keys) or an array: "<source>:<line>: ... not supported";
///  - a wrong type: "<source>:<line>: key 'eps' expects a real number, got string \"abc\""
///    (an integer is accepted for a real, a real is not accepted for an integer; reals must be
///    finite);
///  - a value outside the range or choices: "<source>:<line>: key 'eps' = -1 is out of range:
///    expected > 0".
/// On an error `config` is left unchanged. Cross-key checks are not run here (see read_config).
void apply_toml_text(Config& config, std::string_view text, const std::string& source);

/// The contents of the configuration file `file`. Throws vesicle::Error "cannot read
/// configuration file '<file>': <reason>" if it cannot be read.
std::string read_config_file(const std::filesystem::path& file);

/// apply_toml_text on read_config_file(file); messages name `file` as given.
void apply_toml_file(Config& config, const std::filesystem::path& file);

/// Applies one command-line override "key=value" (spaces around key and value are ignored).
/// The value is read by the key's type: a real or integer in C++/TOML decimal notation
/// (an integer is accepted for a real), a boolean as true or false, a string or choice with or
/// without surrounding quotes ("..." or '...', taken verbatim inside). Messages start with
/// "--set <assignment>: " and are otherwise those of apply_toml_text; on an error `config` is
/// left unchanged.
void apply_override(Config& config, std::string_view assignment);

/// The whole resolution of a run's configuration: the schema's defaults, then `file` if given,
/// then the `overrides` in order (a later one wins), then the cross-key checks.
Config read_config(const ConfigSchema& schema, const std::optional<std::filesystem::path>& file,
                   const std::vector<std::string>& overrides);

}  // namespace vesicle
