#include "rotorflow/core/case_kind.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <new>

#include <fmt/format.h>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/strings.hpp"

namespace rotorflow {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Converged: return "converged";
    case RunStatus::MaxIterations: return "max_iterations";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::Failed: return "failed";
  }
  return "failed";
}

int RunOutcome::exit_code() const {
  if (bad_input) return 2;
  return status == RunStatus::Converged || status == RunStatus::MaxIterations ? 0 : 1;
}

RunOutcome run_guarded(const std::function<RunStatus()>& run) {
  RunOutcome o;
  try {
    o.status = run();
  } catch (const NumericalError& e) {
    o.status = RunStatus::Diverged;
    o.message = e.what();
    o.error = std::current_exception();
  } catch (const Error& e) {
    o.status = RunStatus::Failed;
    o.message = e.what();
    o.bad_input = dynamic_cast<const ConfigError*>(&e) || dynamic_cast<const GridError*>(&e) ||
                  dynamic_cast<const IoError*>(&e);
    o.error = std::current_exception();
  } catch (const std::filesystem::filesystem_error& e) {
    // A path from the input that cannot be read or walked (symlink loop, permission).
    o.status = RunStatus::Failed;
    o.message = e.what();
    o.bad_input = true;
    o.error = std::current_exception();
  } catch (const std::bad_alloc&) {
    o.status = RunStatus::Failed;
    o.message = "out of memory (the case's memory estimate missed an allocation; lower its sizes or --max-memory)";
    o.error = std::current_exception();
  } catch (const std::exception& e) {
    o.status = RunStatus::Failed;
    o.message = std::string("internal error: ") + e.what();
    o.error = std::current_exception();
  }
  return o;
}

double default_memory_limit() {
  double bytes = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  // A container's limit (cgroup v2, then v1) is the one that kills the process.
  for (const char* f : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(f);
    double v = 0;
    if (in >> v && v > 0) bytes = std::min(bytes, v);
  }
  return bytes > 0 ? bytes : 8.0 * (1ULL << 30);
}

namespace {
std::string gib(double bytes) {
  if (bytes >= 1024.0 * 1024 * 1024) return fmt::format("{:.3g} GiB", bytes / (1024.0 * 1024 * 1024));
  return fmt::format("{:.3g} MiB", bytes / (1024.0 * 1024));
}
}  // namespace

void check_memory(const Case& c, const CaseKind& kind, double limit_bytes) {
  if (!kind.estimate_memory) return;
  const std::vector<MemoryItem> items = kind.estimate_memory(c);
  double total = 0;
  std::vector<std::string> parts;
  for (const auto& it : items) {
    total += it.bytes;
    if (it.bytes > 0.01 * limit_bytes) parts.push_back(it.keys + ": " + gib(it.bytes));
  }
  if (!(total <= limit_bytes))
    throw ConfigError(c.file + ": the case needs about " + gib(total) + " of memory, more than the limit of " +
                      gib(limit_bytes) + " (--max-memory); set by " + join(parts, "; "));
}

void CaseKindTable::add(CaseKind kind) {
  for (const auto& k : kinds_)
    if (k.name == kind.name) throw ConfigError("case kind '" + kind.name + "' registered twice");
  kinds_.push_back(std::move(kind));
}

std::vector<std::string> CaseKindTable::names() const {
  std::vector<std::string> out;
  for (const auto& k : kinds_) out.push_back(k.name);
  return out;
}

const CaseKind& CaseKindTable::get(const std::string& name) const {
  for (const auto& k : kinds_)
    if (k.name == name) return k;
  throw ConfigError("unknown case kind '" + name + "'." + did_you_mean(name, names()) +
                    " available: " + join(names(), ", "));
}

}  // namespace rotorflow
