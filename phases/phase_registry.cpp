#include "kleg/phases/phase_registry.h"

#include <set>
#include <stdexcept>

#include "kleg/phases/flight_phase.h"
#include "kleg/phases/stance_phase.h"
#include "kleg/phases/support_phase.h"
#include "kleg/phases/swing_phase.h"

namespace kleg {

double phaseDuration(const ConfigNode& node) { return node["duration"].positive(); }

int legIndex(const ConfigNode& node, const Robot& robot) {
  const int leg = node.asInteger();
  if (leg < 0 || leg >= robot.legCount())
    node.fail("leg index " + std::to_string(leg) + " is out of range 0.." +
              std::to_string(robot.legCount() - 1));
  return leg;
}

PhaseRegistry::PhaseRegistry() {
  add("stance", "all legs in contact {duration}", [](const ConfigNode& node, const Robot&) {
    node.allowOnly({"type", "duration"});
    return std::make_unique<StancePhase>(phaseDuration(node));
  });
  add("support", "the listed legs in contact {duration, legs}", [](const ConfigNode& node, const Robot& robot) {
    node.allowOnly({"type", "duration", "legs"});
    const ConfigNode list = node["legs"];
    std::vector<int> legs;
    std::set<int> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const int leg = legIndex(list[i], robot);
      if (!seen.insert(leg).second) list[i].fail("leg " + std::to_string(leg) + " is listed twice");
      legs.push_back(leg);
    }
    return std::make_unique<SupportPhase>(phaseDuration(node), legs);
  });
  add("swing", "all legs but `leg` in contact {duration, leg}", [](const ConfigNode& node, const Robot& robot) {
    node.allowOnly({"type", "duration", "leg"});
    return std::make_unique<SwingPhase>(phaseDuration(node), legIndex(node["leg"], robot));
  });
  add("flight", "no leg in contact {duration}", [](const ConfigNode& node, const Robot&) {
    node.allowOnly({"type", "duration"});
    return std::make_unique<FlightPhase>(phaseDuration(node));
  });
}

PhaseRegistry& PhaseRegistry::instance() {
  static PhaseRegistry registry;
  return registry;
}

void PhaseRegistry::add(const std::string& type, const std::string& summary, PhaseFactory factory) {
  const auto found = types_.find(type);
  if (found != types_.end())
    throw std::invalid_argument(
        "phase type '" + type + "' is already registered " +
        (found->second.plugin.empty() ? "(built in)" : "by plugin '" + found->second.plugin + "'"));
  types_[type] = Registered{summary, std::move(factory), registering_};
}

bool PhaseRegistry::has(const std::string& type) const { return types_.count(type) > 0; }

std::string PhaseRegistry::pluginOf(const std::string& type) const {
  const auto found = types_.find(type);
  return found == types_.end() ? "" : found->second.plugin;
}

std::unique_ptr<Phase> PhaseRegistry::create(const ConfigNode& node, const Robot& robot) const {
  const ConfigNode type_node = node["type"];
  const std::string type = type_node.asText();
  const auto found = types_.find(type);
  if (found == types_.end()) {
    std::string known;
    for (const auto& entry : types_) known += (known.empty() ? "" : ", ") + entry.first;
    type_node.fail("unknown phase type '" + type + "' (known: " + known + ")");
  }
  try {
    return found->second.factory(node, robot);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    if (found->second.plugin.empty()) throw;  // a bug in kleg, not in a plugin
    type_node.fail("phase type '" + type + "' of plugin '" + found->second.plugin + "' failed: " + e.what());
  }
}

std::vector<PhaseRegistry::Entry> PhaseRegistry::entries() const {
  std::vector<Entry> list;
  for (const auto& [type, registered] : types_) list.push_back({type, registered.summary});
  return list;
}

}  // namespace kleg
