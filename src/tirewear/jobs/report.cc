#include "tirewear/jobs/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "tirewear/common/errors.h"
#include "tirewear/io/input_file.h"
#include "tirewear/io/output_file.h"
#include "tirewear/report_template.h"

#ifndef TIREWEAR_DEFAULT_WEB_DIR
#define TIREWEAR_DEFAULT_WEB_DIR "node_modules"
#endif

namespace tirewear::jobs {

namespace {

using Json = nlohmann::ordered_json;
using common::InputError;

constexpr std::size_t kResultFileLimit = 512 * io::kMiB;

std::string ReadResultFile(const std::string& path, std::string_view what) {
  const std::string missing = fmt::format("not found (expected {})", what);
  return io::ReadInputFile(path, "", io::InputFileKind{what, missing, kResultFileLimit});
}

bool Exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

/// The line (from 1) of byte offset `pos` in `text`.
int LineOf(std::string_view text, std::size_t pos) {
  pos = std::min(pos, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

// ---- CSV (RFC 4180: a quoted field may hold commas, quotes "" and line breaks) ----

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< each row's first line in the file
};

CsvTable ParseCsv(std::string_view text, const std::string& file) {
  CsvTable t;
  std::vector<std::string> row;
  std::string field;
  int line = 1, row_line = 1;
  bool quoted = false, any = false;
  std::size_t i = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  const auto end_row = [&]() {
    row.push_back(field);
    field.clear();
    if (t.header.empty()) {
      t.header = row;
    } else if (!(row.size() == 1 && row[0].empty())) {
      if (row.size() != t.header.size()) {
        throw InputError(
            file, row_line, "",
            fmt::format("expected {} fields (the header's), got {}", t.header.size(), row.size()));
      }
      t.rows.push_back(row);
      t.lines.push_back(row_line);
    }
    row.clear();
    any = false;
  };
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && field.empty()) {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n') {
      if (!field.empty() && field.back() == '\r') field.pop_back();
      end_row();
      ++line;
      row_line = line;
    } else {
      field += c;
      any = true;
    }
  }
  if (quoted) throw InputError(file, row_line, "", "a quoted field is not closed");
  if (any || !field.empty()) end_row();
  if (t.header.empty()) throw InputError(file, 1, "", "expected a header row, got an empty file");
  return t;
}

int Column(const CsvTable& t, const std::string& name, const std::string& file) {
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    if (t.header[i] == name) return static_cast<int>(i);
  }
  throw InputError(file, 1, name, "expected this column in the header");
}

double Number(const std::string& field, const std::string& file, int line, const std::string& key) {
  double v = 0.0;
  const char* b = field.data();
  const char* e = b + field.size();
  if (b != e && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || field.empty()) {
    throw InputError(file, line, key,
                     fmt::format("expected a number, got '{}'", io::SafeToken(field)));
  }
  return v;
}

/// A value for display in the page's JSON: 6 significant digits (a plot needs no more).
double Round6(double v) {
  if (!std::isfinite(v)) return v;
  return std::strtod(fmt::format("{:.6g}", v).c_str(), nullptr);
}

// ---- names and units ----

struct Label {
  std::string text, unit;
};

/// "mass_loss_g" -> {"mass loss", "g"}; "speed_kmh" -> {"speed", "km/h"}: the unit is the
/// name's suffix (the result files' naming rule, io/results.h).
Label LabelOf(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> kUnits = {{"_mg_per_km", "mg/km"},
                                                                          {"_mg_per_s", "mg/s"},
                                                                          {"_g_per_mm", "g/mm"},
                                                                          {"_m_per_s2", "m/s²"},
                                                                          {"_ms2", "m/s²"},
                                                                          {"_degs", "deg/s"},
                                                                          {"_1pm", "1/m"},
                                                                          {"_nm", "N m"},
                                                                          {"_shore_a", "Shore A"},
                                                                          {"_mm3", "mm³"},
                                                                          {"_kmh", "km/h"},
                                                                          {"_kpa", "kPa"},
                                                                          {"_deg", "deg"},
                                                                          {"_mm", "mm"},
                                                                          {"_km", "km"},
                                                                          {"_kg", "kg"},
                                                                          {"_kj", "kJ"},
                                                                          {"_j", "J"},
                                                                          {"_w", "W"},
                                                                          {"_n", "N"},
                                                                          {"_c", "°C"},
                                                                          {"_g", "g"},
                                                                          {"_s", "s"},
                                                                          {"_m", "m"},
                                                                          {"_pct", "%"}};
  std::string base = name;
  std::string unit;
  for (const auto& [suffix, u] : kUnits) {
    if (base.size() > suffix.size() &&
        base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
      base.resize(base.size() - suffix.size());
      unit = u;
      break;
    }
  }
  std::replace(base.begin(), base.end(), '_', ' ');
  return {base, unit};
}

