// Reading and validating case files (DESIGN.md §4). Every problem of a case file
// is collected and reported at once, each as "FILE: block.key (plugin): message".
#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <boost/property_tree/info_parser.hpp>
#include <boost/property_tree/json_parser.hpp>

#include "rotorflow/core/case_kind.hpp"
#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/input_file.hpp"
#include "rotorflow/sdk/strings.hpp"

namespace rotorflow {
namespace fs = std::filesystem;
namespace pt = boost::property_tree;

const CaseBlock& Case::block(const std::string& name) const {
  auto it = blocks.find(name);
  if (it == blocks.end()) throw ConfigError(file + ": block '" + name + "' is not declared by case kind '" + kind + "'");
  return it->second;
}

bool Case::has(const std::string& name) const {
  auto it = blocks.find(name);
  return it != blocks.end() && it->second.present;
}

fs::path Case::resolve_path(const std::string& p) const {
  fs::path path(p);
  if (path.is_absolute()) return path;
  // Relative to the case file's folder first; else relative to the working dir.
  const fs::path beside = fs::path(file).parent_path() / path;
  if (fs::exists(beside)) return beside;
  return path;
}

namespace {

ParamSchema case_block_schema(const std::string& default_name) {
  ParamSchema s;
  s.add_string("name", default_name).with_doc("case name; outputs go to out/<name>/ by default");
  s.add_string("kind", std::string("airfoil")).with_doc("case kind (rotorflow describe case/KIND)");
  s.add_string("description").with_doc("free text");
  return s;
}

// Deepest block nesting accepted in a case file. Case files nest three or four
// levels; Boost's JSON parser and every walk of a ptree recurse per level, so
// ~100 000 levels would overflow the stack (issue 18, class 1).
constexpr int kMaxNesting = 64;
constexpr int kMaxIncludeDepth = 16;

std::string strip_bom(std::string text) {
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF)
    text.erase(0, 3);
  return text;
}

int line_of(const std::string& text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

void refuse_nul(const std::string& file, const std::string& text) {
  // Boost's parsers read lines as C strings: a NUL would silently cut a line.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw ConfigError(file + ":" + std::to_string(line_of(text, nul)) +
                      ": NUL byte in the case file (a binary file, or a corrupted one?)");
}

bool inside(const fs::path& p, const fs::path& root) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q)
    if (q == p.end() || *q != *r) return false;
  return true;
}

// INFO text with `#include "FILE"` lines replaced by the file's text. Includes
// are resolved against the including file's folder and restricted to the case
// file's folder tree (`root`); a file outside it is refused without being read,
// so nothing of it is echoed (issue 18, class 10).
std::string read_info_text(const fs::path& file, const fs::path& root, const std::string& case_file, int depth) {
  std::string text = strip_bom(read_input_file(file, depth == 0 ? "the case file" : "included file"));
  refuse_nul(file.string(), text);
  std::string out;
  std::istringstream is(text);
  std::string line;
  int line_no = 0;
  while (std::getline(is, line)) {
    ++line_no;
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line.compare(b, 8, "#include") != 0) {
      out += line;
      out += '\n';
      continue;
    }
    const std::string where = file.string() + ":" + std::to_string(line_no);
    std::string target = line.substr(b + 8);
    const auto q0 = target.find('"'), q1 = target.rfind('"');
    if (q0 == std::string::npos || q1 == q0) throw ConfigError(where + ": expected #include \"FILE\"");
    target = target.substr(q0 + 1, q1 - q0 - 1);
    if (depth + 1 > kMaxIncludeDepth)
      throw ConfigError(where + ": includes nested deeper than " + std::to_string(kMaxIncludeDepth) +
                        " levels (a recursive include?)");
    fs::path inc = fs::path(target).is_absolute() ? fs::path(target) : file.parent_path() / target;
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(inc, ec);
    if (ec || !inside(canon, root))
      throw ConfigError(where + ": #include \"" + target + "\" is outside the case file's folder " + root.string() +
                        "; includes are restricted to that folder and its subfolders");
    out += read_info_text(canon, root, case_file, depth + 1);
  }
  return out;
}

// Nesting depth of INFO (braces) or JSON (braces and brackets), outside quoted strings.
// INFO text is scanned as written (before normalize_info), so the line number
// is the file's: ';' starting a line is a comment, quotes end at the line end.
void refuse_deep_nesting(const std::string& file, const std::string& text, bool json) {
  int depth = 0;
  bool in_quote = false, in_comment = false, line_has_content = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' && !json) {
      in_quote = in_comment = line_has_content = false;
      continue;
    }
    if (in_comment) continue;
    if (in_quote) {
      if (c == '\\') ++i;
      else if (c == '"') in_quote = false;
      continue;
    }
    if (!json) {  // as normalize_info reads it
      if (c == ';') {
        in_comment = !line_has_content;
        line_has_content = false;
        continue;
      }
      line_has_content = c == '{' || c == '}' ? false : line_has_content || (c != ' ' && c != '\t' && c != '\r');
    }
    if (c == '"') in_quote = true;
    else if (c == '{' || (json && c == '[')) {
      if (++depth > kMaxNesting)
        throw ConfigError(file + ":" + std::to_string(line_of(text, i)) + ": blocks nested deeper than " +
                          std::to_string(kMaxNesting) + " levels");
    } else if (c == '}' || (json && c == ']')) {
      --depth;
    }
  }
}

