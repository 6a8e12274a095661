#pragma once
// Two check levels (STYLE.md 5):
//  - VESICLE_CHECK(cond, msg): always on; throws vesicle::Error with a streamed message that
//    names the offending input (file, line, key, element index ...).
//  - VESICLE_ASSERT(cond): debug-only internal invariant.
#include <cassert>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vesicle {

/// The one exception type for bad input and failed numerics. what() is a single line.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace vesicle

#define VESICLE_CHECK(condition, message)                 \
  do {                                                    \
    if (!(condition)) {                                   \
      std::ostringstream vesicle_check_stream_;           \
      vesicle_check_stream_ << message;                   \
      throw ::vesicle::Error(vesicle_check_stream_.str()); \
    }                                                     \
  } while (false)

#define VESICLE_THROW(message) VESICLE_CHECK(false, message)

#define VESICLE_ASSERT(condition) assert(condition)