/// The time-series group of a channel (its name after the wheel prefix "front_left.").
std::string GroupOf(const std::string& channel) {
  const std::size_t dot = channel.rfind('.');
  const std::string c = dot == std::string::npos ? channel : channel.substr(dot + 1);
  if (c.find("cumulative_mass") != std::string::npos) return "cumulative-mass";
  if (c.find("wear_rate") != std::string::npos) return "wear-rate";
  if (c.find("hardness") != std::string::npos) return "hardness";
  if (c.find("speed") != std::string::npos) return "speed";
  if (c.find("slip") != std::string::npos || c.find("sliding") != std::string::npos) return "slip";
  if (c.size() > 2 && c.compare(c.size() - 2, 2, "_c") == 0) return "temperatures";
  if (c.size() > 2 && c.compare(c.size() - 2, 2, "_n") == 0) return "forces";
  return "other";
}

const std::vector<std::pair<std::string, std::string>>& Groups() {
  static const std::vector<std::pair<std::string, std::string>> kGroups = {
      {"speed", "Speed"},
      {"forces", "Forces"},
      {"slip", "Slip"},
      {"temperatures", "Temperatures"},
      {"hardness", "Hardness"},
      {"wear-rate", "Wear rate"},
      {"cumulative-mass", "Cumulative mass loss"},
      {"other", "Other channels"}};
  return kGroups;
}

/// A plot's name as part of an element id: letters, digits, '-' and '_' kept, others '_'.
std::string PlotId(std::string_view s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    out += ok ? c : '_';
  }
  return out;
}

std::string PlotDiv(const std::string& name, const std::string& title) {
  const std::string id = HtmlEscape(PlotId(name));
  return fmt::format(
      "<figure class=\"tw-figure\"><figcaption>{}</figcaption><div class=\"tw-plot\" "
      "id=\"plot-{}\" data-plot=\"{}\"></div></figure>\n",
      HtmlEscape(title), id, id);
}

