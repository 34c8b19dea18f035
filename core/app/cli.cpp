// rotorflow run|check|plugins|describe|plot. Exit codes (DESIGN.md §3): 0 success,
// 1 the run failed (diverged, NaN, not converged when required), 2 bad input or usage.
#include "cli.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include <boost/program_options.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/core/csv_columns.hpp"
#include "rotorflow/core/output.hpp"
#include "rotorflow/core/parameter_docs.hpp"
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
    "                     [--restart CHECKPOINT] [--quiet] [--no-plots] [--plugin-path DIR]...\n"
    "                     [--max-memory SIZE]   e.g. 4G, 512M (default: the machine's memory)\n"
    "  rotorflow check CASE [--set key.path=value]...   validate only\n"
    "  rotorflow plugins [--json]                       every plugin found\n"
    "  rotorflow describe KIND/NAME                     parameter schema of a plugin\n"
    "  rotorflow describe case/KIND                     blocks of a case kind\n"
    "  rotorflow describe --markdown [KIND/NAME]        the same as Markdown (all: docs/parameters.md)\n"
    "  rotorflow plot OUT_DIR [--reference FILE]        plots of an output folder (python3, matplotlib)\n";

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

int cmd_describe(Environment& env, const std::string& what, bool markdown) {
  if (markdown && what.empty()) {
    std::cout << markdown_all(env.kinds, env.registry);
    return kExitOk;
  }
  const auto slash = what.find('/');
  if (slash == std::string::npos) throw ConfigError("describe: expected KIND/NAME, e.g. flux/roe, got '" + what + "'");
  const std::string kind = what.substr(0, slash), name = what.substr(slash + 1);
  if (kind == "case") {
    const CaseKind& k = env.kinds.get(name);
    if (markdown) {
      std::cout << markdown_case_kind(k, env.registry);
      return kExitOk;
    }
    std::cout << "case kind " << k.name << ": " << k.doc << "\n\ncase\n"
              << "  name  (string)  case name\n  kind  (string)  " << k.name << "\n";
    for (const auto& b : k.blocks) {
      std::cout << "\n";
      describe_block(b, env.registry);
    }
    return kExitOk;
  }
  const RegistryEntry& e = env.registry.get(kind, name);
  if (markdown) {
    // The table alone: what a plugin README holds between its markers.
    std::cout << markdown_table(e.schema);
    return kExitOk;
  }
  std::cout << e.kind << "/" << e.name << " " << e.version << "  " << e.description << "\n"
            << "library: " << e.source << "\nparameters:\n"
            << (e.schema.specs().empty() ? "  (none)\n" : e.schema.describe());
  return kExitOk;
}

// ---- plots: python/rotorflow/plot.py (matplotlib) ----------------------------

constexpr int kPlotNoMatplotlib = 3;  // plot.py's exit code when matplotlib is missing
constexpr int kPlotNoPython = 127;

// The folder holding the `rotorflow` Python package: the install's
// share/rotorflow/python beside bin/, else the source tree this was built from.
fs::path python_package_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "rotorflow" / "python";
    if (fs::exists(installed / "rotorflow" / "plot.py")) return installed;
  }
  return ROTORFLOW_PYTHON_SOURCE_DIR;
}

