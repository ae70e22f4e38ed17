#include "tirewear/road/r117.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "tirewear/common/units.h"
#include "tirewear/road/route_build.h"

namespace tirewear::road {

namespace {

// One second-order section in transposed direct form II: y = b0 x + z1,
// z1 = b1 x - a1 y + z2, z2 = b2 x - a2 y (a first-order one has b2 = a2 = 0).
struct Biquad {
  double b0, b1, b2, a1, a2;
};

// Butterworth low-pass sections by the bilinear transform with the cut-off pre-warped,
// K = tan(pi fc / fs): for each conjugate pole pair k = 1..n/2 of the analogue prototype,
// Q_k = 1 / (2 sin((2k - 1) pi / (2n))) and
//   b0 = K^2 / D, b1 = 2 b0, b2 = b0, a1 = 2 (K^2 - 1) / D, a2 = (1 - K/Q + K^2) / D,
//   D = 1 + K/Q + K^2;
// for an odd order the real pole gives b0 = b1 = K / (1 + K), a1 = (K - 1) / (K + 1).
std::vector<Biquad> ButterworthSections(double dt, double cutoff_hz, int order) {
  const double fs = 1.0 / dt;
  if (!(dt > 0.0) || !std::isfinite(dt) || !(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * fs)) {
    throw std::invalid_argument(
        "Butterworth filter: expected dt > 0 and 0 < cutoff < fs / 2, got dt " +
        std::to_string(dt) + " s, cutoff " + std::to_string(cutoff_hz) + " Hz");
  }
  if (order < 1 || order > 8) {
    throw std::invalid_argument("Butterworth filter: order must be 1..8, got " +
                                std::to_string(order));
  }
  const double k = std::tan(std::numbers::pi * cutoff_hz / fs);
  std::vector<Biquad> sections;
  for (int i = 1; i <= order / 2; ++i) {
    const double q = 1.0 / (2.0 * std::sin((2.0 * i - 1.0) * std::numbers::pi / (2.0 * order)));
    const double d = 1.0 + k / q + k * k;
    const double b0 = k * k / d;
    sections.push_back({b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) / d, (1.0 - k / q + k * k) / d});
  }
  if (order % 2 == 1)
    sections.push_back({k / (1.0 + k), k / (1.0 + k), 0.0, (k - 1.0) / (k + 1.0), 0.0});
  return sections;
}

// Runs the sections over x in place, forward (step +1) or backward, starting from the steady
// state of the first sample met.
void RunSections(const std::vector<Biquad>& sections, std::vector<double>* x, bool backward) {
  const std::size_t n = x->size();
  if (n == 0) return;
  for (const Biquad& s : sections) {
    const double x0 = backward ? (*x)[n - 1] : (*x)[0];
    double z2 = (s.b2 - s.a2) * x0;  // steady state for a constant x0 (unit DC gain)
    double z1 = (s.b1 - s.a1) * x0 + z2;
    for (std::size_t j = 0; j < n; ++j) {
      double& v = (*x)[backward ? n - 1 - j : j];
      const double in = v;
      const double y = s.b0 * in + z1;
      z1 = s.b1 * in - s.a1 * y + z2;
      z2 = s.b2 * in - s.a2 * y;
      v = y;
    }
  }
}

double Uniform(std::mt19937_64& rng) {  // [0, 1) from the top 53 bits: portable
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
double Between(double u, double lo, double hi) { return lo + u * (hi - lo); }

void CheckUniform(const std::vector<double>& time) {
  const double dt = time[1] - time[0];
  if (!(dt > 0.0)) throw std::invalid_argument("R117 processing: time must increase");
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (std::abs((time[i] - time[i - 1]) - dt) > 1e-6 * dt + 1e-12 * std::abs(time[i])) {
      throw std::invalid_argument("R117 processing: time step at sample " + std::to_string(i) +
                                  " differs from the first (" + std::to_string(dt) +
                                  " s): expected uniform samples");
    }
  }
}

// Filtered and averaged accelerations of a uniform record.
void Filtered(const std::vector<double>& time, const std::vector<double>& speed,
              const std::vector<double>& ax, const std::vector<double>& ay, const R117Processing& p,
              std::vector<double>* fx, std::vector<double>* fy) {
  if (speed.size() != time.size() || ax.size() != time.size() || ay.size() != time.size()) {
    throw std::invalid_argument("R117 processing: time, speed, a_x and a_y must have equal sizes");
  }
  if (time.size() < 3) throw std::invalid_argument("R117 processing: expected at least 3 samples");
  CheckUniform(time);
  const double dt = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  *fx = MovingAverage(ButterworthLowPass(ax, dt, p.cutoff_hz, p.order, p.zero_phase), dt,
                      p.window_long_s);
  *fy = MovingAverage(ButterworthLowPass(ay, dt, p.cutoff_hz, p.order, p.zero_phase), dt,
                      p.window_lat_s);
}

// Statistics of the samples [lo, hi) at or above the speed threshold.
R117Spread Stats(const std::vector<double>& time, const std::vector<double>& speed,
                 const std::vector<double>& fx, const std::vector<double>& fy, std::size_t lo,
                 std::size_t hi, double min_speed) {
  R117Spread r;
  const double dt = time.size() > 1 ? time[1] - time[0] : 0.0;
  double sx = 0.0, sy = 0.0;
  for (std::size_t i = lo; i < hi; ++i) {
    if (!(speed[i] >= min_speed)) continue;
    ++r.samples;
    sx += fx[i];
    sy += fy[i];
    r.distance_m += speed[i] * dt;
  }
  if (r.samples == 0) return r;
  const double n = static_cast<double>(r.samples);
  r.mean_long = sx / n;
  r.mean_lat = sy / n;
  double vx = 0.0, vy = 0.0;
  for (std::size_t i = lo; i < hi; ++i) {
    if (!(speed[i] >= min_speed)) continue;
    vx += (fx[i] - r.mean_long) * (fx[i] - r.mean_long);
    vy += (fy[i] - r.mean_lat) * (fy[i] - r.mean_lat);
  }
  r.sigma_long = std::sqrt(vx / n);
  r.sigma_lat = std::sqrt(vy / n);
  return r;
}

}  // namespace