/// The value shown in a table: an integer as such, else 4 significant digits in fixed notation.
std::string Shown(double v) {
  if (!std::isfinite(v)) return fmt::format("{}", v);
  if (v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{:.0f}", v);
  const double a = std::fabs(v);
  int decimals = a > 0 ? 3 - static_cast<int>(std::floor(std::log10(a))) : 0;
  decimals = std::clamp(decimals, 0, 9);
  return fmt::format("{:.{}f}", v, decimals);
}

/// The JSON text in a <script> element: '<' (only inside strings) as \u003c, so no "</script".
std::string ScriptJson(const Json& j) {
  const std::string s = j.dump();
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

/// A library file inlined in a <script>: "</script" (any case) written as "<\/script".
std::string ScriptText(std::string text) {
  for (std::size_t p = 0; (p = text.find("</", p)) != std::string::npos; p += 2) {
    if (text.size() >= p + 8) {
      std::string tag = text.substr(p + 2, 6);
      std::transform(tag.begin(), tag.end(), tag.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (tag == "script") text.replace(p, 2, "<\\/");
    }
  }
  return text;
}

std::string WebDir(const ReportOptions& o) {
  if (!o.web_dir.empty()) return o.web_dir;
  const char* env = std::getenv("TIREWEAR_WEB_DIR");
  if (env != nullptr && *env != '\0') return env;
  return TIREWEAR_DEFAULT_WEB_DIR;
}

std::string LibraryScripts(const ReportOptions& o) {
  const std::string dir = WebDir(o);
  std::string out;
  for (const char* f : {"vega/build/vega.min.js", "vega-lite/build/vega-lite.min.js",
                        "vega-embed/build/vega-embed.min.js"}) {
    const std::string path = dir + "/" + f;
    if (!Exists(path)) {
      throw std::runtime_error(
          fmt::format("the report's plotting library {} is missing (web-library folder {}, set by "
                      "TIREWEAR_WEB_DIR): run scripts/install_deps.sh (npm ci)",
                      path, dir));
    }
    out +=
        "<script>" + ScriptText(ReadResultFile(path, "a JavaScript library file")) + "</script>\n";
  }
  return out;
}

// ---- summary.json ----

Json ParseJson(const std::string& text, const std::string& file) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(file, LineOf(text, e.byte > 0 ? e.byte - 1 : 0), "",
                     fmt::format("not valid JSON ({})", e.what()));
  }
}

const Json& Member(const Json& j, const std::string& key, const std::string& path,
                   const std::string& file, Json::value_t type) {
  if (!j.is_object() || !j.contains(key) || j.at(key).type() != type) {
    const char* expected = type == Json::value_t::array    ? "an array"
                           : type == Json::value_t::object ? "an object"
                                                           : "a string";
    throw InputError(file, 0, path, fmt::format("expected {}", expected));
  }
  return j.at(key);
}

/// One summary table: a row per phase and the total, a column per number of the phases.
std::string SummaryTable(const Json& owner, const std::string& tire, const std::string& path,
                         const std::string& file) {
  const Json& phases = Member(owner, "phases", path + ".phases", file, Json::value_t::array);
  const Json& total = Member(owner, "total", path + ".total", file, Json::value_t::object);
  std::vector<std::pair<std::string, const Json*>> rows;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const std::string where = fmt::format("{}.phases[{}]", path, i);
    const Json& name = Member(phases[i], "name", where + ".name", file, Json::value_t::string);
    rows.emplace_back(name.get<std::string>(), &phases[i]);
  }
  rows.emplace_back("total", &total);
  std::vector<std::string> fields;
  for (const auto& [name, p] : rows) {
    for (auto it = p->begin(); it != p->end(); ++it) {
      if (it.value().is_number() &&
          std::find(fields.begin(), fields.end(), it.key()) == fields.end()) {
        fields.push_back(it.key());
      }
    }
  }
  std::string out = fmt::format(
      "<table class=\"tw-summary\" data-tire=\"{}\">\n<caption>{}</caption>\n<thead><tr><th "
      "scope=\"col\">phase</th>",
      HtmlEscape(tire), tire == "all_tires" ? "All tires" : "Tire " + HtmlEscape(tire));
  for (const std::string& f : fields) {
    const Label l = LabelOf(f);
    out += fmt::format("<th scope=\"col\">{}{}</th>", HtmlEscape(l.text),
                       l.unit.empty() ? "" : " [" + HtmlEscape(l.unit) + "]");
  }
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& [name, p] : rows) {
    out += fmt::format("<tr{}><th scope=\"row\">{}</th>", name == "total" ? " class=\"total\"" : "",
                       HtmlEscape(name));
    for (const std::string& f : fields) {
      const std::string key = HtmlEscape(name + "." + f);
      if (p->contains(f) && p->at(f).is_number()) {
        const Json& v = p->at(f);
        out += fmt::format("<td data-key=\"{}\" data-value=\"{}\">{}</td>", key, v.dump(),
                           HtmlEscape(Shown(v.get<double>())));
      } else {
        out += "<td></td>";
      }
    }
    out += "</tr>\n";
  }
  out += "</tbody>\n</table>\n";
  return out;
}

