#pragma once
/// Whether this kleg simulates plans (tools/simulate, built where MuJoCo,
/// Pinocchio and ProxQP are): `kleg simulate` and `kleg mpc --plant mujoco`
/// run, or refuse in one line saying what they need.

namespace kleg::test {

#ifdef KLEG_TEST_SIMULATE
inline constexpr bool kSimulateBuilt = true;
#else
inline constexpr bool kSimulateBuilt = false;
#endif

}  // namespace kleg::test
