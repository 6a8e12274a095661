#include "io/config/config_schema.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "io/config/suggestion.hpp"

namespace vesicle {

namespace {

bool is_bare_key(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

bool is_one_line(std::string_view text) {
  return std::none_of(text.begin(), text.end(),
                      [](char c) { return static_cast<unsigned char>(c) < 0x20 && c != '\t'; });
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += separator;
    text += items[i];
  }
  return text;
}

}  // namespace

std::string KeyDeclaration::allowed_values(std::string_view choice_separator) const {
  switch (type) {
    case ValueType::real:
    case ValueType::integer: return range.describe();
    case ValueType::boolean: return "true, false";
    case ValueType::string: return "any";
    case ValueType::choice: return join(choices, choice_separator);
  }
  return "any";
}

std::optional<std::string> KeyDeclaration::violation(const ConfigValue& value) const {
  VESICLE_CHECK(holds_type(value, type), "KeyDeclaration::violation: key '"
                                             << name << "' is declared as " << type_name(type)
                                             << ", got the value " << format_value(value));
  if (type == ValueType::real || type == ValueType::integer) {
    const double number = type == ValueType::real
                              ? std::get<double>(value)
                              : static_cast<double>(std::get<std::int64_t>(value));
    if (!range.contains(number)) return "is out of range: expected " + range.describe();
  }
  if (type == ValueType::choice) {
    const std::string& text = std::get<std::string>(value);
    if (std::find(choices.begin(), choices.end(), text) == choices.end()) {
      return "is not an allowed value" + did_you_mean(text, choices, '"') +
             ": expected one of " + join(choices, ", ");
    }
  }
  return std::nullopt;
}

ConfigSchema& ConfigSchema::begin_group(std::string group) {
  VESICLE_CHECK(!group.empty() && is_one_line(group),
                "ConfigSchema::begin_group: the group name must be one non-empty line");
  group_ = std::move(group);
  return *this;
}

ConfigSchema& ConfigSchema::declare(KeyDeclaration declaration) {
  const std::string& name = declaration.name;
  VESICLE_CHECK(is_bare_key(name), "ConfigSchema: invalid key name '"
                                       << name << "' (use letters, digits, '_' and '-')");
  VESICLE_CHECK(find(name) == nullptr, "ConfigSchema: key '" << name << "' declared twice");
  VESICLE_CHECK(!declaration.doc.empty() && is_one_line(declaration.doc),
                "ConfigSchema: the doc of key '" << name << "' must be one non-empty line");
  VESICLE_CHECK(is_one_line(declaration.unit),
                "ConfigSchema: the unit of key '" << name << "' must be one line");
  if (declaration.type == ValueType::choice) {
    VESICLE_CHECK(!declaration.choices.empty(),
                  "ConfigSchema: choice key '" << name << "' needs at least one choice");
    for (std::size_t i = 0; i < declaration.choices.size(); ++i) {
      VESICLE_CHECK(!declaration.choices[i].empty() && is_one_line(declaration.choices[i]),
                    "ConfigSchema: choice key '" << name << "' has an empty or multi-line choice");
      VESICLE_CHECK(std::count(declaration.choices.begin(), declaration.choices.end(),
                               declaration.choices[i]) == 1,
                    "ConfigSchema: choice key '" << name << "' lists '" << declaration.choices[i]
                                                 << "' twice");
    }
  }
  if (const auto problem = declaration.violation(declaration.default_value)) {
    VESICLE_THROW("ConfigSchema: the default of key '"
                  << name << "' = " << format_value(declaration.default_value) << " "
                  << *problem);
  }
  declaration.group = group_;
  keys_.push_back(std::move(declaration));
  return *this;
}

ConfigSchema& ConfigSchema::declare_real(std::string name, double default_value,
                                         ValueRange range, std::string unit, std::string doc) {
  VESICLE_CHECK(std::isfinite(default_value),
                "ConfigSchema: the default of key '" << name << "' must be finite");
  return declare({std::move(name), ValueType::real, default_value, range, {}, std::move(unit),
                  std::move(doc), {}});
}

ConfigSchema& ConfigSchema::declare_integer(std::string name, std::int64_t default_value,
                                            ValueRange range, std::string unit,
                                            std::string doc) {
  return declare({std::move(name), ValueType::integer, default_value, range, {}, std::move(unit),
                  std::move(doc), {}});
}

ConfigSchema& ConfigSchema::declare_boolean(std::string name, bool default_value,
                                            std::string doc) {
  return declare(
      {std::move(name), ValueType::boolean, default_value, {}, {}, "", std::move(doc), {}});
}

ConfigSchema& ConfigSchema::declare_string(std::string name, std::string default_value,
                                           std::string doc) {
  return declare({std::move(name), ValueType::string, std::move(default_value), {}, {}, "",
                  std::move(doc), {}});
}

ConfigSchema& ConfigSchema::declare_choice(std::string name, std::string default_value,
                                           std::vector<std::string> choices, std::string doc) {
  return declare({std::move(name), ValueType::choice, std::move(default_value), {},
                  std::move(choices), "", std::move(doc), {}});
}

ConfigSchema& ConfigSchema::add_check(std::string doc, std::function<void(const Config&)> check) {
  VESICLE_CHECK(!doc.empty() && is_one_line(doc),
                "ConfigSchema::add_check: the doc must be one non-empty line");
  VESICLE_CHECK(check != nullptr, "ConfigSchema::add_check: empty check '" << doc << "'");
  checks_.push_back({std::move(doc), std::move(check)});
  return *this;
}

const KeyDeclaration* ConfigSchema::find(std::string_view name) const {
  const auto it = std::find_if(keys_.begin(), keys_.end(),
                               [&](const KeyDeclaration& k) { return k.name == name; });
  return it == keys_.end() ? nullptr : &*it;
}

const KeyDeclaration& ConfigSchema::key(std::string_view name, std::string_view context) const {
  const KeyDeclaration* declaration = find(name);
  VESICLE_CHECK(declaration != nullptr,
                context << ": undeclared key '" << name << "'" << did_you_mean(name, names()));
  return *declaration;
}

std::vector<std::string> ConfigSchema::names() const {
  std::vector<std::string> result;
  result.reserve(keys_.size());
  for (const KeyDeclaration& k : keys_) result.push_back(k.name);
  return result;
}

std::vector<std::string> ConfigSchema::groups() const {
  std::vector<std::string> result;
  for (const KeyDeclaration& k : keys_) {
    if (std::find(result.begin(), result.end(), k.group) == result.end()) {
      result.push_back(k.group);
    }
  }
  return result;
}

}  // namespace vesicle
