// rotorflow run|check|plugins|describe. Exit codes (DESIGN.md §3): 0 success,
// 1 the run failed (diverged, NaN, not converged when required), 2 bad input or usage.
#include "cli.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include <boost/program_options.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/core/output.hpp"
#include "rotorflow/core/plot_png.hpp"
#include "rotorflow/core/plugin_loader.hpp"
#include "rotorflow/core/progress.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"
#include "rotorflow/sdk/strings.hpp"
#include "rotorflow/sdk/version.hpp"

namespace rotorflow {
void register_all_case_kinds(CaseKindTable& table);  // generated from the modules

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;
constexpr int kExitBadInput = 2;

const char* kUsage =
    "usage:\n"
    "  rotorflow run CASE [--set key.path=value]... [--out DIR] [--threads N]\n"
    "                     [--restart CHECKPOINT] [--quiet] [--plugin-path DIR]...\n"
    "                     [--max-memory SIZE]   e.g. 4G, 512M (default: the machine's memory)\n"
    "  rotorflow check CASE [--set key.path=value]...   validate only\n"
    "  rotorflow plugins [--json]                       every plugin found\n"
    "  rotorflow describe KIND/NAME                     parameter schema of a plugin\n"
    "  rotorflow describe case/KIND                     blocks of a case kind\n";

void print_error(const std::string& message) {
  // One problem per line, each with the prefix, so every problem is visible.
  std::size_t start = 0;
  while (start < message.size()) {
    const std::size_t end = std::min(message.find('\n', start), message.size());
    std::cerr << "error: " << message.substr(start, end - start) << "\n";
    start = end + 1;
  }
}

// "4G", "512M", "1.5T", "100000" (bytes); binary units.
double parse_memory_size(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = text.substr(used);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  if (!unit.empty() && (unit.back() == 'i')) unit.pop_back();
  double scale = 0;
  if (unit.empty()) scale = 1;
  else if (unit == "K" || unit == "k") scale = 1024.0;
  else if (unit == "M" || unit == "m") scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "g") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "t") scale = 1024.0 * 1024 * 1024 * 1024;
  if (used == 0 || scale == 0 || !std::isfinite(v) || v <= 0)
    throw ConfigError("--max-memory: expected a size such as 4G, 512M or a number of bytes, got '" + text + "'");
  return v * scale;
}

// Result keys whose value is NaN or infinite (nlohmann writes them as null):
// a run that ends with them has failed, whatever its iterations say.
void non_finite_results(const nlohmann::json& j, const std::string& path, std::vector<std::string>& out) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) out.push_back(path);
  else if (j.is_object())
    for (const auto& [k, v] : j.items()) non_finite_results(v, path.empty() ? k : path + "." + k, out);
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) non_finite_results(j[i], path + "[" + std::to_string(i) + "]", out);
}

struct Environment {
  Registry registry;
  CaseKindTable kinds;
  std::unique_ptr<PluginLoader> loader;
};

void set_up(Environment& env, const std::vector<std::string>& plugin_dirs) {
  env.loader = std::make_unique<PluginLoader>(plugin_search_path(plugin_dirs));
  env.loader->load_all(env.registry);
  register_all_case_kinds(env.kinds);
}

int cmd_plugins(Environment& env, bool json) {
  if (json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& e : env.registry.entries())
      arr.push_back({{"kind", e->kind}, {"name", e->name}, {"version", e->version},
                     {"description", e->description}, {"file", e->source}});
    std::cout << arr.dump(2) << "\n";
    return kExitOk;
  }
  for (const auto& e : env.registry.entries())
    std::cout << fmt::format("{:<11} {:<18} {:<8} {}\n", e->kind, e->name, e->version, e->description);
  if (env.registry.entries().empty()) std::cout << "no plugins found; " << env.loader->searched_text() << "\n";
  return kExitOk;
}

void describe_block(const BlockSpec& b, const Registry& registry) {
  std::cout << b.name << (b.required ? "  (required)" : "") << (b.doc.empty() ? "" : "  " + b.doc) << "\n";
  if (!b.plugin_kind.empty()) {
    std::cout << "  plugin  (" << b.plugin_kind << " plugin)"
              << (b.default_plugin.empty() ? "  required" : "  default " + b.default_plugin)
              << "  [one of " << join(registry.names(b.plugin_kind), ", ") << "]\n";
    std::cout << "  other keys: see rotorflow describe " << b.plugin_kind << "/NAME\n";
    return;
  }
  std::cout << b.schema.describe();
  for (const auto& [name, schema] : b.variants) {
    std::cout << " with " << b.discriminator << " " << name << ":\n" << schema.describe();
  }
}

