#include "tirewear/io/sweep_file.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <sstream>
#include <tuple>
#include <variant>

#include "tirewear/io/errors.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/toml_text.h"

namespace tirewear::io {
namespace {

/// "a string", "an integer", ...
std::string WithArticle(const std::string& type_name) {
  return (type_name.front() == 'i' ? "an " : "a ") + type_name;
}

/// One swept key as written in [sweep.values].
struct Entry {
  std::string key;                      ///< dotted scenario key
  const toml::array* values = nullptr;  ///< its list (checked non-empty, scalars only)
  int line = 0;                         ///< line of the list in the sweep file
  int column = 0;
};

/// Flattens [sweep.values]: quoted keys ("rig.load_n") and TOML dotted keys (rig.load_n,
/// which toml++ stores as nested tables) give the same entry.
void Flatten(const toml::table& t, const std::string& prefix, std::vector<Entry>& out) {
  for (const auto& [k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = v.as_table()) {
      Flatten(*sub, key, out);
      continue;
    }
    out.push_back({key, v.as_array(), LineOf(v), static_cast<int>(v.source().begin.column)});
  }
}

/// One component of a dotted key: "phase[0]" -> {"phase", 0}; "rig" -> {"rig", none}.
struct Component {
  std::string name;
  std::optional<std::size_t> index;
};

std::vector<Component> SplitKey(const std::string& source, int line, const std::string& key) {
  std::vector<Component> out;
  std::size_t start = 0;
  const auto bad = [&] {
    return InputError(source, line, key,
                      "expected a dotted scenario key such as \"rig.load_n\" or "
                      "\"phase[0].duration_s\"");
  };
  while (true) {
    const std::size_t dot = key.find('.', start);
    std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    Component c;
    const std::size_t open = part.find('[');
    if (open != std::string::npos) {
      if (part.back() != ']' || open + 2 > part.size() - 1) throw bad();
      const std::string digits = part.substr(open + 1, part.size() - open - 2);
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6) {
        throw bad();
      }
      c.index = static_cast<std::size_t>(std::stoul(digits));
      part.resize(open);
    }
    if (part.empty()) throw bad();
    c.name = std::move(part);
    out.push_back(std::move(c));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (out.size() < 2) throw bad();
  return out;
}

/// The dotted name of the first n components, as the scenario reader writes it.
std::string Prefix(const std::vector<Component>& comps, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) s += ".";
    s += comps[i].name;
    if (comps[i].index) s += fmt::format("[{}]", *comps[i].index);
  }
  return s;
}