/// The warnings of summary.json as <li> items (where prefixed by `prefix` for sweep cases).
std::string WarningItems(const Json& summary, const std::string& file, const std::string& prefix,
                         int* count) {
  const Json& ws = Member(summary, "warnings", "warnings", file, Json::value_t::array);
  std::string out;
  for (std::size_t i = 0; i < ws.size(); ++i) {
    const std::string where = fmt::format("warnings[{}]", i);
    const std::string code =
        Member(ws[i], "code", where + ".code", file, Json::value_t::string).get<std::string>();
    const std::string message =
        Member(ws[i], "message", where + ".message", file, Json::value_t::string)
            .get<std::string>();
    std::string place = ws[i].contains("where") && ws[i]["where"].is_string()
                            ? ws[i]["where"].get<std::string>()
                            : std::string();
    if (ws[i].contains("count") && ws[i]["count"].is_number_integer()) {
      const auto n = ws[i]["count"].get<long long>();
      place += fmt::format("{}{} step{}", place.empty() ? "" : ", ", n, n == 1 ? "" : "s");
    }
    out += fmt::format(
        "<li class=\"tw-warning\" data-code=\"{}\"><code>{}</code> {}{}{}</li>\n", HtmlEscape(code),
        HtmlEscape(code), HtmlEscape(prefix),
        place.empty() ? "" : "<span class=\"tw-where\">" + HtmlEscape(place) + ":</span> ",
        HtmlEscape(message));
    ++*count;
  }
  return out;
}

std::string WarningsSection(const std::string& items, int count) {
  std::string out = fmt::format("<section id=\"warnings\">\n<h2>Warnings ({})</h2>\n", count);
  if (count == 0) {
    out += "<p class=\"tw-no-warnings\">no warnings</p>\n";
  } else {
    out += "<ul>\n" + items +
           "</ul>\n<p class=\"tw-note\">The codes are explained in "
           "docs/warnings.md.</p>\n";
  }
  return out + "</section>\n";
}

std::string ScenarioSection(const std::string& text, const std::string& name) {
  if (text.empty()) return "";
  return fmt::format(
      "<section><h2>Scenario</h2>\n<details id=\"scenario\"><summary>Scenario</summary>\n<p "
      "class=\"tw-note\">{}</p>\n<pre>{}</pre></details></section>\n",
      HtmlEscape(name), HtmlEscape(text));
}

// ---- vehicle positions ----

/// A wheel's place on the plan view from its name: side -1 left, +1 right, 0 centre; axle
/// from 1 front to back ("front_left", "rear_right", "axle3_left", "left", "tire").
std::pair<int, int> WheelPosition(const std::string& name) {
  int side = 0;
  if (name.find("left") != std::string::npos) side = -1;
  if (name.find("right") != std::string::npos) side = 1;
  int axle = 1;
  if (name.find("rear") != std::string::npos) axle = 2;
  const std::size_t a = name.find("axle");
  if (a != std::string::npos) {
    int n = 0;
    std::size_t i = a + 4;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9') n = n * 10 + (name[i++] - '0');
    if (n > 0) axle = n;
  }
  return {side, axle};
}

// ---- a run ----

struct Page {
  std::string title, body;
  Json data;
};

