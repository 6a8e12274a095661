#pragma once
// The declaration of every configuration key (deal.II ParameterHandler spirit, STYLE.md 6):
// each key is declared once with its type, default, allowed values, unit, one-line doc and
// documentation group; anything undeclared is rejected by the reader.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/config/config_value.hpp"
#include "io/config/value_range.hpp"

namespace vesicle {

class Config;

/// One declared key.
struct KeyDeclaration {
  std::string name;                  ///< flat TOML bare key: letters, digits, '_' and '-'
  ValueType type = ValueType::real;
  ConfigValue default_value;         ///< holds the alternative of `type`
  ValueRange range;                  ///< real and integer keys only
  std::vector<std::string> choices;  ///< choice keys only: the allowed strings
  std::string unit;                  ///< "1" for dimensionless, "" where a unit makes no sense
  std::string doc;                   ///< one line
  std::string group;                 ///< documentation section ("surface", "time", ...)

  /// The allowed values in words: the range ("> 0"), the choices ("a, b, c"), "true, false"
  /// for a boolean, "any" otherwise.
  std::string allowed_values(std::string_view choice_separator = ", ") const;
  /// Why `value` (of the right type) is not allowed, as the end of a sentence starting
  /// "key 'eps' = -1 ": "is out of range: expected > 0", or for a choice
  /// "is not an allowed value (did you mean \"torus\"?): expected one of icosphere, ...".
  /// Nothing if the value is allowed.
  std::optional<std::string> violation(const ConfigValue& value) const;
};

/// A check over several keys, run once every value is resolved (Config::check_constraints).
struct ConfigCheck {
  std::string doc;                           ///< one line, listed in the reference docs
  std::function<void(const Config&)> check;  ///< throws vesicle::Error naming the keys
};

/// The declared keys, in declaration order, and the cross-key checks.
///
/// Declarations are programming input: a duplicate name, an invalid name, an empty or
/// multi-line doc, or a default outside its own range or choices throws vesicle::Error at
/// declaration.
class ConfigSchema {
 public:
  /// Keys declared from now on belong to documentation group `group` (like deal.II's
  /// enter_subsection, but the names stay flat: the group is for docs only).
  ConfigSchema& begin_group(std::string group);

  ConfigSchema& declare_real(std::string name, double default_value, ValueRange range,
                             std::string unit, std::string doc);
  ConfigSchema& declare_integer(std::string name, std::int64_t default_value, ValueRange range,
                                std::string unit, std::string doc);
  ConfigSchema& declare_boolean(std::string name, bool default_value, std::string doc);
  ConfigSchema& declare_string(std::string name, std::string default_value, std::string doc);
  ConfigSchema& declare_choice(std::string name, std::string default_value,
                               std::vector<std::string> choices, std::string doc);
  /// Adds a cross-key check (see ConfigCheck).
  ConfigSchema& add_check(std::string doc, std::function<void(const Config&)> check);

  /// The declaration of `name`, or nullptr if undeclared.
  const KeyDeclaration* find(std::string_view name) const;
  /// The declaration of `name`; throws vesicle::Error "<context>: undeclared key 'x'
  /// (did you mean 'y'?)" if there is none.
  const KeyDeclaration& key(std::string_view name, std::string_view context) const;

  const std::vector<KeyDeclaration>& keys() const { return keys_; }
  const std::vector<ConfigCheck>& checks() const { return checks_; }
  /// The declared names, in declaration order.
  std::vector<std::string> names() const;
  /// The groups, in order of first appearance.
  std::vector<std::string> groups() const;

 private:
  ConfigSchema& declare(KeyDeclaration declaration);

  std::string group_ = "general";
  std::vector<KeyDeclaration> keys_;
  std::vector<ConfigCheck> checks_;
};

}  // namespace vesicle
