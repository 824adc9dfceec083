#include "kleg/tools/robot/derivation_cache.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace kleg {
namespace {

using nlohmann::json;
constexpr const char* kFormat = "kleg robot derivation 1";

std::string exact(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

json vector(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d vector(const json& j) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error("not a vector");
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

/// Infinity as null: JSON has no number for it.
json force(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json toJson(const std::string& key, const DerivedRobot& robot) {
  json legs = json::array();
  for (const DerivedLeg& leg : robot.legs)
    legs.push_back({{"name", leg.name}, {"frame", leg.frame}, {"nominal", vector(leg.nominal)},
                    {"range", vector(leg.range)}, {"reach_scale", leg.reach_scale},
                    {"max_normal_force", force(leg.max_normal_force)}, {"foot_radius", leg.foot_radius}});
  json inertia = json::array();
  for (int r = 0; r < 3; ++r) inertia.push_back(vector(Eigen::Vector3d(robot.inertia.row(r).transpose())));
  return {{"format", kFormat}, {"key", key}, {"mass", robot.mass}, {"inertia", inertia}, {"com", vector(robot.com)},
          {"nominal_height", robot.nominal_height}, {"urdf_sha256", robot.urdf_sha256}, {"legs", legs}};
}

DerivedRobot fromJson(const json& j) {
  DerivedRobot robot;
  robot.mass = j.at("mass").get<double>();
  for (int r = 0; r < 3; ++r) robot.inertia.row(r) = vector(j.at("inertia").at(r)).transpose();
  robot.com = vector(j.at("com"));
  robot.nominal_height = j.at("nominal_height").get<double>();
  robot.urdf_sha256 = j.at("urdf_sha256").get<std::string>();
  for (const json& l : j.at("legs")) {
    DerivedLeg leg;
    leg.name = l.at("name").get<std::string>();
    leg.frame = l.at("frame").get<std::string>();
    leg.nominal = vector(l.at("nominal"));
    leg.range = vector(l.at("range"));
    leg.reach_scale = l.at("reach_scale").get<double>();
    const json& f = l.at("max_normal_force");
    leg.max_normal_force = f.is_null() ? std::numeric_limits<double>::infinity() : f.get<double>();
    leg.foot_radius = l.at("foot_radius").get<double>();
    robot.legs.push_back(leg);
  }
  return robot;
}

std::string cacheFile(const std::string& key) { return derivationCacheFolder() + "/" + key + ".json"; }

}  // namespace

std::string derivationKey(const UrdfRobot& keys, const std::string& urdf_text, const std::string& srdf_text,
                          double friction) {
  std::ostringstream what;
  what << kFormat << "\nurdf " << sha256Hex(urdf_text) << "\nbase " << keys.base << "\n";
  if (!keys.srdf.empty()) what << "srdf " << sha256Hex(srdf_text) << " config " << keys.srdf_config << "\n";
  for (const auto& [joint, angle] : keys.stand) what << "stand " << joint << " " << exact(angle) << "\n";
  what << "joint_margin " << exact(keys.joint_margin) << "\nreach_aspect";
  for (int k = 0; k < 3; ++k) what << " " << exact(keys.reach_aspect[k]);
  what << "\nfriction " << exact(friction) << "\n";
  for (const UrdfLeg& leg : keys.legs) {
    what << "leg " << leg.name << " frame " << leg.frame;
    if (leg.range) what << " range " << exact(leg.range->x()) << " " << exact(leg.range->y()) << " " << exact(leg.range->z());
    if (leg.max_normal_force) what << " max_normal_force " << exact(*leg.max_normal_force);
    if (leg.foot_radius) what << " foot_radius " << exact(*leg.foot_radius);
    what << "\n";
  }
  return sha256Hex(what.str());
}

std::string derivationCacheFolder() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::string(xdg) + "/kleg/robots";
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr && home[0] == '/' ? home : "/tmp") + "/.cache/kleg/robots";
}

std::optional<DerivedRobot> readCachedDerivation(const std::string& key) {
  std::ifstream in(cacheFile(key), std::ios::binary);
  if (!in) return std::nullopt;
  try {
    const json j = json::parse(in);
    if (j.at("format") != kFormat || j.at("key") != key) return std::nullopt;
    return fromJson(j);
  } catch (const std::exception&) {
    return std::nullopt;  // corrupt: derived again and rewritten
  }
}

void writeCachedDerivation(const std::string& key, const DerivedRobot& robot) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(derivationCacheFolder(), error);
  const std::string path = cacheFile(key);
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return;
    out << toJson(key, robot).dump(1) << "\n";
    if (!out.flush()) {
      fs::remove(temporary, error);
      return;
    }
  }
  fs::rename(temporary, path, error);
  if (error) fs::remove(temporary, error);
}

}  // namespace kleg