void RunPage(const ReportFiles& f, Page* page) {
  const std::string sfile = f.dir + "/summary.json";
  const Json summary = ParseJson(f.summary_json, sfile);
  if (!summary.is_object()) throw InputError(sfile, 1, "", "expected a JSON object");
  const std::string scenario =
      Member(summary, "scenario", "scenario", sfile, Json::value_t::string).get<std::string>();
  const Json& tires = Member(summary, "tires", "tires", sfile, Json::value_t::array);
  const Json& all = Member(summary, "all_tires", "all_tires", sfile, Json::value_t::object);
  page->title = scenario;
  Json& data = page->data;
  data["kind"] = "run";
  data["scenario"] = scenario;
  data["rig"] = summary.value("rig", "");

  std::string body;
  body += fmt::format(
      "<header><h1>{}</h1><p class=\"tw-note\">rig {}, tire model {}; results {}</p></header>\n",
      HtmlEscape(scenario), HtmlEscape(summary.value("rig", "?")),
      HtmlEscape(summary.value("tire_model", "?")), HtmlEscape(f.dir));
  int nwarn = 0;
  const std::string items = WarningItems(summary, sfile, "", &nwarn);  // counts nwarn first
  body += WarningsSection(items, nwarn);

  body += "<section id=\"summary\">\n<h2>Summary per tire and phase</h2>\n";
  std::vector<std::string> names;
  Json tire_data = Json::array();
  for (std::size_t i = 0; i < tires.size(); ++i) {
    const std::string path = fmt::format("tires[{}]", i);
    const std::string name =
        Member(tires[i], "name", path + ".name", sfile, Json::value_t::string).get<std::string>();
    names.push_back(name);
    body += SummaryTable(tires[i], name, path, sfile);
    Json t;
    t["name"] = name;
    t["id"] = PlotId(name);
    const Json& total = tires[i].at("total");
    t["mass_loss_g"] = total.contains("mass_loss_g") && total["mass_loss_g"].is_number()
                           ? total["mass_loss_g"].get<double>()
                           : 0.0;
    const auto [side, axle] = WheelPosition(name);
    t["side"] = side;
    t["axle"] = axle;
    tire_data.push_back(t);
  }
  if (tires.size() > 1) body += SummaryTable(all, "all_tires", "all_tires", sfile);
  body += "</section>\n";

  // wear_profile.csv: tire, strip, y_mm, worn_depth_mm, projected..., sector_k_mm.
  const std::string wfile = f.dir + "/wear_profile.csv";
  const CsvTable wp = ParseCsv(f.wear_profile_csv, wfile);
  const int c_tire = Column(wp, "tire", wfile), c_y = Column(wp, "y_mm", wfile),
            c_depth = Column(wp, "worn_depth_mm", wfile);
  std::vector<int> sector_cols;
  for (std::size_t i = 0; i < wp.header.size(); ++i) {
    if (wp.header[i].rfind("sector_", 0) == 0) sector_cols.push_back(static_cast<int>(i));
  }
  for (Json& t : tire_data) {
    Json y = Json::array(), depth = Json::array(), map = Json::array();
    for (std::size_t r = 0; r < wp.rows.size(); ++r) {
      const auto& row = wp.rows[r];
      if (row[c_tire] != t["name"].get<std::string>()) continue;
      const int line = wp.lines[r];
      y.push_back(Round6(Number(row[c_y], wfile, line, "y_mm")));
      depth.push_back(Round6(Number(row[c_depth], wfile, line, "worn_depth_mm")));
      Json sectors = Json::array();
      for (int c : sector_cols) {
        sectors.push_back(Round6(Number(row[c], wfile, line, wp.header[c])));
      }
      map.push_back(sectors);
    }
    t["y_mm"] = y;
    t["worn_depth_mm"] = depth;
    t["sector_depth_mm"] = map;
  }
  data["tires"] = tire_data;

  body += "<section id=\"wear\">\n<h2>Wear per tire</h2>\n";
  for (const std::string& n : names) {
    body += "<div class=\"tw-row\">";
    body += PlotDiv("profile-" + n, "Lateral wear profile, " + n);
    body += PlotDiv("depthmap-" + n, "Worn depth per strip and sector, " + n);
    body += "</div>\n";
  }
  if (tires.size() > 1) body += PlotDiv("vehicle", "Mass loss per tire, plan view of the vehicle");
  body += "</section>\n";

  // timeseries.csv: phase, time_s, channels; decimated per channel.
  Json series = Json::array();
  Json phases = Json::array();
  if (!f.timeseries_csv.empty()) {
    const std::string tfile = f.dir + "/timeseries.csv";
    const CsvTable ts = ParseCsv(f.timeseries_csv, tfile);
    const int c_phase = Column(ts, "phase", tfile), c_time = Column(ts, "time_s", tfile);
    std::vector<double> time(ts.rows.size());
    for (std::size_t r = 0; r < ts.rows.size(); ++r) {
      time[r] = Number(ts.rows[r][c_time], tfile, ts.lines[r], "time_s");
      const std::string& ph = ts.rows[r][c_phase];
      if (phases.empty() || phases.back()["name"].get<std::string>() != ph) {
        Json p;
        p["name"] = ph;
        p["t0"] = Round6(time[r]);
        p["t1"] = Round6(time[r]);
        phases.push_back(p);
      } else {
        phases.back()["t1"] = Round6(time[r]);
      }
    }
    std::map<std::string, Json> by_group;
    for (std::size_t c = 0; c < ts.header.size(); ++c) {
      if (static_cast<int>(c) == c_phase || static_cast<int>(c) == c_time) continue;
      const std::string& name = ts.header[c];
      std::vector<double> v(ts.rows.size());
      for (std::size_t r = 0; r < ts.rows.size(); ++r) {
        const std::string& cell = ts.rows[r][c];
        v[r] =
            cell.empty() || cell == "nan" ? std::nan("") : Number(cell, tfile, ts.lines[r], name);
      }
      Json ch;
      ch["name"] = name;
      const std::size_t dot = name.rfind('.');
      const Label label = LabelOf(dot == std::string::npos ? name : name.substr(dot + 1));
      ch["label"] = label.text;
      ch["unit"] = label.unit;
      Json tj = Json::array(), vj = Json::array();
      for (std::size_t k : DecimateMinMax(v)) {
        if (!std::isfinite(v[k])) continue;
        tj.push_back(Round6(time[k]));
        vj.push_back(Round6(v[k]));
      }
      ch["t"] = tj;
      ch["v"] = vj;
      by_group[GroupOf(name)].push_back(ch);
    }
    for (const auto& [g, title] : Groups()) {
      auto it = by_group.find(g);
      if (it == by_group.end()) continue;
      Json grp;
      grp["group"] = g;
      grp["title"] = title;
      grp["channels"] = it->second;
      series.push_back(grp);
    }
    body += fmt::format(
        "<section id=\"timeseries\">\n<h2>Time series</h2>\n<p class=\"tw-note\">{} rows in "
        "timeseries.csv; each channel shown with at most {} points (min-max decimation keeps "
        "every bucket's extremes). Phases are shaded.</p>\n",
        ts.rows.size(), kMaxPlotPoints);
    for (const Json& g : series) {
      body += PlotDiv("ts-" + g["group"].get<std::string>(), g["title"].get<std::string>());
    }
    body += "</section>\n";
  }
  data["phases"] = phases;
  data["series"] = series;
  body += ScenarioSection(f.scenario_toml, f.dir + "/scenario.toml");
  page->body = body;
}

