#pragma once
// Helpers shared by the configuration tests.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "common/error.hpp"

namespace vesicle::testing {

/// The message of the vesicle::Error thrown by `f`; fails the test if nothing (or something
/// else) is thrown.
inline std::string error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const vesicle::Error& error) {
    return error.what();
  } catch (const std::exception& other) {
    ADD_FAILURE() << "expected vesicle::Error, got another exception: " << other.what();
    return {};
  }
  ADD_FAILURE() << "expected vesicle::Error, nothing was thrown";
  return {};
}

/// tests/data/config/<name>.
inline std::string config_data(const std::string& name) {
  return std::string(VESICLE_TEST_DATA_DIR) + "/config/" + name;
}

}  // namespace vesicle::testing
