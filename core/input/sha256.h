#pragma once
/// SHA-256, the fingerprint of a robot's URDF: the cache of derived robots is
/// keyed by it, and solution.json records it so that a reader can tell
/// whether the file it finds is the one the plan was made for.

#include <string>

namespace kleg {

/// The SHA-256 of `bytes` as 64 lowercase hex digits (OpenSSL's).
std::string sha256Hex(const std::string& bytes);

}  // namespace kleg