/// Sets `key` to a copy of `value` in `root`. Every section on the way must exist; the last
/// component may index an existing list ("rubber.hardness_shore_a[0]").
void SetKey(toml::table& root, const std::vector<Component>& comps, const toml::node& value,
            const std::string& source, int line, const std::string& key,
            bool create_sections = false) {
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < comps.size(); ++i) {
    const Component& c = comps[i];
    toml::node* n = t->get(c.name);
    const std::string where = Prefix(comps, i + 1);
    if (n == nullptr && create_sections && !c.index) {
      n = t->insert_or_assign(c.name, toml::table{}).first->second.as_table();
    }
    if (n == nullptr) {
      throw InputError(source, line, key,
                       fmt::format("no section [{}] in the scenario (a swept key must name a key "
                                   "of an existing section)",
                                   Prefix(comps, i + 1)));
    }
    if (c.index) {
      toml::array* arr = n->as_array();
      if (arr == nullptr || !arr->is_array_of_tables()) {
        throw InputError(source, line, key,
                         fmt::format("'{}' is not a list of [[{}]] tables", c.name, c.name));
      }
      if (*c.index >= arr->size()) {
        throw InputError(source, line, key,
                         fmt::format("no {}: the scenario has {} [[{}]] table{}", where,
                                     arr->size(), c.name, arr->size() == 1 ? "" : "s"));
      }
      n = arr->get(*c.index);
    }
    t = n->as_table();
    if (t == nullptr) {
      throw InputError(source, line, key,
                       fmt::format("'{}' is {}, not a section", where, WithArticle(TypeName(*n))));
    }
  }
  const Component& last = comps.back();
  auto assign = [&](auto&& put) {
    switch (value.type()) {
      case toml::node_type::integer:
        put(*value.as_integer());
        break;
      case toml::node_type::floating_point:
        put(*value.as_floating_point());
        break;
      case toml::node_type::boolean:
        put(*value.as_boolean());
        break;
      default:
        put(*value.as_string());
        break;
    }
  };
  if (!last.index) {
    assign([&](const auto& v) { t->insert_or_assign(last.name, v); });
    return;
  }
  toml::array* arr = t->get_as<toml::array>(last.name);
  if (arr == nullptr) {
    throw InputError(source, line, key,
                     fmt::format("'{}' is not a list in the scenario",
                                 Prefix(comps, comps.size() - 1) + "." + last.name));
  }
  if (*last.index >= arr->size()) {
    throw InputError(
        source, line, key,
        fmt::format("index {} is past the end of a list of {}", *last.index, arr->size()));
  }
  assign([&](const auto& v) {
    arr->replace(arr->cbegin() + static_cast<std::ptrdiff_t>(*last.index), v);
  });
}

/// The sections of a sweep file beside [sweep] laid over its base scenario key by key (a
/// section the base lacks, or a non-table value, replaces it whole): how sweep.base composes.
void LayOver(toml::table& base, const toml::table& sweep_file) {
  for (const auto& [k, v] : sweep_file) {
    if (k.str() == "sweep") continue;
    auto* into = base.get_as<toml::table>(k.str());
    const auto* from = v.as_table();
    if (into != nullptr && from != nullptr) {
      for (const auto& [kk, vv] : *from) into->insert_or_assign(kk, vv);
    } else {
      base.insert_or_assign(k, v);
    }
  }
}

std::string Printed(const toml::node& v) {
  switch (v.type()) {
    case toml::node_type::integer:
      return fmt::format("{}", v.as_integer()->get());
    case toml::node_type::floating_point:
      return fmt::format("{}", v.as_floating_point()->get());
    case toml::node_type::boolean:
      return v.as_boolean()->get() ? "true" : "false";
    default:
      return v.as_string()->get();
  }
}

std::string Serialize(const toml::table& t) {
  std::ostringstream os;
  os << t;
  return os.str();
}

/// The scenario reader's key for a swept key (an index on the last component dropped).
std::string ReaderKey(const std::vector<Component>& comps) {
  return Prefix(comps, comps.size() - 1) + "." + comps.back().name;
}

/// Applies the key (with its first value) to the scenario and parses it: a key the reader does
/// not know gets the reader's own "unknown key" error, at the line of the sweep file. Any other
/// error (an out-of-range value, say) belongs to the case and is reported when it runs.
void CheckKeyIsKnown(const toml::table& base, const Entry& e, const std::vector<Component>& comps,
                     const std::string& source, const std::string& base_dir) {
  toml::table t = base;
  SetKey(t, comps, *e.values->get(0), source, e.line, e.key);
  const std::string reader_key = ReaderKey(comps);
  try {
    ParseScenario(Serialize(t), source, base_dir);
  } catch (const InputError& err) {
    const std::string msg = err.what();
    if (msg.find("key '" + reader_key + "': unknown key") != std::string::npos) {
      throw InputError(source, e.line, e.key,
                       "unknown key (the scenario has no such key; swept in [sweep.values])");
    }
    // A key that the scenario's rig or models do not use (or its whole section): sweeping it
    // would give identical cases.
    const std::string section = reader_key.substr(0, reader_key.find_first_of(".["));
    for (const std::string& k : {reader_key, section}) {
      const std::string marker = "key '" + k + "': not used";
      const std::size_t at = msg.find(marker);
      if (at != std::string::npos) {
        throw InputError(source, e.line, e.key,
                         msg.substr(at + marker.size() - std::string("not used").size()) +
                             "; swept in [sweep.values]");
      }
    }
  }
}