double ButterworthGain(double f_hz, double cutoff_hz, int order) {
  return 1.0 / std::sqrt(1.0 + std::pow(f_hz / cutoff_hz, 2.0 * order));
}

std::vector<double> ButterworthLowPass(const std::vector<double>& x, double dt, double cutoff_hz,
                                       int order, bool zero_phase) {
  const std::vector<Biquad> sections = ButterworthSections(dt, cutoff_hz, order);
  std::vector<double> y = x;
  RunSections(sections, &y, false);
  if (zero_phase) RunSections(sections, &y, true);
  return y;
}

std::vector<double> MovingAverage(const std::vector<double>& x, double dt, double window_s) {
  if (!(dt > 0.0)) throw std::invalid_argument("moving average: dt must be > 0");
  if (!(window_s > dt) || x.empty()) return x;
  auto n = static_cast<std::size_t>(std::llround(window_s / dt));
  if (n % 2 == 0) ++n;
  const std::size_t m = n / 2;  // half-width in samples
  std::vector<double> prefix(x.size() + 1, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) prefix[i + 1] = prefix[i] + x[i];
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t h = std::min({m, i, x.size() - 1 - i});
    y[i] = (prefix[i + h + 1] - prefix[i - h]) / static_cast<double>(2 * h + 1);
  }
  return y;
}

