#pragma once
/// Phase types by name. Built-in types register themselves; plugins register
/// theirs through `kleg_register_phases` (see plugin_loader.h). The assembler
/// never names a type: adding one touches only this registry.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/scenario/robot.h"
#include "kleg/core/model/phase.h"

namespace kleg {

/// Builds a phase from its scenario entry; validates its keys (throws InputError).
using PhaseFactory = std::function<std::unique_ptr<Phase>(const ConfigNode& node, const Robot& robot)>;

class PhaseRegistry {
 public:
  static PhaseRegistry& instance();

  /// Registers a type; a name that is already registered (built in or by
  /// another plugin) is a std::invalid_argument.
  void add(const std::string& type, const std::string& summary, PhaseFactory factory);
  bool has(const std::string& type) const;
  /// The plugin that registered `type`; "" for a built-in or unknown type.
  std::string pluginOf(const std::string& type) const;
  /// Throws InputError naming the node's `type` key for an unknown type, or
  /// for whatever else a plugin's factory throws (naming the plugin).
  std::unique_ptr<Phase> create(const ConfigNode& node, const Robot& robot) const;

  struct Entry {
    std::string type;
    std::string summary;
  };
  std::vector<Entry> entries() const;

 private:
  PhaseRegistry();
  // The loader says which plugin's entry point is running.
  friend void loadPhasePlugin(const std::string& path, const SourceLocation& where);

  struct Registered {
    std::string summary;
    PhaseFactory factory;
    std::string plugin;  ///< "" for a built-in
  };
  std::map<std::string, Registered> types_;
  std::string registering_;  ///< the plugin whose entry point runs
};

/// Reads the `duration` key of a phase entry (positive seconds).
double phaseDuration(const ConfigNode& node);
/// Reads a leg index key and checks it against the robot.
int legIndex(const ConfigNode& node, const Robot& robot);

}  // namespace kleg