// `python -m rotorflow.plot ARGS...` with the package on PYTHONPATH; its exit
// status, kPlotNoPython when the interpreter cannot be started.
int run_python_plot(const std::string& python, const std::vector<std::string>& args) {
  std::cout.flush();
  std::cerr.flush();
  const std::string pkg = python_package_dir().string();
  const pid_t pid = ::fork();
  if (pid < 0) return kPlotNoPython;
  if (pid == 0) {
    std::string path = pkg;
    if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
    ::setenv("PYTHONPATH", path.c_str(), 1);
    std::vector<std::string> all = {python, "-m", "rotorflow.plot"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    ::_exit(kPlotNoPython);
  }
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : 1;
}

// Runs plot.py on `out_dir` with the first interpreter that has matplotlib:
// $ROTORFLOW_PYTHON if set, else python3 on the PATH, then /usr/bin/python3
// (Debian's, where python3-matplotlib installs). Returns 0, kPlotNoMatplotlib
// when none has it, or plot.py's failure code.
int make_plots(const fs::path& out_dir, const std::optional<std::string>& reference, bool quiet) {
  std::vector<std::string> args = {out_dir.string()};
  if (reference) args.insert(args.end(), {"--reference", *reference});
  if (quiet) args.push_back("--quiet");
  std::vector<std::string> candidates;
  if (const char* p = std::getenv("ROTORFLOW_PYTHON"); p && *p) candidates = {p};
  else candidates = {"python3", "/usr/bin/python3"};
  for (const auto& py : candidates) {
    const int rc = run_python_plot(py, args);
    if (rc != kPlotNoMatplotlib && rc != kPlotNoPython) return rc;
  }
  return kPlotNoMatplotlib;
}

const char* kNoMatplotlib =
    "no python3 with matplotlib found (Debian: apt-get install python3-matplotlib; ROTORFLOW_PYTHON names an "
    "interpreter)";

int cmd_plot(const std::string& dir, const std::optional<std::string>& reference, bool quiet) {
  if (!fs::is_directory(dir)) throw IoError("plot: no such output folder " + dir);
  if (reference && !fs::exists(*reference)) throw IoError("plot: --reference: no such file " + *reference);
  const int rc = make_plots(dir, reference, quiet);
  if (rc == kPlotNoMatplotlib) {
    print_error(std::string("plot: ") + kNoMatplotlib);
    return kExitRunFailed;
  }
  return rc == 0 ? kExitOk : kExitRunFailed;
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
            bool quiet, bool check_only, bool plots, double max_memory) {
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
  // Pictures are a convenience: without python3/matplotlib, or when plot.py
  // fails, the run says so in one line and keeps its status (a kind may ask
  // for none: summary "plots": false, e.g. airfoil_table's table.plots).
  if (plots && summary.value("plots", true)) {
    const int rc = make_plots(out_dir, std::nullopt, quiet);
    if (rc == kPlotNoMatplotlib && !quiet) std::cout << "plots: not made: " << kNoMatplotlib << "\n";
    if (rc != 0 && rc != kPlotNoMatplotlib)
      std::cerr << "warning: plots incomplete: python/rotorflow/plot.py exited with " << rc
                << " (the run's status is not affected)\n";
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // summary.json is written always, last, also on failure (DESIGN.md §5).
  nlohmann::json s = summary;
  s["case"] = c.name;
  s["status"] = to_string(status);
  s["plugins"] = plugins_used(c, kind);
  s["wall_seconds"] = wall;
  if (!failure.empty()) s["error"] = failure;
  // What every CSV column means, with units (DESIGN.md §5: no comment lines in CSVs).
  add_csv_columns(s, out_dir);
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
  std::string out, restart, reference, max_memory;
  int threads = 0;
  opts.add_options()("set", po::value(&sets)->composing(), "override key.path=value")(
      "out", po::value(&out), "output folder")("threads", po::value(&threads), "worker threads")(
      "restart", po::value(&restart), "checkpoint to restart from")(
      "max-memory", po::value(&max_memory), "refuse cases needing more memory (e.g. 4G)")("quiet", "no progress output")(
      "json", "JSON output (plugins)")("markdown", "Markdown output (describe)")(
      "no-plots", "no plots at the end of the run")("reference", po::value(&reference),
                                                      "experiment or reference Cp file (plot)")("plugin-path", po::value(&plugin_dirs)->composing(),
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
      const bool markdown = vm.count("markdown") > 0;
      if (markdown && positional.empty()) return cmd_describe(env, "", true);
      if (positional.size() != 1) throw ConfigError("describe: expected one KIND/NAME argument");
      return cmd_describe(env, positional[0], markdown);
    }
    if (command == "plot") {
      if (positional.size() != 1) throw ConfigError("plot: expected one OUT_DIR argument");
      return cmd_plot(positional[0], vm.count("reference") ? std::optional<std::string>(reference) : std::nullopt,
                      vm.count("quiet") > 0);
    }
    if (command == "run" || command == "check") {
      if (positional.size() != 1) throw ConfigError(command + ": expected one CASE file argument");
      return cmd_run(env, positional[0], sets, vm.count("out") ? std::optional<std::string>(out) : std::nullopt,
                     threads, vm.count("restart") ? std::optional<std::string>(restart) : std::nullopt,
                     vm.count("quiet") > 0, command == "check", vm.count("no-plots") == 0,
                     vm.count("max-memory") ? parse_memory_size(max_memory) : default_memory_limit());
    }
    std::cerr << "error: unknown command '" << command << "'."
              << did_you_mean(command, {"run", "check", "plugins", "describe", "plot"}) << "\n"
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