R117Spread ProcessR117(const std::vector<double>& time, const std::vector<double>& speed,
                       const std::vector<double>& ax, const std::vector<double>& ay,
                       const R117Processing& processing) {
  std::vector<double> fx, fy;
  Filtered(time, speed, ax, ay, processing, &fx, &fy);
  const R117Spread r =
      Stats(time, speed, fx, fy, 0, time.size(), processing.min_speed_kmh * common::kKmhToMs);
  if (r.samples == 0) {
    throw std::invalid_argument("R117 processing: no sample at or above " +
                                std::to_string(processing.min_speed_kmh) + " km/h");
  }
  return r;
}

std::vector<R117Spread> ProcessR117Sections(const std::vector<double>& time,
                                            const std::vector<double>& speed,
                                            const std::vector<double>& ax,
                                            const std::vector<double>& ay,
                                            const std::vector<double>& section_end_times,
                                            const R117Processing& processing) {
  std::vector<double> fx, fy;
  Filtered(time, speed, ax, ay, processing, &fx, &fy);
  std::vector<R117Spread> out;
  std::size_t lo = 0;
  for (double end : section_end_times) {
    std::size_t hi = lo;
    while (hi < time.size() && time[hi] < end) ++hi;
    out.push_back(Stats(time, speed, fx, fy, lo, hi, processing.min_speed_kmh * common::kKmhToMs));
    lo = hi;
  }
  return out;
}

const char* R117SectionKindName(R117SectionKind kind) {
  switch (kind) {
    case R117SectionKind::kUrban:
      return "urban";
    case R117SectionKind::kRural:
      return "rural";
    case R117SectionKind::kMotorway:
      return "motorway";
  }
  return "?";
}

R117SectionParams DefaultR117SectionParams(R117SectionKind kind) {
  R117SectionParams p;
  switch (kind) {
    case R117SectionKind::kUrban:
      // Town streets: 30-50 km/h limits, blocks of 60-250 m, junction turns of 45-90 deg on
      // radii of 12-40 m, two stops per km (traffic lights, junctions) of 5-30 s. Targets inside
      // the R117 urban ranges (sigma_long 0.45-0.90, sigma_lat 0.40-1.20).
      p = {30, 50, 30, 150, 15, 50, 45, 100, 0.3, 2.0, 5, 30, 0.55, 1.05, 1.0, 2.0};
      break;
    case R117SectionKind::kRural:
      // Country roads: 60-90 km/h, straights of 150-800 m, bends of 20-90 deg on 60-300 m,
      // a stop every 5 km (junction). No published range; targets between the other two.
      p = {60, 90, 80, 400, 50, 250, 20, 90, 0.35, 0.2, 5, 20, 0.40, 0.95, 0.8, 2.0};
      break;
    case R117SectionKind::kMotorway:
      // Motorway: 100-130 km/h, straights of 0.5-2 km, bends of 10-40 deg on 600-1500 m, no
      // stop. Targets inside the R117 motorway ranges (0.10-0.45, 0.15-1.00).
      p = {100, 130, 200, 1000, 400, 1000, 15, 45, 0.4, 0.0, 0, 0, 0.22, 0.65, 0.5, 1.0};
      break;
  }
  return p;
}

void SampleRouteAccelerations(const Route& route, double dt, std::vector<double>* time,
                              std::vector<double>* speed, std::vector<double>* ax,
                              std::vector<double>* ay) {
  if (!(dt > 0.0)) throw std::invalid_argument("sample step must be > 0");
  time->clear();
  speed->clear();
  ax->clear();
  ay->clear();
  const auto n = static_cast<std::size_t>(std::floor(route.Duration() / dt + 1e-9)) + 1;
  std::size_t seg = 0;  // segment [time[seg], time[seg+1]] holding t
  double s_seg = 0.0;   // distance at time[seg]
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (seg + 2 < route.time.size() && route.time[seg + 1] <= t) {
      s_seg +=
          0.5 * (route.speed[seg] + route.speed[seg + 1]) * (route.time[seg + 1] - route.time[seg]);
      ++seg;
    }
    double v = route.speed.back(), a = 0.0, s = s_seg;
    if (route.time.size() >= 2) {
      const double t0 = route.time[seg], t1 = route.time[seg + 1];
      const double tau = std::min(t, t1) - t0;
      a = t < t1 ? (route.speed[seg + 1] - route.speed[seg]) / (t1 - t0) : 0.0;
      v = route.speed[seg] + a * tau;
      s = s_seg + route.speed[seg] * tau + 0.5 * a * tau * tau + (t > t1 ? v * (t - t1) : 0.0);
    }
    time->push_back(t);
    speed->push_back(v);
    ax->push_back(a);
    ay->push_back(v * v * route.CurvatureAt(s));
  }
}