/// Phase names that a run reports (report = true, the default), from the scenario table.
std::vector<std::string> ReportedPhases(const toml::table& root) {
  std::vector<std::string> out;
  const toml::array* phases = root.get_as<toml::array>("phase");
  if (phases == nullptr) return out;
  for (const auto& p : *phases) {
    const toml::table* t = p.as_table();
    if (t == nullptr) continue;
    const auto* name = t->get_as<std::string>("name");
    const auto* report = t->get_as<bool>("report");
    if (name != nullptr && (report == nullptr || report->get())) out.push_back(name->get());
  }
  return out;
}

bool IsFigure(const std::string& figure, const std::vector<std::string>& phases,
              bool has_projection) {
  const std::size_t dot = figure.rfind('.');
  if (dot == std::string::npos) return false;
  const std::string owner = figure.substr(0, dot), field = figure.substr(dot + 1);
  const auto in = [&](const auto& list) {
    return std::find(list.begin(), list.end(), field) != list.end();
  };
  if ((owner == "total" || std::find(phases.begin(), phases.end(), owner) != phases.end()) &&
      in(kSweepPhaseFigures)) {
    return true;
  }
  if (owner == "lateral_wear" && in(kSweepLateralWearFigures)) return true;
  if (owner == "abrasion_figures" && in(kSweepAbrasionFigures)) return true;
  return owner == "projection" && has_projection &&
         (in(kSweepProjectionFigures) || in(kSweepProjectionSpreadFigures));
}

void CheckFigure(const toml::table& root, const std::string& figure, const std::string& source,
                 int line, const std::string& key = "sweep.figure") {
  const std::vector<std::string> phases = ReportedPhases(root);
  const bool has_projection = root.get_as<toml::table>("projection") != nullptr;
  if (IsFigure(figure, phases, has_projection)) return;
  // Every rig also reports each wheel's figures as "WHEEL.OWNER.FIELD" (sim/figures.h); the
  // wheel names are the rig's and are not checked here.
  const std::size_t first_dot = figure.find('.');
  if (first_dot != std::string::npos &&
      IsFigure(figure.substr(first_dot + 1), phases, has_projection)) {
    return;
  }
  std::string owners = "total";
  for (const auto& p : phases) owners += ", " + p;
  std::string fields;
  for (const auto f : kSweepPhaseFigures) fields += (fields.empty() ? "" : ", ") + std::string(f);
  std::string what = fmt::format(
      "unknown figure \"{}\": expected OWNER.FIELD with OWNER one of {} and FIELD one of {}",
      figure, owners, fields);
  if (has_projection) {
    std::string pf;
    for (const auto f : kSweepProjectionFigures) pf += (pf.empty() ? "" : ", ") + std::string(f);
    for (const auto f : kSweepProjectionSpreadFigures) pf += ", " + std::string(f);
    what += fmt::format(", or projection.FIELD with FIELD one of {}", pf);
  }
  throw InputError(source, line, key, what);
}

std::string ChoiceOf(const toml::table& sweep, const std::string& key,
                     std::initializer_list<const char*> options, const std::string& fallback,
                     const std::string& source) {
  const toml::node* n = sweep.get(key);
  if (n == nullptr) return fallback;
  std::string names;
  for (const char* o : options) names += (names.empty() ? "" : ", ") + Quoted(o);
  const auto* s = n->as_string();
  if (s != nullptr) {
    for (const char* o : options) {
      if (s->get() == o) return o;
    }
  }
  throw InputError(source, LineOf(*n), "sweep." + key,
                   fmt::format("expected one of {}, got {}", names,
                               s ? Quoted(s->get()) : WithArticle(TypeName(*n))));
}

