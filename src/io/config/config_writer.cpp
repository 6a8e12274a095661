#include "io/config/config_writer.hpp"

namespace vesicle {

namespace {

// A TOML comment holds no control characters other than tab.
std::string comment_text(std::string text) {
  for (char& c : text) {
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f) c = ' ';
  }
  return text;
}

}  // namespace

std::string to_toml(const Config& config) {
  const ConfigSchema& schema = config.schema();
  std::string text =
      "# Resolved configuration: every declared key with the value used and where it came from.\n"
      "# Reading this file back reproduces the configuration.\n";
  for (const std::string& group : schema.groups()) {
    text += "\n# ---- " + comment_text(group) + " ----\n";
    for (const KeyDeclaration& key : schema.keys()) {
      if (key.group != group) continue;
      std::string comment = key.doc;
      if (!key.unit.empty()) comment += " [unit: " + key.unit + "]";
      const ConfigOrigin& origin = config.origin(key.name);
      comment += origin.kind == ConfigOrigin::Kind::default_value
                     ? std::string(" (default)")
                     : " (from " + origin.location() + ")";
      text += "# " + comment_text(comment) + "\n";
      text += key.name + " = " + format_toml_value(config.value(key.name)) + "\n";
    }
  }
  return text;
}

}  // namespace vesicle