namespace {

// The random draws of one straight-plus-curve element of a section (fixed while the levels
// are adjusted).
struct ElementDraw {
  double straight_m, limit_ms, turn_rad, radius_m, sign, stop_u, dwell_s;
};

struct SectionDraws {
  std::vector<ElementDraw> elements;
  double final_straight_m = 0.0;
};

SectionDraws DrawSection(std::mt19937_64& rng, const R117SectionParams& p, double length) {
  SectionDraws d;
  double s = 0.0;
  for (;;) {
    ElementDraw e{};
    e.straight_m = Between(Uniform(rng), p.straight_min_m, p.straight_max_m);
    e.limit_ms = Between(Uniform(rng), p.speed_min_kmh, p.speed_max_kmh) * common::kKmhToMs;
    e.turn_rad = Between(Uniform(rng), p.turn_min_deg, p.turn_max_deg) * std::numbers::pi / 180.0;
    e.radius_m = Between(Uniform(rng), p.radius_min_m, p.radius_max_m);
    e.sign = Uniform(rng) < 0.5 ? -1.0 : 1.0;
    e.stop_u = Uniform(rng);
    e.dwell_s = Between(Uniform(rng), p.stop_dwell_min_s, p.stop_dwell_max_s);
    const double curve = e.turn_rad * e.radius_m;  // clothoids and arc together
    // The last elements are shortened to fit, so that the section does not end on one long
    // straight (which would dilute its spreads): the straight is cut to leave room for the
    // curve and a final straight of at least straight_min_m.
    const double room = length - s - curve - p.straight_min_m;
    if (room < p.straight_min_m) break;
    e.straight_m = std::min(e.straight_m, room);
    s += e.straight_m + curve;
    d.elements.push_back(e);
  }
  d.final_straight_m = std::max(length - s, 1.0);
  return d;
}

// The section's route for given levels: path from the draws, limits per straight (a curve keeps
// the limit of the straight before it), stops at the end of straights, the speed planned under
// the limits, then each stop's dwell inserted as a hold.
Route BuildSection(const std::string& name, const SectionDraws& d, const R117SectionParams& p,
                   double accel, double lateral) {
  DistanceProfile prof;
  std::vector<double> dwell;  // per stop, in order
  const auto add = [&](double s, double kappa, double v) {
    prof.distance.push_back(s);
    prof.curvature.push_back(kappa);
    prof.grade.push_back(0.0);
    prof.speed.push_back(v);
  };
  constexpr double kJoin = 0.1;  // [m] a speed-limit change between two samples this far apart
  double s = 0.0;
  for (std::size_t i = 0; i < d.elements.size(); ++i) {
    const ElementDraw& e = d.elements[i];
    add(i == 0 ? 0.0 : s + kJoin, 0.0, e.limit_ms);
    s = prof.distance.back();
    const double end = s + e.straight_m;
    // Stop (urban, rural): probability stops_per_km times the element length, at 2 m before
    // the end of the straight, the limit going to 0 over 0.5 m either side.
    const double element_km = (e.straight_m + e.turn_rad * e.radius_m) / 1000.0;
    if (e.stop_u < p.stops_per_km * element_km && e.straight_m > 5.0) {
      add(end - 2.5, 0.0, e.limit_ms);
      add(end - 2.0, 0.0, 0.0);
      add(end - 1.5, 0.0, e.limit_ms);
      dwell.push_back(e.dwell_s);
    }
    add(end, 0.0, e.limit_ms);
    // Curve: clothoid in (curvature 0 -> k over lc), arc (k over la), clothoid out.
    const double kappa = e.sign / e.radius_m;
    const double lc = 0.5 * p.clothoid_fraction * e.turn_rad * e.radius_m;
    const double la = (1.0 - p.clothoid_fraction) * e.turn_rad * e.radius_m;
    add(end + lc, kappa, e.limit_ms);
    add(end + lc + la, kappa, e.limit_ms);
    add(end + 2.0 * lc + la, 0.0, e.limit_ms);
    s = end + 2.0 * lc + la;
  }
  const double v_last =
      d.elements.empty() ? p.speed_min_kmh * common::kKmhToMs : d.elements.back().limit_ms;
  add(d.elements.empty() ? 0.0 : s + kJoin, 0.0, v_last);
  add(prof.distance.back() + d.final_straight_m, 0.0, v_last);

  DrivingLimits limits;
  limits.max_acceleration = accel;
  limits.max_deceleration = accel;
  limits.max_lateral = lateral;
  limits.step = 1.0;
  Route planned = RouteFromDistanceProfile(name, prof, SpeedMode::kLimit, limits, "R117 generator");
  // Dwell at each interior standstill (one grid point of speed 0 per stop).
  Route out = planned;
  out.time.clear();
  out.speed.clear();
  std::size_t stop = 0;
  double shift = 0.0;
  for (std::size_t i = 0; i < planned.time.size(); ++i) {
    out.time.push_back(planned.time[i] + shift);
    out.speed.push_back(planned.speed[i]);
    const bool interior = i > 0 && i + 1 < planned.time.size();
    if (interior && planned.speed[i] == 0.0 && stop < dwell.size()) {
      shift += dwell[stop++];
      if (dwell[stop - 1] > 0.0) {
        out.time.push_back(planned.time[i] + shift);
        out.speed.push_back(0.0);
      }
    }
  }
  out.Validate();
  return out;
}

R117Spread SpreadOf(const Route& route, const R117Options& o) {
  std::vector<double> t, v, ax, ay;
  SampleRouteAccelerations(route, o.sample_dt_s, &t, &v, &ax, &ay);
  return ProcessR117(t, v, ax, ay, o.processing);
}

void CheckParams(const char* kind, const R117SectionParams& p) {
  const auto range = [&](double lo, double hi, double min, const char* what) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo < min || hi < lo) {
      throw std::invalid_argument(
          std::string("R117 ") + kind + " " + what +
          ": expected a range with min <= max (and min >= " + std::to_string(min) + ")");
    }
  };
  range(p.speed_min_kmh, p.speed_max_kmh, 10.0, "speed range");
  range(p.straight_min_m, p.straight_max_m, 10.0, "straight length range");
  range(p.radius_min_m, p.radius_max_m, 5.0, "radius range");
  range(p.turn_min_deg, p.turn_max_deg, 0.0, "turn range");
  range(p.stop_dwell_min_s, p.stop_dwell_max_s, 0.0, "stop dwell range");
  if (!(p.clothoid_fraction >= 0.0 && p.clothoid_fraction <= 1.0) || !(p.stops_per_km >= 0.0) ||
      !(p.target_sigma_long > 0.0) || !(p.target_sigma_lat > 0.0) || !(p.accel_initial > 0.0) ||
      !(p.lateral_initial > 0.0)) {
    throw std::invalid_argument(std::string("R117 ") + kind +
                                ": expected clothoid_fraction in 0..1, stops_per_km >= 0 and "
                                "positive targets and initial levels");
  }
}

}  // namespace

