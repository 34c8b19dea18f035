#include "rotorflow/sdk/params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include <boost/property_tree/info_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include "rotorflow/sdk/errors.hpp"
#include "rotorflow/sdk/strings.hpp"

namespace rotorflow {
namespace pt = boost::property_tree;

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "integer";
    case ParamType::Real: return "real";
    case ParamType::String: return "string";
    case ParamType::Choice: return "choice";
    case ParamType::RealList: return "list of reals";
  }
  return "?";
}

namespace {

// The range an integer parameter is held in unless its spec declares wider
// bounds (models keep counts in `int`); checked by ParamSpec::check.
constexpr double kIntParamMin = -2147483648.0;
constexpr double kIntParamMax = 2147483647.0;

std::string format_real(double x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool parse_real(const std::string& text, double& out) {
  const std::string s = trim(text);
  if (s.empty()) return false;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (*first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, out);
  return ec == std::errc{} && ptr == last && std::isfinite(out);
}

enum class IntParse { Ok, NotInteger, Overflow };

// Integers are parsed as 64 bits; a literal beyond that is reported as such
// rather than as "not an integer".
IntParse parse_int(const std::string& text, long long& out) {
  const std::string s = trim(text);
  if (s.empty()) return IntParse::NotInteger;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (*first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, out);
  if (ptr != last) return IntParse::NotInteger;
  if (ec == std::errc::result_out_of_range) return IntParse::Overflow;
  return ec == std::errc{} ? IntParse::Ok : IntParse::NotInteger;
}

bool parse_bool(const std::string& text, bool& out) {
  const std::string s = trim(text);
  if (s == "true" || s == "yes" || s == "on" || s == "1") return out = true, true;
  if (s == "false" || s == "no" || s == "off" || s == "0") return out = false, true;
  return false;
}

bool parse_real_list(const std::string& text, std::vector<double>& out) {
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream is(s);
  std::string tok;
  out.clear();
  while (is >> tok) {
    double x;
    if (!parse_real(tok, x)) return false;
    out.push_back(x);
  }
  return !out.empty();
}

// Leaves of a ptree as dotted paths; blocks with both a value and children
// report the value at the block path too.
void flatten(const pt::ptree& node, const std::string& prefix,
             std::vector<std::pair<std::string, const pt::ptree*>>& out) {
  for (const auto& [key, child] : node) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const bool json_array = !child.empty() && std::all_of(child.begin(), child.end(), [](const auto& kv) {
      return kv.first.empty() && kv.second.empty();
    });
    if (child.empty() || json_array) {
      out.emplace_back(path, &child);
    } else {
      if (!trim(child.data()).empty()) out.emplace_back(path, &child);
      flatten(child, path, out);
    }
  }
}

}  // namespace

std::string format_value(const ParamValue& v) {
  struct V {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double x) const { return format_real(x); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& l) const {
      std::string out;
      for (std::size_t i = 0; i < l.size(); ++i) out += (i ? " " : "") + format_real(l[i]);
      return out;
    }
  };
  return std::visit(V{}, v);
}

// ---- ParamSpec --------------------------------------------------------------

ParamSpec& ParamSpec::range(double lo, double hi, bool lo_incl, bool hi_incl) {
  min = lo;
  max = hi;
  min_inclusive = lo_incl;
  max_inclusive = hi_incl;
  return *this;
}
ParamSpec& ParamSpec::at_least(double lo, bool incl) {
  min = lo;
  min_inclusive = incl;
  return *this;
}
ParamSpec& ParamSpec::at_most(double hi, bool incl) {
  max = hi;
  max_inclusive = incl;
  return *this;
}
ParamSpec& ParamSpec::with_unit(std::string u) {
  unit = std::move(u);
  return *this;
}
ParamSpec& ParamSpec::with_doc(std::string d) {
  doc = std::move(d);
  return *this;
}
ParamSpec& ParamSpec::make_required() {
  required = true;
  default_value.reset();
  return *this;
}

