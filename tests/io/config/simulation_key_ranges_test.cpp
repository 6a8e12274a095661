// The bad-input catalogue (docs/errors.md), value out of range: every numeric key of the
// simulation schema has its natural range pinned here, by one value just outside it (rejected
// with the one-line message naming the key and the expected range) and one at its edge
// (accepted). A numeric key added without a row here, or with its range changed, fails.
#include <gtest/gtest.h>

#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "time/simulation_keys.hpp"
#include "config_test_support.hpp"
#include "io/config/config.hpp"
#include "io/config/config_reader.hpp"

namespace vesicle {
namespace {

using testing::error_message;

struct RangeCase {
  std::string key;
  std::string rejected;  // a value just outside the natural range, as typed after --set key=
  std::string expected;  // the range as the message states it
  std::string accepted;  // a value at the edge of the range
};

// Why each range: sizes, widths, rates and step counts are positive or non-negative; stiffness,
// tension and friction are non-negative (zero switches the term off); the critical curvature K0
// is negative (a sphere has K > 0, the stop rule looks for a pinch-off, K -> -infinity); an
// angle limit lies between 0 and 60 degrees (the equilateral triangle); a reduced volume
// between 0 (off) and 1 (the sphere).
const std::vector<RangeCase>& range_cases() {
  static const std::vector<RangeCase> cases = {
      {"level", "-1", "in [0, 8]", "0"},
      {"level", "9", "in [0, 8]", "8"},
      {"radius", "0", "> 0", "1e-9"},
      {"ellipsoid_a", "0", "> 0", "1e-9"},
      {"ellipsoid_b", "-1", "> 0", "1e-9"},
      {"ellipsoid_c", "0", "> 0", "1e-9"},
      {"ellipsoid_reduced_volume", "-0.1", "in [0, 1]", "0"},
      {"ellipsoid_reduced_volume", "1.1", "in [0, 1]", "1"},
      {"torus_R", "0", "> 0", "1e-9"},
      {"torus_r", "0", "> 0", "1e-9"},
      {"torus_n_major", "2", ">= 3", "3"},
      {"torus_n_minor", "2", ">= 3", "3"},
      {"eps", "0", "> 0", "1e-9"},
      {"eps", "-0.02", "> 0", "1e-9"},
      {"m", "0", "> 0", "1e-9"},
      {"sigma", "-1", ">= 0", "0"},
      {"Re", "0", "> 0", "1e-9"},
      {"Re", "-3", "> 0", "1e-9"},
      {"gamma", "-0.1", ">= 0", "0"},
      {"k1", "-0.02", ">= 0", "0"},
      {"k2", "-0.02", ">= 0", "0"},
      {"alpha", "0", "> 0", "1e-9"},
      {"beta", "0", "> 0", "1e-9"},
      {"n_gaussians", "-1", ">= 0", "0"},
      {"seed", "-1", ">= 0", "0"},
      {"phi_constant", "1.5", "in [-1, 1]", "1"},
      {"phi_constant", "-1.5", "in [-1, 1]", "-1"},
      {"tau", "0", "> 0", "1e-9"},
      {"tau", "-0.001", "> 0", "1e-9"},
      {"t_end", "-1", ">= 0", "0"},
      {"max_steps", "-1", ">= 0", "0"},
      {"K0", "0", "< 0", "-1e-9"},
      {"K0", "10", "< 0", "-1e-9"},
      {"equilibrium_kinetic_tol", "-1e-8", ">= 0", "0"},
      {"equilibrium_energy_rate_tol", "-1e-7", ">= 0", "0"},
      {"equilibrium_window", "-1", ">= 0", "0"},
      {"t_max", "0", "> 0", "1e-9"},
      {"tau_tolerance", "0", "> 0", "1e-9"},
      {"tau_min", "0", "> 0", "1e-9"},
      {"tau_max", "0", "> 0", "1e-9"},
      {"max_retries", "-1", ">= 0", "0"},
      {"min_angle_limit", "-1", "in [0, 60]", "0"},
      {"min_angle_limit", "61", "in [0, 60]", "60"},
      {"output_interval", "-1", ">= 0", "0"},
      {"checkpoint_interval", "-1", ">= 0", "0"},
      {"quadrature_degree", "0", "in [1, 17]", "1"},
      {"quadrature_degree", "18", "in [1, 17]", "17"},
      {"pre_relax_steps", "-1", ">= 0", "0"},
      {"pre_relax_tol", "0", "> 0", "1e-9"},
      {"adapt_max_level", "0", "in [1, 12]", "1"},
      {"adapt_max_level", "13", "in [1, 12]", "12"},
      {"adapt_interval", "0", ">= 1", "1"},
      {"adapt_interface_spacing", "0", "> 0", "1e-9"},
      {"adapt_band_delta", "0", "in (0, 1)", "1e-9"},
      {"adapt_band_delta", "1", "in (0, 1)", "0.999"},
      {"adapt_buffer_layers", "-1", ">= 0", "0"},
      {"adapt_curvature_bound", "0", "> 0", "1e-9"},
      {"adapt_swap_angle", "-1", "in [0, 60]", "0"},
      {"adapt_swap_angle", "61", "in [0, 60]", "60"},
      {"adapt_swap_bend", "-1", "in [0, 180]", "0"},
      {"adapt_swap_bend", "181", "in [0, 180]", "180"},
  };
  return cases;
}

// Numeric keys that take any value: curvatures and an angular velocity have either sign.
const std::set<std::string> unbounded_keys = {"H0_1", "H0_2", "initial_rotation"};

// Test names and failure output show the assignment, not the bytes of the struct.
void PrintTo(const RangeCase& c, std::ostream* os) { *os << c.key << "=" << c.rejected; }

class SimulationKeyRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(SimulationKeyRange, RejectsAValueOutsideAndAcceptsTheEdge) {
  const RangeCase& c = GetParam();
  Config config(simulation_schema());
  const std::string assignment = c.key + "=" + c.rejected;
  EXPECT_EQ(error_message([&] { apply_override(config, assignment); }),
            "--set " + assignment + ": key '" + c.key + "' = " + c.rejected +
                " is out of range: expected " + c.expected);
  EXPECT_NO_THROW(apply_override(config, c.key + "=" + c.accepted));
}

INSTANTIATE_TEST_SUITE_P(Catalogue, SimulationKeyRange, ::testing::ValuesIn(range_cases()),
                         [](const ::testing::TestParamInfo<RangeCase>& info) {
                           return info.param.key + "_" + std::to_string(info.index);
                         });

TEST(SimulationKeyRanges, EveryNumericKeyIsCoveredOrDeclaredUnbounded) {
  std::set<std::string> covered;
  for (const RangeCase& c : range_cases()) covered.insert(c.key);
  for (const KeyDeclaration& key : simulation_schema().keys()) {
    if (key.type != ValueType::real && key.type != ValueType::integer) continue;
    if (unbounded_keys.count(key.name)) {
      EXPECT_TRUE(key.range.is_unbounded()) << key.name << " now has a range: add rows for it";
    } else {
      EXPECT_TRUE(covered.count(key.name))
          << "numeric key '" << key.name << "' (range " << key.range.describe()
          << ") has no row in range_cases(): add one, or list it in unbounded_keys";
    }
  }
}

}  // namespace
}  // namespace vesicle
