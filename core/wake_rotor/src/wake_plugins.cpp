// The `wake` block of a case kind and its plugins (shared by the wake_rotor
// and rotor_cfd kinds).
#include "rotorflow/wake_rotor/wake_plugins.hpp"

#include <boost/property_tree/ptree.hpp>
#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/strings.hpp"

namespace rotorflow::wake_rotor {

BlockSpec wake_block(const std::string& default_plugin) {
  BlockSpec b;
  b.name = "wake";
  b.doc = "the WakeModel plugin (its `inducer` key names the WakeInducer plugin)";
  b.plugin_kind = WakeModel::kKind;
  b.default_plugin = default_plugin;
  return b;
}

// The wake model of the `wake` block; its own checks (a step that does not
// divide 360 deg, ...) come back as ConfigError naming the file and the key.
std::shared_ptr<WakeModel> make_wake_model(const Case& c, const Registry& registry) {
  try {
    return c.create<WakeModel>(registry, "wake");
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {} ({})", c.file, e.what(), c.block("wake").plugin));
  }
}

// The inducer named by the wake model must be a WakeInducer plugin.
std::shared_ptr<WakeInducer> make_inducer(const Case& c, const Registry& registry, const std::string& name) {
  const RegistryEntry* e = registry.find(WakeInducer::kKind, name);
  if (!e) {
    const auto avail = registry.names(WakeInducer::kKind);
    throw ConfigError(fmt::format("{}: wake.inducer ({}): '{}' is not a WakeInducer plugin.{} available: {}", c.file,
                                  c.block("wake").plugin, name, did_you_mean(name, avail),
                                  avail.empty() ? "(none found)" : join(avail, ", ")));
  }
  Diagnostics diag;
  const Params p = e->schema.apply(boost::property_tree::ptree(), c.file, "wake.inducer", name, diag);
  diag.throw_if_any();
  return registry.create<WakeInducer>(name, p);
}

void validate_wake_plugins(const Case& c, const Registry& registry) {
  const auto model = make_wake_model(c, registry);
  make_inducer(c, registry, model->inducer_name());
}

}  // namespace rotorflow::wake_rotor
