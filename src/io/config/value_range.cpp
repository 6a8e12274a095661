#include "io/config/value_range.hpp"

#include "io/config/config_value.hpp"

namespace vesicle {

bool ValueRange::contains(double value) const {
  if (min && (min->inclusive ? value < min->value : value <= min->value)) return false;
  if (max && (max->inclusive ? value > max->value : value >= max->value)) return false;
  return true;
}

std::string ValueRange::describe() const {
  const auto text = [](double v) { return format_value(ConfigValue{v}); };
  if (min && max) {
    return "in " + std::string(min->inclusive ? "[" : "(") + text(min->value) + ", " +
           text(max->value) + (max->inclusive ? "]" : ")");
  }
  if (min) return (min->inclusive ? ">= " : "> ") + text(min->value);
  if (max) return (max->inclusive ? "<= " : "< ") + text(max->value);
  return "any";
}

}  // namespace vesicle
