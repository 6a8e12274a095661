#include "io/config/config.hpp"

#include "common/error.hpp"
#include "io/config/suggestion.hpp"

namespace vesicle {

std::string ConfigOrigin::location() const {
  switch (kind) {
    case Kind::default_value: return "default";
    case Kind::file: return file + ":" + std::to_string(line);
    case Kind::command_line: return "--set " + assignment;
  }
  return "?";
}

std::string unknown_key_message(std::string_view name, const ConfigSchema& schema) {
  std::string suggestion = did_you_mean(name, schema.names());
  if (suggestion.empty()) suggestion = " (run `vesicle config --list` for the declared keys)";
  return "unknown key '" + std::string(name) + "'" + suggestion;
}

Config::Config(ConfigSchema schema) : schema_(std::move(schema)) {
  values_.reserve(schema_.keys().size());
  for (const KeyDeclaration& key : schema_.keys()) values_.push_back(key.default_value);
  origins_.assign(schema_.keys().size(), ConfigOrigin::from_default());
}

std::size_t Config::index_of(std::string_view name, std::string_view context) const {
  const KeyDeclaration& key = schema_.key(name, context);
  return static_cast<std::size_t>(&key - schema_.keys().data());
}

std::size_t Config::index_of_type(std::string_view name, ValueType type,
                                  std::string_view getter) const {
  const std::size_t i = index_of(name, getter);
  const ValueType declared = schema_.keys()[i].type;
  const bool string_like = type == ValueType::string && declared == ValueType::choice;
  VESICLE_CHECK(declared == type || string_like,
                getter << ": key '" << name << "' is declared as " << type_name(declared)
                       << ", not " << type_name(type));
  return i;
}

double Config::get_real(std::string_view name) const {
  return std::get<double>(values_[index_of_type(name, ValueType::real, "Config::get_real")]);
}

std::int64_t Config::get_int(std::string_view name) const {
  return std::get<std::int64_t>(
      values_[index_of_type(name, ValueType::integer, "Config::get_int")]);
}

bool Config::get_bool(std::string_view name) const {
  return std::get<bool>(values_[index_of_type(name, ValueType::boolean, "Config::get_bool")]);
}

const std::string& Config::get_string(std::string_view name) const {
  return std::get<std::string>(
      values_[index_of_type(name, ValueType::string, "Config::get_string")]);
}

const ConfigValue& Config::value(std::string_view name) const {
  return values_[index_of(name, "Config::value")];
}

const ConfigOrigin& Config::origin(std::string_view name) const {
  return origins_[index_of(name, "Config::origin")];
}

std::string Config::describe(std::string_view name) const {
  const std::size_t i = index_of(name, "Config::describe");
  return std::string(name) + " = " + format_value(values_[i]) + " (" + origins_[i].location() +
         ")";
}

void Config::set(std::string_view name, ConfigValue value, ConfigOrigin origin) {
  const KeyDeclaration* key = schema_.find(name);
  VESICLE_CHECK(key != nullptr, origin.location() << ": " << unknown_key_message(name, schema_));
  VESICLE_CHECK(holds_type(value, key->type),
                "Config::set: key '" << name << "' is declared as " << type_name(key->type)
                                     << ", got the value " << format_value(value));
  if (const auto problem = key->violation(value)) {
    VESICLE_THROW(origin.location() << ": key '" << name << "' = " << format_value(value) << " "
                                    << *problem);
  }
  const auto i = static_cast<std::size_t>(key - schema_.keys().data());
  values_[i] = std::move(value);
  origins_[i] = std::move(origin);
}

void Config::check_constraints() const {
  for (const ConfigCheck& check : schema_.checks()) check.check(*this);
}

}  // namespace vesicle
