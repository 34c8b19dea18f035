#pragma once
// Parameter documentation generated from the schemas (preCICE: docs from the
// same declarations the code validates with, never typed twice):
// `rotorflow describe --markdown`, docs/parameters.md and the parameter tables
// of the plugin READMEs (between the markers of readme_table_markers()).
#include <string>
#include <utility>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/sdk/params.hpp"
#include "rotorflow/sdk/registry.hpp"

namespace rotorflow {

// | key | type | default | allowed | unit | meaning | — one row per parameter;
// "(no parameters)" when the schema is empty.
std::string markdown_table(const ParamSchema& schema);

// The heading line, description and table of one plugin (no library path, so
// the text is the same on every machine).
std::string markdown_plugin(const RegistryEntry& entry);

// The blocks of one case kind, each with its table (model blocks: the plugin
// kind, its default and the names available).
std::string markdown_case_kind(const CaseKind& kind, const Registry& registry);

// docs/parameters.md: every case kind, then every plugin, sorted by kind and name.
std::string markdown_all(const CaseKindTable& kinds, const Registry& registry);

// The markers a plugin README puts around its generated table, for KIND/NAME.
std::pair<std::string, std::string> readme_table_markers(const std::string& kind, const std::string& name);

}  // namespace rotorflow