R117Route GenerateR117Route(const R117Options& options) {
  R117Options o = options;
  if (o.kinds.empty() && o.lengths_m.empty()) {
    using K = R117SectionKind;
    o.kinds = {K::kUrban, K::kRural, K::kMotorway, K::kRural, K::kUrban, K::kMotorway};
    o.lengths_m = {9000, 9000, 12000, 9000, 9000, 12000};
  }
  if (o.kinds.size() != o.lengths_m.size() || o.kinds.empty()) {
    throw std::invalid_argument("R117 generator: expected as many section lengths as kinds (" +
                                std::to_string(o.kinds.size()) + " kinds, " +
                                std::to_string(o.lengths_m.size()) + " lengths), at least one");
  }
  for (double l : o.lengths_m) {
    if (!(l >= 100.0) || !std::isfinite(l)) {
      throw std::invalid_argument("R117 generator: section lengths must be finite and >= 100 m");
    }
  }
  if (o.adjust_iterations < 0 || !(o.sample_dt_s > 0.0) || !(o.sample_dt_s <= 0.1)) {
    throw std::invalid_argument(
        "R117 generator: adjust_iterations >= 0 and 0 < sample_dt_s <= 0.1 s expected");
  }
  CheckParams("urban", o.urban);
  CheckParams("rural", o.rural);
  CheckParams("motorway", o.motorway);

  std::mt19937_64 rng(o.seed);
  R117Route out;
  out.whole.name = "r117";
  out.whole.source = "R117 generator, seed " + std::to_string(o.seed);
  double t0 = 0.0, s0 = 0.0;
  for (std::size_t k = 0; k < o.kinds.size(); ++k) {
    const R117SectionKind kind = o.kinds[k];
    const R117SectionParams& p = kind == R117SectionKind::kUrban   ? o.urban
                                 : kind == R117SectionKind::kRural ? o.rural
                                                                   : o.motorway;
    const SectionDraws draws = DrawSection(rng, p, o.lengths_m[k]);
    const std::string name =
        std::string("r117_") + std::to_string(k) + "_" + R117SectionKindName(kind);
    double accel = p.accel_initial, lateral = p.lateral_initial;
    Route route = BuildSection(name, draws, p, accel, lateral);
    R117Spread spread = SpreadOf(route, o);
    // Multiplicative updates: sigma_lat grows about as lateral^0.75 (a curve driven at the
    // lateral level takes a time ~ level^-1/2), sigma_long about as accel^0.5 (a speed change
    // lasts ~ 1/accel), hence the exponents 4/3 and 2, damped to 1 and 1.5; levels kept within
    // 0.05..5 m/s^2.
    for (int it = 0; it < o.adjust_iterations; ++it) {
      accel = std::clamp(accel * std::pow(p.target_sigma_long / spread.sigma_long, 1.5), 0.05, 5.0);
      lateral = std::clamp(lateral * (p.target_sigma_lat / spread.sigma_lat), 0.05, 4.0);
      route = BuildSection(name, draws, p, accel, lateral);
      spread = SpreadOf(route, o);
    }
    R117Section section;
    section.kind = kind;
    section.start_time_s = t0;
    section.start_distance_m = s0;
    section.accel_level = accel;
    section.lateral_level = lateral;
    section.spread = spread;
    t0 += route.Duration();
    s0 += route.distance.back();
    section.route = std::move(route);
    out.sections.push_back(std::move(section));
  }
  // The sections joined end to start (each starts and ends at rest on a straight).
  std::vector<Route> parts;
  for (const R117Section& sec : out.sections) parts.push_back(sec.route);
  const std::string whole_name = out.whole.name, whole_source = out.whole.source;
  out.whole = JoinRoutes(parts);
  out.whole.name = whole_name;
  out.whole.source = whole_source;
  out.whole.Validate();
  out.spread = SpreadOf(out.whole, o);
  return out;
}

}  // namespace tirewear::road