int cmd_describe(Environment& env, const std::string& what) {
  const auto slash = what.find('/');
  if (slash == std::string::npos) throw ConfigError("describe: expected KIND/NAME, e.g. flux/roe, got '" + what + "'");
  const std::string kind = what.substr(0, slash), name = what.substr(slash + 1);
  if (kind == "case") {
    const CaseKind& k = env.kinds.get(name);
    std::cout << "case kind " << k.name << ": " << k.doc << "\n\ncase\n"
              << "  name  (string)  case name\n  kind  (string)  " << k.name << "\n";
    for (const auto& b : k.blocks) {
      std::cout << "\n";
      describe_block(b, env.registry);
    }
    return kExitOk;
  }
  const RegistryEntry& e = env.registry.get(kind, name);
  std::cout << e.kind << "/" << e.name << " " << e.version << "  " << e.description << "\n"
            << "library: " << e.source << "\nparameters:\n"
            << (e.schema.specs().empty() ? "  (none)\n" : e.schema.describe());
  return kExitOk;
}

nlohmann::json plugins_used(const Case& c, const CaseKind& kind) {
  nlohmann::json p = nlohmann::json::object();
  for (const auto& b : kind.blocks)
    if (!b.plugin_kind.empty() && c.blocks.count(b.name) && !c.block(b.name).plugin.empty())
      p[b.plugin_kind] = c.block(b.name).plugin;
  return p;
}

int cmd_run(Environment& env, const std::string& case_file, const std::vector<std::string>& sets,
            const std::optional<std::string>& out, int threads, const std::optional<std::string>& restart,
            bool quiet, bool check_only, double max_memory) {
  const Case c = load_case(case_file, sets, env.kinds, env.registry);
  const CaseKind& kind = env.kinds.get(c.kind);
  check_memory(c, kind, max_memory);
  if (check_only) {
    std::cout << case_file << ": ok (case " << c.name << ", kind " << c.kind << ")\n";
    return kExitOk;
  }
  const fs::path out_dir = out ? fs::path(*out) : fs::path("out") / c.name;
  if (restart && !kind.restartable)
    throw ConfigError("--restart: case kind '" + kind.name + "' writes no checkpoints to restart from");
  if (restart && !fs::exists(*restart)) throw IoError("--restart: no such checkpoint " + *restart);
  if (restart) {
    try {
      require_regular_file(*restart, "checkpoint");
    } catch (const IoError& e) {
      throw IoError(std::string("--restart: ") + e.what());
    }
  }
  // Locked for the whole run; stale results of an earlier run removed.
  const OutputFolder folder(out_dir, restart.has_value());

  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, threads);

  Progress progress(quiet, ::isatty(STDOUT_FILENO) != 0);
  nlohmann::json summary = nlohmann::json::object();
  RunContext ctx{c, env.registry, out_dir, threads,
                 restart ? std::optional<fs::path>(*restart) : std::nullopt, progress, summary};
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome outcome = run_guarded([&] { return kind.run(ctx); });
  // Outputs whose last write failed (a full disk) fail the run with the reason.
  if (const auto lost = take_output_errors(); !lost.empty() && outcome.message.empty()) {
    outcome.status = RunStatus::Failed;
    outcome.bad_input = true;  // exit 2, as every IoError
    outcome.message = join(lost, "\n");
  }
  // Every message names the case file first (FILE: block.key: ...), also the
  // run-time ones of modules that do not know it (mesh, grid, airfoil, motion).
  if (!outcome.message.empty() && outcome.message.rfind(case_file, 0) != 0)
    outcome.message = case_file + ": " + outcome.message;
  if (outcome.message.empty()) {
    std::vector<std::string> bad;
    non_finite_results(summary, "", bad);
    if (!bad.empty()) {
      outcome.status = RunStatus::Diverged;
      outcome.message = case_file + ": the run ended with non-finite results (NaN or infinity): " + join(bad, ", ");
    }
  }
  const RunStatus status = outcome.status;
  const int exit_code = outcome.exit_code();
  const std::string& failure = outcome.message;
  progress.finish();
  try {
    write_standard_plots(out_dir);
  } catch (const std::exception& e) {
    // Pictures are a convenience: a failure to draw them never fails the run.
    std::cerr << "warning: plots not written: " << e.what() << "\n";
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // summary.json is written always, last, also on failure (DESIGN.md §5).
  nlohmann::json s = summary;
  s["case"] = c.name;
  s["status"] = to_string(status);
  s["plugins"] = plugins_used(c, kind);
  s["wall_seconds"] = wall;
  if (!failure.empty()) s["error"] = failure;
  // Replace rather than throw on bytes that are not UTF-8 (a Latin-1 case name,
  // a file name in a message): the summary and the real error must survive.
  write_file_atomic(out_dir / "summary.json", s.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  if (!failure.empty()) print_error(failure);
  if (!quiet) {
    // The key results first, as an engineer reads them: every scalar result key.
    for (const auto& [key, value] : summary.items())
      if (value.is_number() && std::isfinite(value.get<double>())) std::cout << fmt::format("  {:<22} {:.6g}\n", key, value.get<double>());
  }
  if (!quiet) std::cout << "status " << to_string(status) << ", " << fmt::format("{:.2f}", wall)
                        << " s, results in " << (out_dir / "summary.json").string() << "\n";
  return exit_code;
}

}  // namespace

