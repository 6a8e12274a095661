#pragma once
// A resolved configuration: the value of every declared key and where it came from.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/config/config_schema.hpp"
#include "io/config/config_value.hpp"

namespace vesicle {

/// Where a value came from: its declared default, a line of a configuration file, or a
/// `--set key=value` on the command line.
struct ConfigOrigin {
  enum class Kind { default_value, file, command_line };
  Kind kind = Kind::default_value;
  std::string file;        ///< Kind::file: the path as given by the user
  int line = 0;            ///< Kind::file: 1-based line of the key
  std::string assignment;  ///< Kind::command_line: the text after --set ("eps=0.03")

  static ConfigOrigin from_default() { return {}; }
  static ConfigOrigin from_file(std::string file, int line) {
    return {Kind::file, std::move(file), line, {}};
  }
  static ConfigOrigin from_command_line(std::string assignment) {
    return {Kind::command_line, {}, 0, std::move(assignment)};
  }

  /// "run.toml:12", "--set eps=0.03" or "default": the prefix of error messages, and the
  /// origin shown in comments and listings.
  std::string location() const;
};

/// The value of every key of a schema, starting from the defaults, plus each value's origin.
///
/// The Config owns a copy of its schema (a few dozen declarations), so it can be passed
/// around and outlive the schema it was built from.
///
/// Getters are strict: asking for an undeclared key, or with the getter of another type
/// (get_real of an integer key), is a programming error and throws vesicle::Error naming the
/// key. get_string serves both string and choice keys.
class Config {
 public:
  /// Every key at its declared default.
  explicit Config(ConfigSchema schema);

  const ConfigSchema& schema() const { return schema_; }

  double get_real(std::string_view name) const;
  std::int64_t get_int(std::string_view name) const;
  bool get_bool(std::string_view name) const;
  const std::string& get_string(std::string_view name) const;

  /// The value of `name` (any type); throws if undeclared.
  const ConfigValue& value(std::string_view name) const;
  /// Where the value of `name` came from; throws if undeclared.
  const ConfigOrigin& origin(std::string_view name) const;
  /// "t_end = 0.5 (default)", "eps = 0.03 (--set eps=0.03)": for cross-key check messages.
  std::string describe(std::string_view name) const;

  /// Sets `name` to `value` from `origin`. `value` must hold the declared type's alternative
  /// (callers convert an integer to double for a real key): otherwise a programming error.
  /// A value outside the key's range or choices throws vesicle::Error
  /// "<origin location>: key 'eps' = -1 is out of range: expected > 0". An undeclared key
  /// throws "<origin location>: unknown key 'epss' (did you mean 'eps'?)".
  void set(std::string_view name, ConfigValue value, ConfigOrigin origin);

  /// Runs the schema's cross-key checks in declaration order; the first failing one throws.
  void check_constraints() const;

 private:
  std::size_t index_of(std::string_view name, std::string_view context) const;
  std::size_t index_of_type(std::string_view name, ValueType type,
                            std::string_view getter) const;

  ConfigSchema schema_;
  std::vector<ConfigValue> values_;    // parallel to schema_.keys()
  std::vector<ConfigOrigin> origins_;  // parallel to schema_.keys()
};

/// The message of an unknown key: "unknown key 'epss' (did you mean 'eps'?)", or with the hint
/// "(run `vesicle config --list` for the declared keys)" when no name is close.
std::string unknown_key_message(std::string_view name, const ConfigSchema& schema);

}  // namespace vesicle
