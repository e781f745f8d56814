#include "a3/spring_kind.h"

namespace a3 {

std::string_view toString(SpringKind kind) {
  switch (kind) {
    case SpringKind::kStructural:
      return "structural";
    case SpringKind::kShear:
      return "shear";
    case SpringKind::kFlex:
      return "flex";
    case SpringKind::kOther:
      break;
  }
  return "other";
}

}  // namespace a3
