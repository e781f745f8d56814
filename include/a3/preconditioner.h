#pragma once
// Implicit Euler's preconditioner for conjugate gradients, by name: what a scene file's
// "preconditioner" and the command line's --preconditioner choose.

#include <optional>
#include <string>
#include <string_view>

namespace a3 {

/// kBlockJacobi: the inverses of the matrix's diagonal 3×3 blocks, cheap per iteration, the
/// default. kMultigrid: one V-cycle of aggregation multigrid (linalg/aggregation_multigrid.h), a
/// few products with the matrix per iteration but far fewer iterations on a stiff or fine cloth.
enum class Preconditioner { kBlockJacobi, kMultigrid };

/// "block-jacobi", "multigrid".
std::string_view toString(Preconditioner p);
/// The preconditioner of that name, or nothing.
std::optional<Preconditioner> findPreconditioner(std::string_view name);
/// "block-jacobi, multigrid": for help texts and error messages.
std::string preconditionerNames();

}  // namespace a3
