#pragma once
/// Derived robots kept on disk, one JSON file per key in
/// $XDG_CACHE_HOME/kleg/robots (default ~/.cache/kleg/robots), so that a
/// scenario read again skips the IK over the reach grids.

#include <optional>
#include <string>

#include "kleg/core/input/sha256.h"
#include "kleg/core/scenario/urdf_robot.h"

namespace kleg {

/// The cache key: SHA-256 over the URDF's and SRDF's bytes and every key
/// that shapes the result (base, stand, legs with their frames and
/// overrides, joint_margin, reach_aspect) and μ.
std::string derivationKey(const UrdfRobot& keys, const std::string& urdf_text, const std::string& srdf_text,
                          double friction);

/// The folder the cache files live in.
std::string derivationCacheFolder();

/// The robot cached under `key`; nothing when there is no file, or it is
/// corrupt or holds another key.
std::optional<DerivedRobot> readCachedDerivation(const std::string& key);
/// Writes it under `key` atomically (a temporary file renamed); a cache that
/// cannot be written is left alone: it only saves time.
void writeCachedDerivation(const std::string& key, const DerivedRobot& robot);

}  // namespace kleg