/// `msg` without its "file:line: " prefix.
std::string WithoutPlace(const std::string& msg, const std::string& source) {
  if (msg.rfind(source, 0) != 0) return msg;
  std::size_t i = source.size();
  if (i < msg.size() && msg[i] == ':') {
    ++i;
    while (i < msg.size() && msg[i] >= '0' && msg[i] <= '9') ++i;
  }
  if (msg.compare(i, 2, ": ") == 0) i += 2;
  return msg.substr(i);
}

/// A scenario that fails with the same error in every case, whatever the swept values, is
/// broken on its own: that is an error of the sweep file (with the file's own line).
void RefuseBrokenBase(std::string_view text, const std::string& source, const std::string& base_dir,
                      const SweepSpec& spec) {
  std::optional<InputError> base_error;
  try {
    ParseScenario(text, source, base_dir);
    return;
  } catch (const InputError& e) {
    base_error = e;
  }
  const std::string what = WithoutPlace(base_error->what(), source);
  for (const SweepCase& c : spec.cases) {
    try {
      ParseScenario(c.scenario_text, source, base_dir);
      return;  // this case is fine: the sweep repairs the base
    } catch (const InputError& e) {
      if (WithoutPlace(e.what(), source) != what) return;  // the swept values matter
    }
  }
  throw *base_error;
}

}  // namespace