// ---- a sweep ----

void SweepPage(const std::string& dir, const ReportOptions& o, Page* page) {
  const std::string cfile = dir + "/sweep.csv";
  const CsvTable t = ParseCsv(ReadResultFile(cfile, "a sweep table (sweep.csv)"), cfile);
  const int c_case = Column(t, "case", cfile), c_status = Column(t, "status", cfile),
            c_error = Column(t, "error", cfile);
  std::vector<std::string> keys(t.header.begin() + c_case + 1, t.header.begin() + c_status);
  std::vector<std::string> figures(t.header.begin() + c_error + 1, t.header.end());
  std::string ranking = o.ranking_figure;
  if (ranking.empty()) {
    ranking = std::find(figures.begin(), figures.end(), "total.mass_loss_g") != figures.end()
                  ? "total.mass_loss_g"
              : figures.empty() ? ""
                                : figures.front();
  }
  std::vector<std::string> plotted;
  if (!ranking.empty()) plotted.push_back(ranking);
  for (const std::string& f : o.figures) {
    if (std::find(figures.begin(), figures.end(), f) == figures.end()) {
      throw InputError(cfile, 1, f, "expected a figure column of sweep.csv");
    }
    if (std::find(plotted.begin(), plotted.end(), f) == plotted.end()) plotted.push_back(f);
  }
  if (!ranking.empty() && std::find(figures.begin(), figures.end(), ranking) == figures.end()) {
    throw InputError(cfile, 1, ranking, "expected the ranking figure as a column of sweep.csv");
  }

  const std::string scen_file = dir + "/case_000/scenario.toml";
  const std::string scenario_text =
      Exists(scen_file) ? ReadResultFile(scen_file, "a scenario file (TOML)") : std::string();
  // The title: the cases' scenario name without its _caseNNN (jobs/sweep.h), else the folder's.
  std::string title = std::filesystem::path(dir).filename().string();
  if (Exists(dir + "/case_000/summary.json")) {
    const Json s0 = ParseJson(ReadResultFile(dir + "/case_000/summary.json", "a run summary"),
                              dir + "/case_000/summary.json");
    if (s0.is_object() && s0.contains("scenario") && s0["scenario"].is_string()) {
      title = s0["scenario"].get<std::string>();
      if (title.size() > 8 && title.compare(title.size() - 8, 8, "_case000") == 0) {
        title.resize(title.size() - 8);
      }
    }
  }
  page->title = title;
  Json& data = page->data;
  data["kind"] = "sweep";
  data["scenario"] = title;

  std::string body = fmt::format(
      "<header><h1>{}</h1><p class=\"tw-note\">sweep of {} case{} over {}; results {}</p>"
      "</header>\n",
      HtmlEscape(title), t.rows.size(), t.rows.size() == 1 ? "" : "s",
      HtmlEscape(fmt::format("{}", fmt::join(keys, ", "))), HtmlEscape(dir));
  std::string items;
  int nwarn = 0;
  Json cases = Json::array();
  std::string table = "<table class=\"tw-sweep\">\n<thead><tr><th scope=\"col\">case</th>";
  for (const std::string& k : keys) table += "<th scope=\"col\">" + HtmlEscape(k) + "</th>";
  table += "<th scope=\"col\">status</th>";
  for (const std::string& f : plotted) {
    const Label l = LabelOf(f);
    table += fmt::format("<th scope=\"col\">{}{}</th>", HtmlEscape(f),
                         l.unit.empty() ? "" : " [" + HtmlEscape(l.unit) + "]");
  }
  table += "</tr></thead>\n<tbody>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const int line = t.lines[r];
    const int index = static_cast<int>(Number(row[c_case], cfile, line, "case"));
    Json c;
    c["case"] = index;
    c["status"] = row[c_status];
    table += fmt::format("<tr data-case=\"{}\"><th scope=\"row\">{:03d}</th>", index, index);
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const std::string& cell = row[c_case + 1 + k];
      table += "<td>" + HtmlEscape(cell) + "</td>";
      double v = 0.0;
      auto [p, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (ec == std::errc() && p == cell.data() + cell.size()) {
        c[keys[k]] = v;
      } else {
        c[keys[k]] = cell;
      }
    }
    table += "<td>" + HtmlEscape(row[c_status]) +
             (row[c_error].empty() ? "" : ": " + HtmlEscape(row[c_error])) + "</td>";
    for (const std::string& f : plotted) {
      const int col = Column(t, f, cfile);
      const std::string& cell = row[col];
      if (cell.empty()) {
        table += "<td></td>";
        continue;
      }
      const double v = Number(cell, cfile, line, f);
      c[f] = v;
      table += fmt::format("<td data-key=\"{}\" data-value=\"{}\">{}</td>", HtmlEscape(f),
                           HtmlEscape(cell), HtmlEscape(Shown(v)));
    }
    table += "</tr>\n";
    cases.push_back(c);
    const std::string case_summary = fmt::format("{}/case_{:03d}/summary.json", dir, index);
    if (Exists(case_summary)) {
      const Json s =
          ParseJson(ReadResultFile(case_summary, "a run summary (summary.json)"), case_summary);
      items += WarningItems(s, case_summary, fmt::format("case {:03d}: ", index), &nwarn);
    }
  }
  table += "</tbody>\n</table>\n";
  body += WarningsSection(items, nwarn);
  body += "<section id=\"summary\">\n<h2>Cases</h2>\n" + table + "</section>\n";
  body += "<section id=\"sweep\">\n<h2>Figures against the swept keys</h2>\n";
  for (const std::string& f : plotted) {
    body += PlotDiv("sweep-" + f, f + (f == ranking ? " (ranking figure)" : ""));
  }
  body += "</section>\n";
  Json sj;
  sj["keys"] = keys;
  sj["ranking"] = ranking;
  Json pj = Json::array();
  for (const std::string& f : plotted) {
    Json x;
    x["figure"] = f;
    x["id"] = PlotId(f);
    x["unit"] = LabelOf(f).unit;
    pj.push_back(x);
  }
  sj["figures"] = pj;
  sj["cases"] = cases;
  data["sweep"] = sj;
  body += ScenarioSection(scenario_text, scen_file);
  page->body = body;
}

