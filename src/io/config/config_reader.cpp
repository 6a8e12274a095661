#include "io/config/config_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "common/error.hpp"

namespace vesicle {

namespace {

// "string \"abc\"", "integer 3", "an array", ...: what a TOML value is, for "got ..." messages.
std::string describe_node(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "string " + quote_toml_string(*node.value<std::string>());
    case toml::node_type::integer:
      return "integer " + format_value(ConfigValue{node.as_integer()->get()});
    case toml::node_type::floating_point:
      return "real " + format_value(ConfigValue{node.as_floating_point()->get()});
    case toml::node_type::boolean: return node.as_boolean()->get() ? "boolean true" : "boolean false";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

// "a real number", or for a choice "a string (one of a, b, c)".
std::string expected_noun(const KeyDeclaration& key) {
  std::string noun(type_noun(key.type));
  if (key.type == ValueType::choice) noun += " (one of " + key.allowed_values() + ")";
  return noun;
}

// The TOML value of `key` converted to the declared type, or an error "<location>: key ...".
ConfigValue value_from_node(const KeyDeclaration& key, const toml::node& node,
                            const std::string& location) {
  const auto wrong_type = [&]() {
    VESICLE_THROW(location << ": key '" << key.name << "' expects " << expected_noun(key)
                           << ", got " << describe_node(node));
  };
  switch (key.type) {
    case ValueType::real: {
      double value = 0.0;
      if (const auto* integer = node.as_integer()) {
        value = static_cast<double>(integer->get());
      } else if (const auto* real = node.as_floating_point()) {
        value = real->get();
      } else {
        wrong_type();
      }
      VESICLE_CHECK(std::isfinite(value), location << ": key '" << key.name
                                                   << "' expects a finite real number, got "
                                                   << describe_node(node));
      return value;
    }
    case ValueType::integer:
      if (const auto* integer = node.as_integer()) return integer->get();
      break;
    case ValueType::boolean:
      if (const auto* boolean = node.as_boolean()) return boolean->get();
      break;
    case ValueType::string:
    case ValueType::choice:
      if (const auto* string = node.as_string()) return string->get();
      break;
  }
  wrong_type();
  return {};
}

std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

// Whole-text number parsing; a leading '+' is allowed (from_chars alone rejects it).
template <typename Number>
std::optional<Number> parse_number(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  Number value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || text.empty()) return std::nullopt;
  return value;
}

// The override text of `key` converted to the declared type.
ConfigValue value_from_text(const KeyDeclaration& key, std::string_view text,
                            const std::string& location) {
  const auto wrong_type = [&]() {
    VESICLE_THROW(location << ": key '" << key.name << "' expects " << expected_noun(key)
                           << ", got " << quote_toml_string(text));
  };
  switch (key.type) {
    case ValueType::real: {
      const auto value = parse_number<double>(text);
      if (!value) wrong_type();
      VESICLE_CHECK(std::isfinite(*value), location << ": key '" << key.name
                                                    << "' expects a finite real number, got "
                                                    << quote_toml_string(text));
      return *value;
    }
    case ValueType::integer: {
      const auto value = parse_number<std::int64_t>(text);
      if (!value) wrong_type();
      return *value;
    }
    case ValueType::boolean:
      if (text == "true") return true;
      if (text == "false") return false;
      wrong_type();
      break;
    case ValueType::string:
    case ValueType::choice:
      if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
          text.back() == text.front()) {
        text = text.substr(1, text.size() - 2);
      }
      return std::string(text);
  }
  return {};
}

}  // namespace

void apply_toml_text(Config& config, std::string_view text, const std::string& source) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& error) {
    VESICLE_THROW(source << ":" << error.source().begin.line << ":" << error.source().begin.column
                         << ": " << error.description());
  }

  // Apply (and report) in the order of the lines, not toml++'s sorted key order.
  struct Entry {
    const toml::key* key;
    toml::node* node;
  };
  std::vector<Entry> entries;
  for (auto&& [key, node] : table) entries.push_back({&key, &node});
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const auto& pa = a.key->source().begin;
    const auto& pb = b.key->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });

  Config updated = config;  // all or nothing: `config` changes only if every key is fine
  for (const Entry& entry : entries) {
    const std::string name(entry.key->str());
    const int line = static_cast<int>(entry.key->source().begin.line);
    const ConfigOrigin origin = ConfigOrigin::from_file(source, line);
    const std::string location = origin.location();
    VESICLE_CHECK(!entry.node->is_table(),
                  location << ": '" << name
                           << "' is a table: nested tables and dotted keys are not supported "
                              "(the configuration is a flat list of 'key = value' lines)");
    const KeyDeclaration* key = updated.schema().find(name);
    VESICLE_CHECK(key != nullptr, location << ": " << unknown_key_message(name, updated.schema()));
    updated.set(name, value_from_node(*key, *entry.node, location), origin);
  }
  config = std::move(updated);
}

std::string read_config_file(const std::filesystem::path& file) {
  std::error_code ignored;
  VESICLE_CHECK(!std::filesystem::is_directory(file, ignored),
                "cannot read configuration file '" << file.string() << "': it is a folder");
  std::ifstream stream(file, std::ios::binary);
  VESICLE_CHECK(stream.good(), "cannot read configuration file '" << file.string()
                                                                  << "': " << std::strerror(errno));
  std::ostringstream contents;
  contents << stream.rdbuf();
  VESICLE_CHECK(!stream.bad(), "cannot read configuration file '" << file.string()
                                                                  << "': " << std::strerror(errno));
  return contents.str();
}

void apply_toml_file(Config& config, const std::filesystem::path& file) {
  apply_toml_text(config, read_config_file(file), file.string());
}

void apply_override(Config& config, std::string_view assignment) {
  const ConfigOrigin origin = ConfigOrigin::from_command_line(std::string(assignment));
  const std::string location = origin.location();
  const std::size_t equals = assignment.find('=');
  const std::string_view name =
      trim(equals == std::string_view::npos ? assignment : assignment.substr(0, equals));
  VESICLE_CHECK(equals != std::string_view::npos && !name.empty(),
                location << ": expected key=value (for example --set eps=0.02)");
  const KeyDeclaration* key = config.schema().find(name);
  VESICLE_CHECK(key != nullptr, location << ": " << unknown_key_message(name, config.schema()));
  config.set(name, value_from_text(*key, trim(assignment.substr(equals + 1)), location), origin);
}

Config read_config(const ConfigSchema& schema, const std::optional<std::filesystem::path>& file,
                   const std::vector<std::string>& overrides) {
  Config config(schema);
  if (file) apply_toml_file(config, *file);
  for (const std::string& assignment : overrides) apply_override(config, assignment);
  config.check_constraints();
  return config;
}

}  // namespace vesicle