SweepSpec ParseSweep(std::string_view text, const std::string& source) {
  const toml::table root = ParseToml(text, source);
  const toml::node* sweep_node = root.get("sweep");
  if (sweep_node == nullptr) {
    throw InputError(source, 0, "sweep",
                     "missing [sweep] table (mode, figure, goal and [sweep.values])");
  }
  const toml::table* sweep = sweep_node->as_table();
  if (sweep == nullptr) {
    throw InputError(
        source, LineOf(*sweep_node), "sweep",
        fmt::format("expected a table [sweep], got {}", WithArticle(TypeName(*sweep_node))));
  }
  for (const auto& [k, v] : *sweep) {
    const std::string key(k.str());
    if (key != "mode" && key != "figure" && key != "goal" && key != "values" && key != "base" &&
        key != "report_figures") {
      throw InputError(source, LineOf(v), "sweep." + key,
                       "unknown key (known keys: base, mode, figure, goal, values, "
                       "report_figures)");
    }
  }

  SweepSpec spec;
  spec.mode = ChoiceOf(*sweep, "mode", {"grid", "list"}, spec.mode, source);
  spec.goal = ChoiceOf(*sweep, "goal", {"min", "max"}, spec.goal, source);
  int figure_line = LineOf(*sweep);
  if (const toml::node* f = sweep->get("figure")) {
    const auto* s = f->as_string();
    if (s == nullptr) {
      throw InputError(source, LineOf(*f), "sweep.figure",
                       fmt::format("expected a string such as \"total.mass_loss_g\", got {}",
                                   WithArticle(TypeName(*f))));
    }
    spec.figure = s->get();
    figure_line = LineOf(*f);
  }

  const toml::node* values_node = sweep->get("values");
  if (values_node == nullptr) {
    throw InputError(source, LineOf(*sweep), "sweep.values",
                     "missing [sweep.values] table (\"section.key\" = [value, ...])");
  }
  const toml::table* values = values_node->as_table();
  if (values == nullptr) {
    throw InputError(source, LineOf(*values_node), "sweep.values",
                     fmt::format("expected a table [sweep.values], got {}",
                                 WithArticle(TypeName(*values_node))));
  }
  std::vector<Entry> entries;
  Flatten(*values, "", entries);
  if (entries.empty()) {
    throw InputError(source, LineOf(*values), "sweep.values",
                     "expected at least one swept key (\"section.key\" = [value, ...])");
  }
  // toml++ keeps keys sorted; the sweep keeps the order of the file.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });

  // Relative paths of the checks' parses resolve like those of ReadScenarioFile.
  const std::string base_dir = std::filesystem::path(source).parent_path().string();
  toml::table base;
  if (const toml::node* b = sweep->get("base")) {
    // sweep.base = "other.toml": the scenario is that file (relative to this one), with this
    // file's own sections laid over it key by key.
    const auto* path = b->as_string();
    if (path == nullptr) {
      throw InputError(source, LineOf(*b), "sweep.base", "expected a scenario file name");
    }
    const std::string file = (std::filesystem::path(base_dir) / path->get()).string();
    // The safe reader (a regular file within the TOML size limit); its errors name the base
    // file and the key sweep.base, a syntax error the base file's line.
    base = ParseToml(ReadScenarioText(file, "sweep.base"), file);
    LayOver(base, root);
  } else {
    base = root;
  }
  base.erase("sweep");
  std::vector<std::vector<Component>> comps;
  std::vector<std::string> reader_keys;
  for (const Entry& e : entries) {
    if (e.values == nullptr || e.values->empty()) {
      throw InputError(
          source, e.line, e.key,
          "expected a non-empty list of values to sweep (numbers, strings or "
          "booleans), got " +
              (e.values ? std::string("an empty list") : std::string("a single value")));
    }
    for (std::size_t i = 0; i < e.values->size(); ++i) {
      const toml::node& v = *e.values->get(i);
      const toml::node_type ty = v.type();
      if (ty != toml::node_type::integer && ty != toml::node_type::floating_point &&
          ty != toml::node_type::boolean && ty != toml::node_type::string) {
        throw InputError(source, LineOf(v), fmt::format("{}[{}]", e.key, i),
                         fmt::format("expected a number, a string or a boolean, got {}",
                                     WithArticle(TypeName(v))));
      }
    }
    comps.push_back(SplitKey(source, e.line, e.key));
    const std::string rk =
        ReaderKey(comps.back()) + (comps.back().back().index
                                       ? fmt::format("[{}]", *comps.back().back().index)
                                       : std::string());
    if (std::find(reader_keys.begin(), reader_keys.end(), rk) != reader_keys.end()) {
      throw InputError(source, e.line, e.key, "swept twice in [sweep.values]");
    }
    reader_keys.push_back(rk);
    if (rk == "scenario.name") {
      // Swept names form the cases' names (and paths): each one must be a safe name.
      for (std::size_t i = 0; i < e.values->size(); ++i) {
        const auto* name = e.values->get(i)->as_string();
        const std::string what = name ? PathNameProblem(name->get()) : std::string();
        if (!what.empty()) {
          throw InputError(source, LineOf(*e.values->get(i)), fmt::format("{}[{}]", e.key, i),
                           what);
        }
      }
    }
    CheckKeyIsKnown(base, e, comps.back(), source, base_dir);
    spec.keys.push_back(e.key);
  }

  // Case count and each key's stride.
  std::int64_t count = 1;
  if (spec.mode == "list") {
    count = static_cast<std::int64_t>(entries[0].values->size());
    for (const Entry& e : entries) {
      if (static_cast<std::int64_t>(e.values->size()) != count) {
        throw InputError(
            source, e.line, e.key,
            fmt::format("list mode needs lists of the same length: '{}' has {} "
                        "value{}, this one {}",
                        entries[0].key, count, count == 1 ? "" : "s", e.values->size()));
      }
    }
  } else {
    for (const Entry& e : entries) {
      count *= static_cast<std::int64_t>(e.values->size());
      if (count > kMaxSweepCases) break;
    }
  }
  if (count > kMaxSweepCases) {
    throw InputError(source, LineOf(*values), "sweep.values",
                     fmt::format("the sweep has more than {} cases", kMaxSweepCases));
  }
  CheckFigure(base, spec.figure, source, figure_line);
  if (const toml::node* rf = sweep->get("report_figures")) {
    const toml::array* list = rf->as_array();
    if (list == nullptr) {
      throw InputError(
          source, LineOf(*rf), "sweep.report_figures",
          fmt::format("expected a list of figure names, got {}", WithArticle(TypeName(*rf))));
    }
    for (const toml::node& f : *list) {
      const auto* name = f.as_string();
      if (name == nullptr) {
        throw InputError(source, LineOf(f), "sweep.report_figures",
                         fmt::format("expected a figure name (a string such as "
                                     "\"total.friction_energy_j\"), got {}",
                                     WithArticle(TypeName(f))));
      }
      CheckFigure(base, name->get(), source, LineOf(f), "sweep.report_figures");
      spec.report_figures.push_back(name->get());
    }
  }

  const toml::table* scenario_table = base.get_as<toml::table>("scenario");
  const auto* name_node = scenario_table ? scenario_table->get_as<std::string>("name") : nullptr;
  const std::string base_name = name_node ? name_node->get() : std::string("sweep");
  if (name_node != nullptr) {
    // The sweep's results folder is results/<name>: the name must be one path component.
    if (const std::string what = PathNameProblem(base_name); !what.empty()) {
      // The line in this file when the name is given here (the copied table keeps none).
      const toml::table* own = root.get_as<toml::table>("scenario");
      const toml::node* own_name = own ? own->get("name") : nullptr;
      throw InputError(source, own_name ? LineOf(*own_name) : 0, "scenario.name", what);
    }
  }
  spec.name = base_name;

  const int n = static_cast<int>(count);
  spec.cases.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    SweepCase c;
    c.index = i;
    toml::table t = base;
    // Grid: mixed-radix digits of i, the last key the fastest.
    std::vector<std::size_t> pick(entries.size(), static_cast<std::size_t>(i));
    if (spec.mode == "grid") {
      std::size_t rest = static_cast<std::size_t>(i);
      for (std::size_t k = entries.size(); k-- > 0;) {
        pick[k] = rest % entries[k].values->size();
        rest /= entries[k].values->size();
      }
    }
    std::string header = fmt::format("# case {:03d} of the sweep in {}:", i, source);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const toml::node& v = *entries[k].values->get(pick[k]);
      SetKey(t, comps[k], v, source, entries[k].line, entries[k].key);
      c.values.emplace_back(entries[k].key, Printed(v));
      std::string shown = Printed(v);
      std::replace(shown.begin(), shown.end(), '\n', ' ');  // the header is one comment line
      header += fmt::format(" {} = {}", entries[k].key, shown);
    }
    if (toml::table* st = t.get_as<toml::table>("scenario")) {
      const auto* swept_name = st->get_as<std::string>("name");
      const std::string name = swept_name ? swept_name->get() : base_name;
      st->insert_or_assign("name", fmt::format("{}_case{:03d}", name, i));
    }
    c.scenario_text = header + "\n" + Serialize(t) + "\n";
    spec.cases.push_back(std::move(c));
  }
  RefuseBrokenBase(text, source, base_dir, spec);
  return spec;
}