std::string Assemble(const Page& page, const ReportOptions& o) {
  std::string out;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<meta name=\"generator\" content=\"tirewear report\">\n";
  out += "<title>" + HtmlEscape(page.title) + " - tirewear report</title>\n";
  out += "<style>\n" + std::string(kReportCss) + "</style>\n";
  out += LibraryScripts(o);
  out += "</head>\n<body>\n<main>\n" + page.body + "</main>\n";
  out +=
      "<script type=\"application/json\" id=\"tw-data\">" + ScriptJson(page.data) + "</script>\n";
  out += "<script>\n" + ScriptText(std::string(kReportJs)) + "</script>\n";
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace

std::vector<std::size_t> DecimateMinMax(const std::vector<double>& values, std::size_t max_points) {
  const std::size_t n = values.size();
  std::vector<std::size_t> out;
  if (n <= max_points || max_points < 4) {
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = i;
    return out;
  }
  const std::size_t buckets = max_points / 4;
  out.reserve(buckets * 4);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;  // [lo, hi)
    if (lo >= hi) continue;
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      // NaN never compares: a bucket's extremes are its finite samples' (or its first).
      if (values[i] < values[imin] || std::isnan(values[imin])) imin = i;
      if (values[i] > values[imax] || std::isnan(values[imax])) imax = i;
    }
    std::size_t pick[4] = {lo, std::min(imin, imax), std::max(imin, imax), hi - 1};
    for (std::size_t k = 0; k < 4; ++k) {
      if (out.empty() || out.back() < pick[k]) out.push_back(pick[k]);
    }
  }
  return out;
}