int cli_main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return kExitBadInput;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return kExitOk;
  }
  if (command == "--version") {
    std::cout << "rotorflow " << ROTORFLOW_VERSION_STRING << " (SDK ABI " << kSdkAbiMajor << "."
              << kSdkAbiMinor << ")\n";
    return kExitOk;
  }
  po::options_description opts("options");
  std::vector<std::string> sets, plugin_dirs;
  std::string out, restart, max_memory;
  int threads = 0;
  opts.add_options()("set", po::value(&sets)->composing(), "override key.path=value")(
      "out", po::value(&out), "output folder")("threads", po::value(&threads), "worker threads")(
      "restart", po::value(&restart), "checkpoint to restart from")(
      "max-memory", po::value(&max_memory), "refuse cases needing more memory (e.g. 4G)")("quiet", "no progress output")(
      "json", "JSON output (plugins)")("plugin-path", po::value(&plugin_dirs)->composing(),
                                       "extra plugin folder")(
      "positional", po::value<std::vector<std::string>>(), "");
  po::positional_options_description pos;
  pos.add("positional", -1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc - 1, argv + 1).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "error: " << e.what() << "\n" << kUsage;
    return kExitBadInput;
  }
  const auto positional =
      vm.count("positional") ? vm["positional"].as<std::vector<std::string>>() : std::vector<std::string>{};
  try {
    if (threads < 0) throw ConfigError("--threads: expected a positive integer, got " + std::to_string(threads));
    Environment env;
    set_up(env, plugin_dirs);
    if (command == "plugins") return cmd_plugins(env, vm.count("json") > 0);
    if (command == "describe") {
      if (positional.size() != 1) throw ConfigError("describe: expected one KIND/NAME argument");
      return cmd_describe(env, positional[0]);
    }
    if (command == "run" || command == "check") {
      if (positional.size() != 1) throw ConfigError(command + ": expected one CASE file argument");
      return cmd_run(env, positional[0], sets, vm.count("out") ? std::optional<std::string>(out) : std::nullopt,
                     threads, vm.count("restart") ? std::optional<std::string>(restart) : std::nullopt,
                     vm.count("quiet") > 0, command == "check",
                     vm.count("max-memory") ? parse_memory_size(max_memory) : default_memory_limit());
    }
    std::cerr << "error: unknown command '" << command << "'."
              << did_you_mean(command, {"run", "check", "plugins", "describe"}) << "\n"
              << kUsage;
    return kExitBadInput;
  } catch (const NumericalError& e) {
    print_error(e.what());
    return kExitRunFailed;
  } catch (const Error& e) {
    print_error(e.what());
    return kExitBadInput;
  } catch (const fs::filesystem_error& e) {
    // A path given by the user that cannot be walked (a symlink loop, no permission).
    print_error(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    print_error(std::string("internal error: ") + e.what());
    return kExitRunFailed;
  }
}

}  // namespace rotorflow
