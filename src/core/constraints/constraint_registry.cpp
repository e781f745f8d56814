#include <stdexcept>

#include "constraints/circle_constraint.h"
#include "constraints/constraint_type.h"
#include "constraints/line_constraint.h"
#include "constraints/plane_constraint.h"
#include "constraints/rod_constraint.h"

namespace a3 {

const std::vector<const ConstraintType*>& constraintTypes() {
  static const std::vector<const ConstraintType*> table = {
      &rodConstraintType(),
      &circleConstraintType(),
      &planeConstraintType(),
      &lineConstraintType(),
  };
  return table;
}

const ConstraintType* findConstraintType(std::string_view name) {
  for (const ConstraintType* t : constraintTypes())
    if (t->name == name) return t;
  return nullptr;
}

const ConstraintType& constraintTypeOf(const std::type_info& params) {
  for (const ConstraintType* t : constraintTypes())
    if (t->params == params) return *t;
  throw std::logic_error(std::string("no constraint type has parameters of type ") + params.name());
}

std::string constraintTypeNames() {
  std::string out;
  const auto& all = constraintTypes();
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (k > 0) out += k + 1 == all.size() ? " or " : ", ";
    out += all[k]->name;
  }
  return out;
}

}  // namespace a3
