/// A plugin whose phase types throw: `bad_factory` when it is read,
/// `bad_blocks` when it adds its blocks. The errors must name the plugin
/// (tests/phases/test_plugins.cpp).
#include <memory>
#include <stdexcept>

#include "kleg/phases/phase_registry.h"
#include "kleg/phases/plugin.h"
#include "kleg/phases/stance_phase.h"

namespace {

class BadBlocksPhase : public kleg::StancePhase {
 public:
  using StancePhase::StancePhase;
  std::string type() const override { return "bad_blocks"; }

 protected:
  void addExtraBlocks(const kleg::PhaseSpan&, kleg::ProblemBuilder&) const override {
    throw std::runtime_error("bad_blocks fails to add its blocks");
  }
};

}  // namespace

extern "C" void kleg_register_phases(kleg::PhaseRegistry& registry) {
  registry.add("bad_factory", "throws when read",
               [](const kleg::ConfigNode&, const kleg::Robot&) -> std::unique_ptr<kleg::Phase> {
                 throw std::runtime_error("bad_factory fails to read its entry");
               });
  registry.add("bad_blocks", "throws when it adds its blocks",
               [](const kleg::ConfigNode& node, const kleg::Robot&) -> std::unique_ptr<kleg::Phase> {
                 return std::make_unique<BadBlocksPhase>(kleg::phaseDuration(node));
               });
}
