// libFuzzer target for read_off (src/io/off_reader.hpp) on arbitrary bytes. Rejecting bad input
// with vesicle::Error is the expected outcome; any other exception, a sanitizer report, a crash,
// a hang or a huge allocation is a bug in the reader.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "fuzz_checks.hpp"
#include "io/off_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream stream(std::string(reinterpret_cast<const char*>(data), size));
  try {
    vesicle::fuzz::check_loaded_mesh(vesicle::read_off(stream, "fuzz.off"));
  } catch (const vesicle::Error&) {
  }
  return 0;
}