std::string ParamSpec::constraint_text() const {
  if (type == ParamType::Choice) return "one of " + join(choices, ", ");
  const std::string& n = name.substr(name.rfind('.') == std::string::npos ? 0 : name.rfind('.') + 1);
  if (min && max)
    return format_real(*min) + (min_inclusive ? " <= " : " < ") + n +
           (max_inclusive ? " <= " : " < ") + format_real(*max);
  if (min) return n + (min_inclusive ? " >= " : " > ") + format_real(*min);
  if (max) return n + (max_inclusive ? " <= " : " < ") + format_real(*max);
  return {};
}

std::string ParamSpec::check(const ParamValue& v) const {
  if (type == ParamType::Choice) {
    const auto& s = std::get<std::string>(v);
    if (std::find(choices.begin(), choices.end(), s) == choices.end()) return constraint_text();
    return {};
  }
  auto in_range = [&](double x) {
    if (min && (min_inclusive ? x < *min : x <= *min)) return false;
    if (max && (max_inclusive ? x > *max : x >= *max)) return false;
    return true;
  };
  if (const auto* d = std::get_if<double>(&v)) return in_range(*d) ? "" : constraint_text();
  if (const auto* i = std::get_if<long long>(&v)) {
    if (!in_range(static_cast<double>(*i))) return constraint_text();
    // Models hold counts in `int`: an integer is limited to the 32-bit range
    // unless its spec declares wider bounds, so nothing truncates it later
    // (2147483648 iterations would otherwise run 0).
    // (The declared bounds, already checked, narrow the range when inside it.)
    const double lo = min ? *min : kIntParamMin;
    const double hi = max ? *max : kIntParamMax;
    const double x = static_cast<double>(*i);
    if (x < lo || x > hi)
      return format_real(lo) + " <= " + name.substr(name.rfind('.') == std::string::npos ? 0 : name.rfind('.') + 1) +
             " <= " + format_real(hi) + " (the range of a 32-bit integer parameter)";
    return {};
  }
  if (const auto* l = std::get_if<std::vector<double>>(&v)) {
    for (double x : *l)
      if (!in_range(x)) return "each entry: " + constraint_text();
  }
  return {};
}

// ---- Diagnostics ------------------------------------------------------------

void Diagnostics::add(const std::string& where, const std::string& message) {
  problems.push_back(where + ": " + message);
}

void Diagnostics::throw_if_any() const {
  if (problems.empty()) return;
  // 200 000 unknown keys must not print 58 MB: the first problems, then a count.
  constexpr std::size_t kShown = 20;
  if (problems.size() <= kShown) throw ConfigError(join(problems, "\n"));
  std::vector<std::string> shown(problems.begin(), problems.begin() + kShown);
  shown.push_back("... and " + std::to_string(problems.size() - kShown) + " more problems (" +
                  std::to_string(problems.size()) + " in total; the first " + std::to_string(kShown) + " are shown)");
  throw ConfigError(join(shown, "\n"));
}

// ---- Params -----------------------------------------------------------------

const ParamValue& Params::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw ConfigError("parameter '" + name + "' has no value");
  return it->second;
}