pt::ptree read_tree(const std::string& file) {
  const bool json = fs::path(file).extension() == ".json";
  std::string text;
  try {
    if (json) {
      text = strip_bom(read_input_file(file, "the case file"));
      refuse_nul(file, text);
    } else {
      std::error_code ec;
      fs::path root = fs::weakly_canonical(fs::absolute(file).parent_path(), ec);
      if (ec) root = fs::absolute(file).parent_path();
      text = read_info_text(file, root, file, 0);
    }
  } catch (const IoError& e) {
    throw ConfigError(e.what());
  }
  refuse_deep_nesting(file, text, json);
  if (!json) text = normalize_info(text);
  pt::ptree tree;
  try {
    std::istringstream is(text);
    if (json) pt::read_json(is, tree);
    else pt::read_info(is, tree);
  } catch (const pt::file_parser_error& e) {
    // Line numbers of the normalised INFO text can differ from the file's when
    // one-line blocks were split; say so rather than mislead.
    throw ConfigError(file + ": cannot parse " + (json ? "JSON" : "INFO") + ": " + e.message() +
                      (json ? " at line " + std::to_string(e.line()) : ""));
  }
  return tree;
}

void apply_overrides(pt::ptree& tree, const std::vector<std::string>& overrides, const std::string& file,
                     Diagnostics& diag) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      diag.add(file + ": --set " + o, "expected key.path=value");
      continue;
    }
    const std::string key = o.substr(0, eq);
    const std::string value = o.substr(eq + 1);
    if (key.find('.') == std::string::npos) {
      diag.add(file + ": --set " + o, "expected block.key=value (a key inside a block)");
      continue;
    }
    // Every part of the path names a key: "flow.", ".mach", "flow..mach" do not.
    if (key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos) {
      diag.add(file + ": --set " + o, "expected block.key=value, got an empty key in '" + key + "'");
      continue;
    }
    if (std::count(key.begin(), key.end(), '.') >= kMaxNesting) {
      diag.add(file + ": --set " + o, "key path nested deeper than " + std::to_string(kMaxNesting) + " levels");
      continue;
    }
    if (value.find('\0') != std::string::npos) {
      diag.add(file + ": --set " + o, "NUL byte in the value");
      continue;
    }
    tree.put(pt::ptree::path_type(key, '.'), value);
  }
}

// Parameters declared with unit "file" or "folder" name inputs beside the case
// file: `check` finds a missing or unreadable one (a FIFO, a directory given
// as a grid) instead of the run, after it has started (issue 18, class 4).
void check_input_files(const Case& c, const ParamSchema& schema, const Params& params, const std::string& block,
                       const std::string& label, Diagnostics& diag) {
  for (const auto& spec : schema.specs()) {
    if ((spec.unit != "file" && spec.unit != "folder") || !params.has(spec.name)) continue;
    const auto* value = std::get_if<std::string>(&params.values().at(spec.name));
    if (!value || value->empty()) continue;
    const std::string where = c.file + ": " + block + "." + spec.name + (label.empty() ? "" : " (" + label + ")");
    const fs::path p = c.resolve_path(*value);
    if (spec.unit == "folder") {
      std::error_code ec;
      if (!fs::is_directory(p, ec)) diag.add(where, "'" + *value + "' is not a folder (" + p.string() + ")");
      continue;
    }
    try {
      require_regular_file(p, "file");
    } catch (const IoError& e) {
      diag.add(where, e.what());
    }
  }
}

}  // namespace

