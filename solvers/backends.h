#pragma once
/// The adapters compiled into this build (one CMake option per backend).
namespace kleg {
class SolverRegistry;
void registerBuiltinSolvers(SolverRegistry& registry);
}  // namespace kleg
