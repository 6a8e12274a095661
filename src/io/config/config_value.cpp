#include "io/config/config_value.hpp"

#include <fmt/format.h>

namespace vesicle {

namespace {

// Shortest round-trip form, with the exponent written without a '+' or leading zeros
// (fmt prints 1e-08; we print 1e-8, which TOML and from_chars read alike).
std::string format_real(double value) {
  std::string text = fmt::format("{}", value);
  const std::size_t e = text.find('e');
  if (e == std::string::npos) return text;
  std::string mantissa = text.substr(0, e);
  std::string exponent = text.substr(e + 1);
  std::string sign;
  if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+')) {
    if (exponent[0] == '-') sign = "-";
    exponent.erase(0, 1);
  }
  const std::size_t first_nonzero = exponent.find_first_not_of('0');
  exponent = first_nonzero == std::string::npos ? "0" : exponent.substr(first_nonzero);
  return mantissa + "e" + sign + exponent;
}

}  // namespace

std::string_view type_name(ValueType type) {
  switch (type) {
    case ValueType::real: return "real";
    case ValueType::integer: return "integer";
    case ValueType::boolean: return "boolean";
    case ValueType::string: return "string";
    case ValueType::choice: return "choice";
  }
  return "?";
}

std::string_view type_noun(ValueType type) {
  switch (type) {
    case ValueType::real: return "a real number";
    case ValueType::integer: return "an integer";
    case ValueType::boolean: return "a boolean (true or false)";
    case ValueType::string: return "a string";
    case ValueType::choice: return "a string";
  }
  return "?";
}

bool holds_type(const ConfigValue& value, ValueType type) {
  switch (type) {
    case ValueType::real: return std::holds_alternative<double>(value);
    case ValueType::integer: return std::holds_alternative<std::int64_t>(value);
    case ValueType::boolean: return std::holds_alternative<bool>(value);
    case ValueType::string:
    case ValueType::choice: return std::holds_alternative<std::string>(value);
  }
  return false;
}

std::string quote_toml_string(std::string_view text) {
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\b': quoted += "\\b"; break;
      case '\t': quoted += "\\t"; break;
      case '\n': quoted += "\\n"; break;
      case '\f': quoted += "\\f"; break;
      case '\r': quoted += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          quoted += fmt::format("\\u{:04X}", static_cast<unsigned>(static_cast<unsigned char>(c)));
        } else {
          quoted += c;
        }
    }
  }
  return quoted + "\"";
}

std::string format_value(const ConfigValue& value) {
  if (const auto* real = std::get_if<double>(&value)) return format_real(*real);
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return fmt::format("{}", *integer);
  if (const auto* boolean = std::get_if<bool>(&value)) return *boolean ? "true" : "false";
  return quote_toml_string(std::get<std::string>(value));
}

std::string format_toml_value(const ConfigValue& value) {
  std::string text = format_value(value);
  if (std::holds_alternative<double>(value) &&
      text.find_first_of(".eEn") == std::string::npos) {  // 'n': inf, nan
    text += ".0";
  }
  return text;
}

}  // namespace vesicle