double Params::real(const std::string& name) const {
  const ParamValue& v = at(name);
  if (const auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  throw ConfigError("parameter '" + name + "' is not a real");
}
long long Params::integer(const std::string& name) const {
  if (const auto* i = std::get_if<long long>(&at(name))) return *i;
  throw ConfigError("parameter '" + name + "' is not an integer");
}
bool Params::flag(const std::string& name) const {
  if (const auto* b = std::get_if<bool>(&at(name))) return *b;
  throw ConfigError("parameter '" + name + "' is not a bool");
}
const std::string& Params::text(const std::string& name) const {
  if (const auto* s = std::get_if<std::string>(&at(name))) return *s;
  throw ConfigError("parameter '" + name + "' is not a string");
}
const std::vector<double>& Params::reals(const std::string& name) const {
  if (const auto* l = std::get_if<std::vector<double>>(&at(name))) return *l;
  throw ConfigError("parameter '" + name + "' is not a list of reals");
}

// ---- ParamSchema ------------------------------------------------------------

ParamSpec& ParamSchema::add(ParamSpec spec) {
  for (auto& s : specs_)
    if (s.name == spec.name) {
      s = std::move(spec);  // a variant overriding a common default
      return s;
    }
  specs_.push_back(std::move(spec));
  return specs_.back();
}

ParamSpec& ParamSchema::add_bool(const std::string& name, std::optional<bool> def) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Bool;
  if (def) s.default_value = *def;
  return add(std::move(s));
}
ParamSpec& ParamSchema::add_int(const std::string& name, std::optional<long long> def) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Int;
  if (def) s.default_value = *def;
  return add(std::move(s));
}
ParamSpec& ParamSchema::add_real(const std::string& name, std::optional<double> def) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Real;
  if (def) s.default_value = *def;
  return add(std::move(s));
}
ParamSpec& ParamSchema::add_string(const std::string& name, std::optional<std::string> def) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::String;
  if (def) s.default_value = *def;
  return add(std::move(s));
}
ParamSpec& ParamSchema::add_choice(const std::string& name, std::vector<std::string> choices,
                                   std::optional<std::string> def) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::Choice;
  s.choices = std::move(choices);
  if (def) s.default_value = *def;
  return add(std::move(s));
}
ParamSpec& ParamSchema::add_real_list(const std::string& name,
                                      std::optional<std::vector<double>> def) {
  ParamSpec s;
  s.name = name;
  s.type = ParamType::RealList;
  if (def) s.default_value = *def;
  return add(std::move(s));
}

void ParamSchema::merge(const ParamSchema& other) {
  for (const auto& s : other.specs_) add(s);
  for (const auto& a : other.allowed_) allowed_.push_back(a);
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> ParamSchema::names() const {
  std::vector<std::string> out;
  for (const auto& s : specs_) out.push_back(s.name);
  return out;
}

Params ParamSchema::apply(const pt::ptree& node, const std::string& file, const std::string& block,
                          const std::string& label, Diagnostics& diag) const {
  auto where = [&](const std::string& key) {
    std::string w = file + ": " + block;
    if (!key.empty()) w += (block.empty() ? "" : ".") + key;
    if (!label.empty()) w += " (" + label + ")";
    return w;
  };
  Params params;
  std::vector<std::pair<std::string, const pt::ptree*>> leaves;
  flatten(node, "", leaves);
  std::vector<std::string> seen;
  std::vector<std::string> seen_allowed;
  for (const auto& [key, child] : leaves) {
    if (std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end()) {
      // Keys a caller handles (`plugin`) are read first-wins: twice is an error too.
      if (std::find(seen_allowed.begin(), seen_allowed.end(), key) != seen_allowed.end())
        diag.add(where(key), "parameter '" + key + "' is given more than once");
      seen_allowed.push_back(key);
      continue;
    }
    const ParamSpec* spec = find(key);
    if (!spec) {
      diag.add(where(key), "unknown parameter '" + key + "'." + did_you_mean(key, names()) +
                               " Allowed: " + join(names(), ", "));
      continue;
    }
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      diag.add(where(key), "parameter '" + key + "' is given more than once");
      continue;
    }
    seen.push_back(key);
    std::string text = trim(child->data());
    if (text.empty() && !child->empty()) {  // a JSON array of numbers
      for (const auto& kv : *child) text += (text.empty() ? "" : " ") + trim(kv.second.data());
    }
    ParamValue value;
    bool ok = true;
    switch (spec->type) {
      case ParamType::Bool: {
        bool b = false;  // read below also when the text is not a bool
        ok = parse_bool(text, b);
        value = b;
        break;
      }
      case ParamType::Int: {
        long long i = 0;
        const IntParse r = parse_int(text, i);
        if (r == IntParse::Overflow) {
          diag.add(where(key), "'" + text + "' is beyond the 64-bit integer range" +
                                   (spec->constraint_text().empty() ? "" : "; expected " + spec->constraint_text()));
          continue;
        }
        ok = r == IntParse::Ok;
        value = i;
        break;
      }
      case ParamType::Real: {
        double d = 0.0;
        ok = parse_real(text, d);
        value = d;
        break;
      }
      case ParamType::String:
      case ParamType::Choice:
        ok = !text.empty();
        value = text;
        break;
      case ParamType::RealList: {
        std::vector<double> l;
        ok = parse_real_list(text, l);
        value = l;
        break;
      }
    }
    if (!ok) {
      diag.add(where(key), "'" + text + "' is not a valid " + to_string(spec->type) +
                               (spec->type == ParamType::Bool ? " (true or false)" : ""));
      continue;
    }
    if (const std::string bad = spec->check(value); !bad.empty()) {
      std::string msg = "parameter '" + key + "' = " + text + " violates " + bad;
      if (spec->type == ParamType::Choice) {
        msg = "'" + text + "' is not allowed; expected " + bad + "." +
              did_you_mean(text, spec->choices);
      }
      if (!spec->unit.empty() && spec->unit != "-") msg += " (" + spec->unit + ")";
      diag.add(where(key), msg);
      continue;
    }
    params.set(key, std::move(value));
  }
  for (const auto& spec : specs_) {
    if (std::find(seen.begin(), seen.end(), spec.name) != seen.end()) continue;
    if (spec.required) {
      diag.add(where(spec.name), "missing required parameter '" + spec.name + "' (" +
                                     to_string(spec.type) +
                                     (spec.constraint_text().empty() ? "" : ", " + spec.constraint_text()) +
                                     (spec.doc.empty() ? "" : ": " + spec.doc) + ")");
    } else if (spec.default_value && !params.has(spec.name)) {
      params.set(spec.name, *spec.default_value);
    }
  }
  return params;
}

