#include "a3/preconditioner.h"

namespace a3 {
namespace {

constexpr Preconditioner kAll[] = {Preconditioner::kBlockJacobi, Preconditioner::kMultigrid};

}  // namespace

std::string_view toString(Preconditioner p) {
  switch (p) {
    case Preconditioner::kBlockJacobi:
      return "block-jacobi";
    case Preconditioner::kMultigrid:
      return "multigrid";
  }
  return "?";
}

std::optional<Preconditioner> findPreconditioner(std::string_view name) {
  for (const Preconditioner p : kAll)
    if (toString(p) == name) return p;
  return std::nullopt;
}

std::string preconditionerNames() {
  std::string names;
  for (const Preconditioner p : kAll) {
    if (!names.empty()) names += ", ";
    names += toString(p);
  }
  return names;
}

}  // namespace a3