std::string SetScenarioKeys(std::string_view text, const std::string& text_source,
                            const std::vector<ScenarioKeyValue>& keys) {
  toml::table root = ParseToml(text, text_source);
  root.erase("sweep");
  for (const ScenarioKeyValue& k : keys) {
    const std::vector<Component> comps = SplitKey(k.source, k.line, k.key);
    const toml::value<double> v(k.value);
    SetKey(root, comps, v, k.source, k.line, k.key);
  }
  return Serialize(root);
}

std::string SetScenarioValues(std::string_view text, const std::string& text_source,
                              const std::vector<ScenarioKeySetting>& keys) {
  toml::table root = ParseToml(text, text_source);
  for (const ScenarioKeySetting& k : keys) {
    const std::vector<Component> comps = SplitKey(k.source, k.line, k.key);
    std::visit(
        [&](const auto& v) {
          const toml::value<std::decay_t<decltype(v)>> node(v);
          SetKey(root, comps, node, k.source, k.line, k.key, /*create_sections=*/true);
        },
        k.value);
  }
  return Serialize(root);
}

std::string SweepText(std::string_view text, const std::string& text_source,
                      const std::vector<std::pair<std::string, std::vector<ScenarioValue>>>& values,
                      const std::string& mode, const std::string& figure, const std::string& goal) {
  toml::table root = ParseToml(text, text_source);
  root.erase("sweep");
  toml::table sweep;
  sweep.insert("mode", mode);
  sweep.insert("figure", figure);
  sweep.insert("goal", goal);
  toml::table vals;
  for (const auto& [key, list] : values) {
    toml::array arr;
    for (const ScenarioValue& v : list) std::visit([&](const auto& x) { arr.push_back(x); }, v);
    // A quoted key: the dotted name stays one key of [sweep.values].
    vals.insert(key, std::move(arr));
  }
  sweep.insert("values", std::move(vals));
  root.insert("sweep", std::move(sweep));
  return Serialize(root);
}

