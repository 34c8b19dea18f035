#include "rotorflow/core/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "rotorflow/sdk/plugin.hpp"
#include "rotorflow/sdk/strings.hpp"

namespace rotorflow {
namespace fs = std::filesystem;

namespace {

void add_unique(std::vector<fs::path>& dirs, const fs::path& d) {
  if (d.empty()) return;
  std::error_code ec;
  fs::path canon = fs::weakly_canonical(d, ec);
  if (ec) canon = d;  // reported by load_all when it walks the folder
  if (std::find(dirs.begin(), dirs.end(), canon) == dirs.end()) dirs.push_back(canon);
}

bool is_plugin_file(const fs::path& p) {
  const std::string f = p.filename().string();
  return f.rfind("librf_", 0) == 0 && p.extension() == ".so";
}

}  // namespace

std::vector<fs::path> plugin_search_path(const std::vector<std::string>& cli_dirs) {
  std::vector<fs::path> dirs;
  for (const auto& d : cli_dirs) add_unique(dirs, d);
  if (const char* env = std::getenv("ROTORFLOW_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = std::min(s.find(':', start), s.size());
      add_unique(dirs, s.substr(start, end - start));
      start = end + 1;
    }
  }
  // The build tree and the install prefix have the same layout: bin/ beside
  // lib/rotorflow/plugins.
  const fs::path exe_dir = boost::dll::program_location().parent_path().string();
  add_unique(dirs, exe_dir / ".." / "lib" / "rotorflow" / "plugins");
#ifdef ROTORFLOW_INSTALL_PLUGIN_DIR
  add_unique(dirs, ROTORFLOW_INSTALL_PLUGIN_DIR);
#endif
  return dirs;
}

PluginLoader::PluginLoader(std::vector<fs::path> search_dirs) : dirs_(std::move(search_dirs)) {}

std::string PluginLoader::searched_text() const {
  std::vector<std::string> items;
  for (const auto& d : dirs_) {
    std::error_code ec;
    items.push_back(d.string() + (fs::is_directory(d, ec) ? "" : " (missing)"));
  }
  return "searched: " + join(items, ", ");
}

void PluginLoader::load_all(Registry& registry) {
  registry.set_search_description(searched_text());
  for (const auto& dir : dirs_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      // Absent is fine (the default folders need not exist); a folder that
      // cannot be walked (a symlink loop, no permission) is the user's to fix.
      if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
        throw ConfigError("plugin folder " + dir.string() + ": " + ec.message());
      continue;
    }
    std::vector<fs::path> files;
    fs::directory_iterator it(dir, ec);
    if (ec) throw ConfigError("plugin folder " + dir.string() + ": " + ec.message());
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      if (ec) throw ConfigError("plugin folder " + dir.string() + ": " + ec.message());
      std::error_code fec;
      if (!is_plugin_file(it->path())) continue;
      if (it->is_regular_file(fec)) files.push_back(it->path());
      else if (fec) throw ConfigError("plugin file " + it->path().string() + ": " + fec.message());
    }
    std::sort(files.begin(), files.end());  // deterministic order
    for (const auto& f : files) load_file(f, registry);
  }
}

void PluginLoader::load_file(const fs::path& file, Registry& registry) {
  std::error_code cec;
  const fs::path canon = fs::weakly_canonical(file, cec);
  if (cec) throw ConfigError("plugin file " + file.string() + ": " + cec.message());
  if (std::find(loaded_.begin(), loaded_.end(), canon) != loaded_.end()) return;
  auto lib = std::make_shared<boost::dll::shared_library>();
  try {
    // RTLD_NODELETE: a plugin's code may still be referenced after its last
    // object dies (TBB worker threads that ran its tasks, thread-local
    // destructors), so the library stays mapped until the process exits.
    // Objects still hold their library (custom deleter) so nothing depends on it.
    const auto mode = static_cast<boost::dll::load_mode::type>(
        static_cast<int>(boost::dll::load_mode::rtld_now) | RTLD_NODELETE);
    lib->load(boost::dll::fs::path(canon.string()), mode);
  } catch (const std::exception& e) {
    throw ConfigError("cannot load plugin " + canon.string() + ": " + e.what());
  }
  if (!lib->has("rotorflow_manifest")) {
    throw ConfigError("plugin file " + canon.string() +
                      " has no rotorflow_manifest: not a Rotorflow plugin; remove it from the plugin path");
  }
  const auto& m = lib->get<const rotorflow_plugin_manifest>("rotorflow_manifest");
  const std::string who = std::string("plugin '") + m.name + "' " + m.version + " (" + canon.string() + ")";
  if (m.abi_major != kSdkAbiMajor || m.abi_minor > kSdkAbiMinor) {
    throw ConfigError(who + " was built against SDK ABI " + std::to_string(m.abi_major) + "." +
                      std::to_string(m.abi_minor) + ", this core provides " +
                      std::to_string(kSdkAbiMajor) + "." + std::to_string(kSdkAbiMinor) +
                      "; rebuild it");
  }
  if (!lib->has("rotorflow_register")) throw ConfigError(who + " exports no rotorflow_register function");
  auto& register_fn = lib->get_alias<PluginRegisterFn>("rotorflow_register");
  const std::size_t before = registry.entries().size();
  registry.set_current_library(lib, canon.string());
  try {
    register_fn(registry);
  } catch (...) {
    registry.set_current_library(nullptr, "(built in)");
    throw;
  }
  registry.set_current_library(nullptr, "(built in)");
  for (std::size_t i = before; i < registry.entries().size(); ++i) {
    const auto& e = *registry.entries()[i];
    if (e.kind != m.kind || e.name != m.name)
      throw ConfigError(who + " registered " + e.kind + "/" + e.name + " but its manifest says " +
                        m.kind + "/" + m.name);
  }
  loaded_.push_back(canon);
}

}  // namespace rotorflow
