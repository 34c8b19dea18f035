#pragma once
// The `wake` block of a case kind (a WakeModel plugin whose `inducer` key
// names the WakeInducer plugin) and the two plugins it selects, with the
// case file named in every error. Shared by the wake_rotor and rotor_cfd kinds.
#include <memory>
#include <string>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/sdk/wake_inducer.hpp"
#include "rotorflow/sdk/wake_model.hpp"

namespace rotorflow::wake_rotor {

BlockSpec wake_block(const std::string& default_plugin);
// The wake model of the `wake` block; its own checks come back as ConfigError
// naming the file and the plugin.
std::shared_ptr<WakeModel> make_wake_model(const Case& c, const Registry& registry);
// The inducer the wake model names; ConfigError if it is not a WakeInducer plugin.
std::shared_ptr<WakeInducer> make_inducer(const Case& c, const Registry& registry, const std::string& name);
// CaseKind::validate_plugins of a kind with a `wake` block.
void validate_wake_plugins(const Case& c, const Registry& registry);

}  // namespace rotorflow::wake_rotor
