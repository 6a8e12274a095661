#pragma once
// The allowed interval of a numeric configuration key: optional lower and upper bounds, each
// inclusive or exclusive.
#include <optional>
#include <string>

namespace vesicle {

/// One end of an interval.
struct Bound {
  double value = 0.0;
  bool inclusive = true;
};

/// Allowed values of a real or integer key. No bound means unbounded on that side.
/// Built with the named constructors, e.g. `ValueRange::greater_than(0)` for "> 0" or
/// `ValueRange::closed(1, 12)` for "in [1, 12]"; `ValueRange::at_least(0).and_less_than(1)`
/// for "in [0, 1)".
struct ValueRange {
  std::optional<Bound> min;
  std::optional<Bound> max;

  static ValueRange any() { return {}; }
  static ValueRange greater_than(double value) { return {Bound{value, false}, std::nullopt}; }
  static ValueRange at_least(double value) { return {Bound{value, true}, std::nullopt}; }
  static ValueRange less_than(double value) { return {std::nullopt, Bound{value, false}}; }
  static ValueRange at_most(double value) { return {std::nullopt, Bound{value, true}}; }
  static ValueRange closed(double low, double high) { return {Bound{low, true}, Bound{high, true}}; }
  ValueRange and_less_than(double value) const { return {min, Bound{value, false}}; }
  ValueRange and_at_most(double value) const { return {min, Bound{value, true}}; }

  bool is_unbounded() const { return !min && !max; }
  bool contains(double value) const;
  /// "> 0", ">= 0", "< 0", "<= 1", "in [1, 12]", "in (0, 1]"; "any" when unbounded.
  std::string describe() const;
};

}  // namespace vesicle