std::string HtmlEscape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string ReportHtmlFromFiles(const ReportFiles& files, const ReportOptions& options) {
  Page page;
  RunPage(files, &page);
  return Assemble(page, options);
}

std::string ReportHtml(const std::string& results_dir, const ReportOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_directory(results_dir, ec)) {
    throw InputError(results_dir, 0, "", "expected a result folder (of tirewear run or sweep)");
  }
  const std::string dir = results_dir;
  if (!Exists(dir + "/summary.json") && Exists(dir + "/sweep.csv")) {
    Page page;
    SweepPage(dir, options, &page);
    return Assemble(page, options);
  }
  ReportFiles f;
  f.dir = dir;
  f.summary_json = ReadResultFile(dir + "/summary.json", "a run summary (summary.json)");
  f.wear_profile_csv =
      ReadResultFile(dir + "/wear_profile.csv", "a wear profile table (wear_profile.csv)");
  if (Exists(dir + "/timeseries.csv")) {
    f.timeseries_csv =
        ReadResultFile(dir + "/timeseries.csv", "a time-series table (timeseries.csv)");
  }
  if (Exists(dir + "/scenario.toml")) {
    f.scenario_toml = ReadResultFile(dir + "/scenario.toml", "a scenario file (TOML)");
  }
  return ReportHtmlFromFiles(f, options);
}

std::string WriteReport(const std::string& results_dir, const std::string& out_path,
                        const ReportOptions& options) {
  const std::string path = out_path.empty() ? results_dir + "/report.html" : out_path;
  io::WriteFileAtomic(path, ReportHtml(results_dir, options));
  return path;
}

}  // namespace tirewear::jobs
