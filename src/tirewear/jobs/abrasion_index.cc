#include "tirewear/jobs/abrasion_index.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "tirewear/io/errors.h"
#include "tirewear/sim/abrasion.h"

namespace tirewear::jobs {

namespace {

/// Equal, NaN equal to NaN (an unset per-phase value).
bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool SameTrace(const common::Trace& a, const common::Trace& b) {
  if (a.empty() || b.empty()) return a.empty() == b.empty();
  if (a.time() != b.time() || a.names() != b.names()) return false;
  for (std::size_t c = 0; c < a.names().size(); ++c) {
    if (a.channel(static_cast<int>(c)) != b.channel(static_cast<int>(c))) return false;
  }
  return true;
}

bool SameRoute(const std::shared_ptr<const road::Route>& a,
               const std::shared_ptr<const road::Route>& b) {
  if (!a || !b) return !a && !b;
  return a->time == b->time && a->speed == b->speed && a->distance == b->distance &&
         a->curvature == b->curvature && a->grade == b->grade;
}

bool SameProfile(const sim::ProfileConfig& a, const sim::ProfileConfig& b) {
  if (a.channel != b.channel || !Same(a.initial, b.initial) || a.repeat != b.repeat ||
      a.segments.size() != b.segments.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    const auto& x = a.segments[i];
    const auto& y = b.segments[i];
    if (x.kind != y.kind || x.duration != y.duration || x.target != y.target) return false;
  }
  return true;
}

const sim::ProfileConfig* ProfileNamed(const sim::Scenario& s, const std::string& name) {
  for (const auto& p : s.profiles) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace

void CheckSameTest(const sim::Scenario& c, const sim::Scenario& r) {
  const auto refuse = [&](const std::string& key, const std::string& what) {
    throw io::InputError(c.source, 0, key,
                         fmt::format("{} (the reference {} differs: the abrasion index needs the "
                                     "same route and driving for both tires)",
                                     what, r.source));
  };
  if (c.rig.type != r.rig.type) refuse("rig.type", "the rigs differ");
  if (c.phases.size() != r.phases.size()) {
    refuse("phase",
           fmt::format("{} phases, the reference has {}", c.phases.size(), r.phases.size()));
  }
  for (std::size_t i = 0; i < c.phases.size(); ++i) {
    const sim::PhaseConfig& a = c.phases[i];
    const sim::PhaseConfig& b = r.phases[i];
    const std::string at = fmt::format("phase[{}].", i);
    const auto differ = [&](const char* key) { refuse(at + key, "differs from the reference's"); };
    if (a.name != b.name) differ("name");
    if (a.rest != b.rest) differ("rest");
    if (a.report != b.report) differ("report");
    if (!Same(a.duration, b.duration)) differ("duration_s");
    if (!Same(a.distance, b.distance)) differ("distance_km");
    if (!Same(a.load, b.load)) differ("load_n");
    if (!Same(a.speed, b.speed)) differ("speed_kmh");
    if (!Same(a.slip_angle, b.slip_angle)) differ("slip_angle_deg");
    if (!Same(a.slip_ratio, b.slip_ratio)) differ("slip_ratio");
    if (!Same(a.camber, b.camber)) differ("camber_deg");
    if (!Same(a.drive_torque, b.drive_torque)) differ("drive_torque_nm");
    if (!SameTrace(a.trace, b.trace)) differ("trace_file");
    if (!SameRoute(a.route, b.route)) differ("route");
    if (a.profile.empty() != b.profile.empty()) differ("profile");
    if (!a.profile.empty()) {
      const sim::ProfileConfig* pa = ProfileNamed(c, a.profile);
      const sim::ProfileConfig* pb = ProfileNamed(r, b.profile);
      if (pa == nullptr || pb == nullptr || !SameProfile(*pa, *pb)) {
        refuse("profile." + a.profile, "differs from the reference's profile." + b.profile);
      }
    }
  }
  // A single-wheel rig's imposed conditions are part of the test too.
  if (!Same(c.rig.speed, r.rig.speed)) refuse("rig.speed_kmh", "differs from the reference's");
  if (!Same(c.rig.slip_angle, r.rig.slip_angle)) {
    refuse("rig.slip_angle_deg", "differs from the reference's");
  }
  if (!Same(c.rig.slip_ratio, r.rig.slip_ratio)) {
    refuse("rig.slip_ratio", "differs from the reference's");
  }
  if (!Same(c.rig.camber, r.rig.camber)) refuse("rig.camber_deg", "differs from the reference's");
}

AbrasionIndexResult AbrasionIndex(const sim::RunResult& cand, const sim::RunResult& ref,
                                  const std::string& candidate_source) {
  const sim::VehicleAbrasion a = sim::AbrasionOf(cand);
  const sim::VehicleAbrasion b = sim::AbrasionOf(ref);
  if (a.tires.size() != b.tires.size()) {
    throw io::InputError(
        candidate_source, 0, "rig",
        fmt::format("{} wheels, the reference has {}", a.tires.size(), b.tires.size()));
  }
  AbrasionIndexResult out;
  out.per_tonne = a.all.loaded && b.all.loaded;
  for (std::size_t i = 0; i < a.tires.size(); ++i) {
    out.per_tonne = out.per_tonne && a.tires[i].loaded && b.tires[i].loaded;
    if (a.tires[i].name != b.tires[i].name) {
      throw io::InputError(candidate_source, 0, "rig",
                           fmt::format("wheel {} is '{}', the reference's '{}'", i, a.tires[i].name,
                                       b.tires[i].name));
    }
  }
  const auto rate = [&](const sim::AbrasionFigures& f) {
    return out.per_tonne ? f.mg_per_km_per_t : f.mg_per_km;
  };
  const auto entry = [&](const std::string& name, double x, double y) {
    if (!(y > 0)) {
      throw io::InputError(
          candidate_source, 0, "",
          fmt::format("the reference wore nothing at '{}': no abrasion index", name));
    }
    return AbrasionIndexEntry{name, x, y, x / y};
  };
  out.vehicle = entry("vehicle", rate(a.all), rate(b.all));
  // Axles: the mean of the axle's tires' rates (an axle of wheels PREFIX_left, PREFIX_right).
  std::map<std::string, std::pair<std::array<double, 2>, int>> axles;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < a.tires.size(); ++i) {
    const std::string& n = a.tires[i].name;
    out.tires.push_back(entry(n, rate(a.tires[i]), rate(b.tires[i])));
    const std::size_t u = n.rfind('_');
    if (u == std::string::npos) continue;
    const std::string side = n.substr(u + 1);
    if (side != "left" && side != "right") continue;
    const std::string axle = n.substr(0, u);
    if (!axles.count(axle)) order.push_back(axle);
    auto& [sum, count] = axles[axle];
    sum[0] += rate(a.tires[i]);
    sum[1] += rate(b.tires[i]);
    ++count;
  }
  for (const std::string& axle : order) {
    const auto& [sum, count] = axles[axle];
    out.axles.push_back(entry(axle, sum[0] / count, sum[1] / count));
  }
  return out;
}

std::string AbrasionIndexJson(const AbrasionIndexResult& r, const std::string& candidate,
                              const std::string& reference) {
  nlohmann::ordered_json j;
  j["method"] =
      "UN R117 Annex 10 convoy method: candidate abrasion rate over the reference's on the "
      "same route and driving";
  j["candidate"] = candidate;
  j["reference"] = reference;
  j["rate_unit"] = r.per_tonne ? "mg/km/t" : "mg/km";
  const auto put = [](const AbrasionIndexEntry& e) {
    nlohmann::ordered_json x;
    x["name"] = e.name;
    x["candidate_rate"] = e.candidate;
    x["reference_rate"] = e.reference;
    x["index"] = e.index;
    return x;
  };
  j["vehicle"] = put(r.vehicle);
  nlohmann::ordered_json axles = nlohmann::ordered_json::array();
  for (const auto& e : r.axles) axles.push_back(put(e));
  j["axles"] = axles;
  nlohmann::ordered_json tires = nlohmann::ordered_json::array();
  for (const auto& e : r.tires) tires.push_back(put(e));
  j["tires"] = tires;
  return j.dump(2) + "\n";
}

std::string AbrasionIndexTable(const AbrasionIndexResult& r) {
  const char* unit = r.per_tonne ? "mg/km/t" : "mg/km";
  std::string out = fmt::format("abrasion index (UN R117 Annex 10, rates in {}{})\n", unit,
                                r.per_tonne ? "" : ": no static loads known");
  out += fmt::format("{:<16} {:>14} {:>14} {:>8}\n", "", "candidate", "reference", "index");
  const auto line = [&](const AbrasionIndexEntry& e) {
    out += fmt::format("{:<16} {:>14.6g} {:>14.6g} {:>8.4f}\n", e.name, e.candidate, e.reference,
                       e.index);
  };
  line(r.vehicle);
  for (const auto& e : r.axles) line(e);
  for (const auto& e : r.tires) line(e);
  return out;
}

}  // namespace tirewear::jobs
