#pragma once
// Case kinds (airfoil, wing, wake, blade_frequencies, rotor, ...): each declares
// the blocks its case files may hold and a run function. The core validates a
// case file against the kind's blocks (core schemas and plugin schemas) before
// anything runs, reporting every problem at once.
#include <filesystem>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/property_tree/ptree.hpp>
#include <nlohmann/json.hpp>

#include "rotorflow/core/progress.hpp"
#include "rotorflow/sdk/params.hpp"
#include "rotorflow/sdk/registry.hpp"

namespace rotorflow {

struct BlockSpec {
  std::string name;
  std::string doc;
  bool required = false;
  // Model block: non-empty kind means the block has a `plugin NAME` key and its
  // other keys are validated by that plugin's schema.
  std::string plugin_kind;
  std::string default_plugin;  // used when the block or its `plugin` key is absent
  // Core block: keys common to every variant ...
  ParamSchema schema;
  // ... plus, when `discriminator` is set (e.g. "type"), the keys of the variant
  // named by that key's value (geometry { type helix; turns 4 }).
  std::string discriminator;
  std::map<std::string, ParamSchema> variants;
};

// One validated block of a case.
struct CaseBlock {
  bool present = false;
  std::string plugin;  // model blocks only
  Params params;
  boost::property_tree::ptree raw;
};

class Case {
 public:
  std::string file;  // the case file as given on the command line
  std::string name;  // case.name
  std::string kind;  // case.kind
  boost::property_tree::ptree tree;  // with --set overrides applied
  std::map<std::string, CaseBlock> blocks;

  const CaseBlock& block(const std::string& name) const;
  const Params& params(const std::string& name) const { return block(name).params; }
  bool has(const std::string& name) const;

  // Creates the model selected in a model block, from its validated parameters.
  template <class Interface>
  std::shared_ptr<Interface> create(const Registry& registry, const std::string& block_name) const {
    const CaseBlock& b = block(block_name);
    return registry.create<Interface>(b.plugin, b.params);
  }

  // Path in the case file resolved against the case file's folder.
  std::filesystem::path resolve_path(const std::string& p) const;
};

enum class RunStatus { Converged, MaxIterations, Diverged, Failed };
const char* to_string(RunStatus s);

// What a run ended with, exceptions mapped to a status in one place (the CLI
// and the airfoil_table points use it): NumericalError -> Diverged (exit 1);
// ConfigError, GridError, IoError -> Failed, bad_input (exit 2); any other
// exception -> Failed ("internal error: ..."). `error` holds the exception
// for a caller that must pass it on (e.g. bad input that stops a table).
struct RunOutcome {
  RunStatus status = RunStatus::Failed;
  std::string message;  // empty when the run returned
  bool bad_input = false;
  std::exception_ptr error;
  // 0 success (converged, max_iterations), 1 the run failed, 2 bad input.
  int exit_code() const;
};
RunOutcome run_guarded(const std::function<RunStatus()>& run);

struct RunContext {
  const Case& c;
  const Registry& registry;
  std::filesystem::path out_dir;
  int threads = 1;
  std::optional<std::filesystem::path> restart;
  Progress& progress;
  // Result keys of DESIGN.md §5 for this kind; the framework adds case, status,
  // plugins and wall_seconds and writes summary.json last, also on failure.
  nlohmann::json& summary;
};

// One large allocation a case will make, estimated from its parameters before
// anything is allocated: bytes, and the keys that set its size
// ("mesh.wrap x mesh.normal").
struct MemoryItem {
  double bytes = 0;
  std::string keys;
};

struct CaseKind {
  std::string name;
  std::string doc;
  std::vector<BlockSpec> blocks;  // besides the `case` block, which every kind has
  std::function<RunStatus(RunContext&)> run;
  // Optional checks across keys that no schema can express (sorted lists,
  // keys that exclude each other). Called by load_case once every block passed
  // its schema, so `rotorflow check` reports them too; throws ConfigError.
  std::function<void(const Case&)> validate;
  // The kind writes checkpoints and continues from one (--restart); the CLI
  // refuses --restart for a kind that does not, rather than ignore it.
  bool restartable = false;
  // Optional checks that need the plugins (a model's own constructor checks,
  // a plugin named inside a model block), called by load_case after
  // `validate`, so `rotorflow check` reports them too; throws ConfigError.
  std::function<void(const Case&, const Registry&)> validate_plugins;
  // Optional estimate of the memory a run of the case needs (the largest
  // arrays, from the sizes in its parameters); `check` and `run` refuse a case
  // whose estimate exceeds --max-memory, naming the keys (issue 18, class 2).
  std::function<std::vector<MemoryItem>(const Case&)> estimate_memory;
};

// The default --max-memory: the machine's physical memory, or the cgroup limit
// of this process when it is smaller, in bytes.
double default_memory_limit();

// Throws ConfigError when the kind's estimate of `c` exceeds `limit_bytes`,
// naming the case file, the keys and both sizes.
void check_memory(const Case& c, const CaseKind& kind, double limit_bytes);

class CaseKindTable {
 public:
  void add(CaseKind kind);
  // Throws ConfigError with "did you mean" and the list of kinds.
  const CaseKind& get(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::vector<CaseKind> kinds_;
};

// Reads FILE (.info or .json), applies `--set key.path=value` overrides, and
// validates every block against `table` and `registry`. Throws ConfigError
// listing every problem as "FILE: block.key (plugin): message".
Case load_case(const std::string& file, const std::vector<std::string>& overrides,
               const CaseKindTable& table, const Registry& registry);

}  // namespace rotorflow
