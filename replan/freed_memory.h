#pragma once
/// A real-time loop keeps the memory it frees mapped. Each tick's solve
/// sizes its workspace anew; with the C library's default thresholds the
/// freed top of the heap, and every block past 128 kB, went back to the
/// system at the end of the solve and the next tick faulted each page in
/// again: a third of a rigid-body tick's CPU time on quadruped_mpc
/// (kleg_bench_mpc). Raised thresholds leave them to the next tick.

namespace kleg {

/// The C library's trim threshold (256 MB) and the size past which a block
/// is mapped on its own (32 MB) raised for the whole process; nothing
/// where the C library is not glibc. Idempotent.
void keepFreedMemoryMapped();

}  // namespace kleg
