#include "fe/block_layout.hpp"

#include "common/error.hpp"

namespace vesicle {

BlockLayout::BlockLayout(std::vector<FieldBlock> fields) : fields_(std::move(fields)) {
  offsets_.push_back(0);
  element_offsets_.push_back(0);
  for (const FieldBlock& f : fields_) {
    VESICLE_CHECK(f.space != nullptr, "field '" << f.name << "' has no space");
    VESICLE_CHECK(f.components >= 1, "field '" << f.name << "' needs at least one component");
    offsets_.push_back(offsets_.back() + f.components * f.space->n_dofs());
    element_offsets_.push_back(element_offsets_.back() +
                               f.components * f.space->dofs_per_element());
  }
}

Index BlockLayout::field_index(const std::string& name) const {
  for (Index f = 0; f < n_fields(); ++f) {
    if (fields_[f].name == name) return f;
  }
  VESICLE_THROW("block layout has no field '" << name << "'");
}

}  // namespace vesicle