std::string ParamSchema::describe() const {
  std::ostringstream os;
  for (const auto& s : specs_) {
    os << "  " << s.name << "  (" << to_string(s.type);
    if (!s.unit.empty()) os << ", " << s.unit;
    os << ")";
    if (s.required) os << "  required";
    else if (s.default_value) os << "  default " << format_value(*s.default_value);
    else os << "  optional";
    if (const std::string c = s.constraint_text(); !c.empty()) os << "  [" << c << "]";
    os << "\n";
    if (!s.doc.empty()) os << "      " << s.doc << "\n";
  }
  return os.str();
}

std::string normalize_info(const std::string& text) {
  // DESIGN.md §4 writes blocks on one line, `flux { plugin roe; limiter koren }`,
  // and comments as lines starting with ';'. Boost's INFO parser takes ';' as a
  // comment anywhere, so mid-line ';' become line breaks here, and braces get
  // lines of their own; quoted strings are left alone.
  std::string out;
  bool in_quote = false, line_has_content = false, in_comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      in_comment = false;
      in_quote = false;
      line_has_content = false;
      out += c;
      continue;
    }
    if (in_comment) continue;
    if (in_quote) {
      out += c;
      if (c == '"' && text[i - 1] != '\\') in_quote = false;
      continue;
    }
    if (c == '"') {
      in_quote = true;
      line_has_content = true;
      out += c;
    } else if (c == ';') {
      if (line_has_content) {
        out += '\n';
        line_has_content = false;
      } else {
        in_comment = true;
      }
    } else if (c == '{' || c == '}') {
      out += '\n';
      out += c;
      out += '\n';
      line_has_content = false;
    } else {
      if (c != ' ' && c != '\t' && c != '\r') line_has_content = true;
      out += c;
    }
  }
  return out;
}

pt::ptree parse_info_string(const std::string& text) {
  std::istringstream is(normalize_info(text));
  pt::ptree tree;
  try {
    pt::read_info(is, tree);
  } catch (const pt::ptree_error& e) {
    throw ConfigError(std::string("cannot parse parameters '") + text + "': " + e.what());
  }
  return tree;
}

Params params_from_info(const ParamSchema& schema, const std::string& text, const std::string& label) {
  Diagnostics diag;
  Params p = schema.apply(parse_info_string(text), "(string)", "", label, diag);
  diag.throw_if_any();
  return p;
}

}  // namespace rotorflow