ScenarioValue ResolvedValue(const sim::Scenario& s, const std::string& key) {
  const std::string text = WriteScenario(s);
  const toml::table root = ParseToml(text, s.source);
  const std::vector<Component> comps = SplitKey(s.source, 0, key);
  const toml::node* n = &root;
  for (const Component& c : comps) {
    const toml::table* t = n->as_table();
    n = t ? t->get(c.name) : nullptr;
    if (n != nullptr && c.index) {
      const toml::array* arr = n->as_array();
      n = arr && *c.index < arr->size() ? arr->get(*c.index) : nullptr;
    }
    if (n == nullptr) {
      throw InputError(s.source, 0, key,
                       "no such key in the resolved scenario (tirewear run --dump-scenario "
                       "lists every key)");
    }
  }
  switch (n->type()) {
    case toml::node_type::integer:
      return n->as_integer()->get();
    case toml::node_type::floating_point:
      return n->as_floating_point()->get();
    case toml::node_type::boolean:
      return n->as_boolean()->get();
    case toml::node_type::string:
      return n->as_string()->get();
    default:
      throw InputError(s.source, 0, key,
                       fmt::format("is {}, not a single value; name one of its keys",
                                   WithArticle(TypeName(*n))));
  }
}

RunnableText ReadRunnableText(const std::string& path) {
  const std::string text = ReadScenarioText(path);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const toml::table root = ParseToml(text, path);
  const toml::table* sweep = root.get_as<toml::table>("sweep");
  const toml::node* base = sweep ? sweep->get("base") : nullptr;
  // A scenario (its [sweep], if any, is ignored by the scenario reader): its own text, so that
  // messages name the file's lines.
  if (base == nullptr) return {text, path, dir.string()};
  const auto* name = base->as_string();
  if (name == nullptr) {
    throw InputError(path, LineOf(*base), "sweep.base", "expected a scenario file name");
  }
  const std::string file = (dir / name->get()).lexically_normal().string();
  if (root.size() == 1) {  // only [sweep]: its base case, the base file as it is
    return {ReadScenarioText(file), file, std::filesystem::path(file).parent_path().string()};
  }
  // Sections beside [sweep] lay over the base key by key, as ParseSweep builds the cases.
  toml::table merged = ParseToml(ReadScenarioText(file), file);
  LayOver(merged, root);
  return {Serialize(merged), path, dir.string()};
}

SweepSpec ReadSweepFile(const std::string& path) {
  return ParseSweep(ReadScenarioText(path), path);
}

sim::Scenario ReadRunnableScenario(const std::string& path) {
  const RunnableText t = ReadRunnableText(path);
  return ParseScenario(t.text, t.source, t.base_dir);
}

}  // namespace tirewear::io