Case load_case(const std::string& file, const std::vector<std::string>& overrides,
               const CaseKindTable& table, const Registry& registry) {
  Case c;
  c.file = file;
  c.tree = read_tree(file);
  Diagnostics diag;
  apply_overrides(c.tree, overrides, file, diag);

  // Top-level blocks appear once each.
  std::set<std::string> seen;
  for (const auto& [key, node] : c.tree) {
    if (!seen.insert(key).second) diag.add(file + ": " + key, "block '" + key + "' is given more than once");
  }

  const pt::ptree empty;
  const auto case_node = c.tree.get_child_optional("case");
  const Params case_params =
      case_block_schema(fs::path(file).stem().string()).apply(case_node ? *case_node : empty, file, "case", "", diag);
  c.name = case_params.has("name") ? case_params.text("name") : fs::path(file).stem().string();
  c.kind = case_params.has("kind") ? case_params.text("kind") : "airfoil";

  const CaseKind* kind = nullptr;
  try {
    kind = &table.get(c.kind);
  } catch (const ConfigError& e) {
    diag.add(file + ": case.kind", e.what());
    diag.throw_if_any();
  }

  std::vector<std::string> block_names{"case"};
  for (const auto& b : kind->blocks) block_names.push_back(b.name);
  for (const auto& [key, node] : c.tree) {
    if (std::find(block_names.begin(), block_names.end(), key) == block_names.end())
      diag.add(file + ": " + key, "unknown block '" + key + "' for case kind '" + c.kind + "'." +
                                      did_you_mean(key, block_names) + " Allowed: " + join(block_names, ", "));
  }

  for (const auto& spec : kind->blocks) {
    CaseBlock block;
    const auto node = c.tree.get_child_optional(spec.name);
    block.present = static_cast<bool>(node);
    if (node) block.raw = *node;
    if (!node && spec.required) {
      diag.add(file + ": " + spec.name, "missing required block '" + spec.name + "'" +
                                            (spec.doc.empty() ? "" : " (" + spec.doc + ")"));
      c.blocks[spec.name] = std::move(block);
      continue;
    }
    const pt::ptree& n = node ? *node : empty;
    if (!spec.plugin_kind.empty()) {
      block.plugin = n.get<std::string>("plugin", spec.default_plugin);
      if (block.plugin.empty()) {
        const auto available = registry.names(spec.plugin_kind);
        diag.add(file + ": " + spec.name, "missing key 'plugin' (a " + spec.plugin_kind +
                                              " plugin; available: " + join(available, ", ") + ")");
      } else if (const RegistryEntry* entry = registry.find(spec.plugin_kind, block.plugin)) {
        ParamSchema schema = entry->schema;
        schema.allow_key("plugin");
        block.params = schema.apply(n, file, spec.name, block.plugin, diag);
        check_input_files(c, schema, block.params, spec.name, block.plugin, diag);
      } else {
        const auto available = registry.names(spec.plugin_kind);
        diag.add(file + ": " + spec.name + ".plugin",
                 "unknown " + spec.plugin_kind + " plugin '" + block.plugin + "'." +
                     did_you_mean(block.plugin, available) +
                     " available: " + (available.empty() ? "(none found)" : join(available, ", ")) +
                     (registry.search_description().empty() ? "" : "; " + registry.search_description()));
      }
    } else {
      ParamSchema schema = spec.schema;
      if (!spec.discriminator.empty()) {
        std::string variant = n.get<std::string>(spec.discriminator, "");
        if (variant.empty()) {
          if (const ParamSpec* d = spec.schema.find(spec.discriminator); d && d->default_value)
            variant = format_value(*d->default_value);
        }
        auto it = spec.variants.find(variant);
        const ParamSpec* d = spec.schema.find(spec.discriminator);
        const bool keyless_choice = d && d->type == ParamType::Choice &&
                                    std::find(d->choices.begin(), d->choices.end(), variant) != d->choices.end();
        if (it != spec.variants.end()) {
          schema.merge(it->second);
        } else if (keyless_choice) {
          // A declared value without a variant of its own (motion { type none }):
          // only the common keys apply; the schema reports anything else.
        } else {
          std::vector<std::string> names;
          for (const auto& [k, v] : spec.variants) names.push_back(k);
          diag.add(file + ": " + spec.name + "." + spec.discriminator,
                   variant.empty() ? "missing key '" + spec.discriminator + "' (one of " + join(names, ", ") + ")"
                                   : "'" + variant + "' is not a valid " + spec.discriminator + "." +
                                         did_you_mean(variant, names) + " Expected one of " + join(names, ", "));
          // Still check the common keys, without reporting the variant's keys as unknown.
          for (const auto& [k, v] : spec.variants)
            for (const auto& s : v.specs()) schema.allow_key(s.name);
        }
        if (!spec.schema.find(spec.discriminator)) schema.allow_key(spec.discriminator);
      }
      block.params = schema.apply(n, file, spec.name, "", diag);
      check_input_files(c, schema, block.params, spec.name, "", diag);
      if (!spec.discriminator.empty() && !block.params.has(spec.discriminator)) {
        const std::string v = n.get<std::string>(spec.discriminator, "");
        if (!v.empty()) block.params.set(spec.discriminator, v);
      }
    }
    c.blocks[spec.name] = std::move(block);
  }
  diag.throw_if_any();
  if (kind->validate) kind->validate(c);
  if (kind->validate_plugins) kind->validate_plugins(c, registry);
  return c;
}

}  // namespace rotorflow
