// libFuzzer target for the configuration reader (src/io/config/config_reader.hpp) against the
// real simulation schema: the input is read as a TOML file (apply_toml_text, then the cross-key
// checks) and each of its lines as a `--set` override (apply_override). Rejecting bad input with
// vesicle::Error is the expected outcome; any other exception, a sanitizer report, a crash or a
// hang is a bug. An accepted file must also survive the round trip to_toml documents: written
// back and read again, every value is the same.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "time/simulation_keys.hpp"
#include "common/error.hpp"
#include "fuzz_checks.hpp"
#include "io/config/config.hpp"
#include "io/config/config_reader.hpp"
#include "io/config/config_writer.hpp"

namespace {

void check_round_trip(const vesicle::Config& config) {
  vesicle::Config reread(config.schema());
  try {
    vesicle::apply_toml_text(reread, vesicle::to_toml(config), "round-trip.toml");
  } catch (const vesicle::Error& e) {
    vesicle::fuzz::fail(e.what());
  }
  for (const vesicle::KeyDeclaration& key : config.schema().keys()) {
    if (reread.value(key.name) != config.value(key.name)) {
      vesicle::fuzz::fail("a value changed in the to_toml round trip");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const vesicle::ConfigSchema& schema = vesicle::simulation_schema();
  try {
    vesicle::Config config(schema);
    vesicle::apply_toml_text(config, text, "fuzz.toml");
    check_round_trip(config);
    config.check_constraints();
  } catch (const vesicle::Error&) {
  }
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    try {
      vesicle::Config config(schema);
      vesicle::apply_override(config, text.substr(begin, end - begin));
    } catch (const vesicle::Error&) {
    }
    begin = end + 1;
  }
  return 0;
}
