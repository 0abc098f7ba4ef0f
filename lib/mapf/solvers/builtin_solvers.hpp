#pragma once
namespace mapf {
/// Registers every solver shipped with mapf (idempotent). Call before makeSolver().
void registerBuiltinSolvers();
}  // namespace mapf
