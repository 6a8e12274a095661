// libFuzzer target for read_ply (src/io/ply_reader.hpp) on arbitrary bytes. Rejecting bad input
// with vesicle::Error is the expected outcome; any other exception, a sanitizer report, a crash,
// a hang or a huge allocation is a bug in the reader.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "fuzz_checks.hpp"
#include "io/ply_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream stream(std::string(reinterpret_cast<const char*>(data), size));
  try {
    vesicle::fuzz::check_loaded_mesh(vesicle::read_ply(stream, "fuzz.ply"));
  } catch (const vesicle::Error&) {
  }
  return 0;
}
