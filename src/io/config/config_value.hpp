#pragma once
// The value of one configuration key: its declared type and the variant that holds it.
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace vesicle {

/// Declared type of a configuration key. A `choice` is a string restricted to a fixed list.
enum class ValueType { real, integer, boolean, string, choice };

/// A resolved value. Which alternative is held follows the declared type:
/// real -> double, integer -> std::int64_t, boolean -> bool, string and choice -> std::string.
using ConfigValue = std::variant<double, std::int64_t, bool, std::string>;

/// "real", "integer", "boolean", "string", "choice": the type column of the key tables.
std::string_view type_name(ValueType type);
/// "a real number", "an integer", ...: the noun of "key 'eps' expects a real number".
std::string_view type_noun(ValueType type);
/// True if `value` holds the alternative of `type` (a choice holds a string).
bool holds_type(const ConfigValue& value, ValueType type);

/// Human-readable value for messages and tables: reals in the shortest form that reads back
/// exactly ("0.02", "-1", "1e-8"), integers in decimal, booleans as true/false, strings in
/// double quotes with TOML escapes ("abc").
std::string format_value(const ConfigValue& value);
/// The same value as a TOML literal: like format_value, but a real always reads back as a
/// TOML float ("1.0" rather than "1").
std::string format_toml_value(const ConfigValue& value);
/// `text` as a TOML basic string, quotes included: backslash, double quote and control
/// characters escaped.
std::string quote_toml_string(std::string_view text);

}  // namespace vesicle
