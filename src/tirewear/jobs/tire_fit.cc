#include "tirewear/jobs/tire_fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "tirewear/common/errors.h"
#include "tirewear/jobs/bobyqa.h"
#include "tirewear/tire/magic_formula.h"

namespace tirewear::jobs {
namespace {

constexpr double kTemperature = 293.15;      // K: the hardness table is constant, any value does
constexpr double kSpeed = 10.0;              // m/s: the fitted friction is constant in speed
constexpr double kSmallSlip = 1e-6;          // slip of the stiffness evaluation (adhesion)
constexpr double kSlidingSlipRatio = 1.0;    // full sliding (theta sigma >> 1 for any tire here)
constexpr double kSlidingSlipAngle = 0.6;    // rad, full sliding likewise
constexpr double kDefaultDeflection = 0.08;  // ESTIMATE: deflection at FNOMIN / R0 (see notes)
constexpr double kTreadDensity = 1150.0;     // kg/m^3. ESTIMATE: filled tread rubber

using Stage = BobyqaStage;

// The stages minimise by BOBYQA (jobs/bobyqa.h).
int Minimise(Stage& stage, std::vector<double>& x, const std::vector<double>& lo,
             const std::vector<double>& hi, int max_evaluations) {
  return MinimiseBobyqa(stage, x, lo, hi, max_evaluations);
}

double Square(double v) { return v * v; }

// The condition the fit evaluates the brush at: load [N], pressure [Pa], camber 0, new tread.
tire::TireCondition FitCondition(double load, double pressure) {
  tire::TireCondition c;
  c.load = load;
  c.pressure = pressure;
  c.surface_temperature = kTemperature;
  c.bulk_temperature = kTemperature;
  return c;
}

// Mean contact pressure of the brush's footprint at one load [Pa] (flat road, camber 0).
double MeanPressure(const tire::BrushTireParams& b, double load, double pressure) {
  tire::Footprint f;
  tire::ComputeFootprint(b.structure, load, pressure, 0.0, 0.0, {}, &f);
  return load / (f.area * f.net_to_gross);
}

}  // namespace

double LogLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += std::log(x[i]);
    my += std::log(y[i]);
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = std::log(x[i]) - mx;
    sxy += dx * (std::log(y[i]) - my);
    sxx += dx * dx;
  }
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

TireFitPoint EvaluateBrush(const tire::BrushTireParams& brush, double load, double pressure) {
  tire::BrushTire t(brush);
  t.Prepare(FitCondition(load, pressure));
  TireFitPoint p;
  p.load = load;
  tire::TireSlip s;
  s.speed = kSpeed;
  s.slip_ratio = kSmallSlip;
  p.kx_brush = t.Evaluate(s).fx / (kSmallSlip / (1.0 + kSmallSlip));
  s.slip_ratio = kSlidingSlipRatio;
  p.fx_peak_brush = std::abs(t.Evaluate(s).fx);
  s.slip_ratio = 0.0;
  s.slip_angle = kSmallSlip;
  p.ky_brush = -t.Evaluate(s).fy / std::tan(kSmallSlip);
  s.slip_angle = kSlidingSlipAngle;
  p.fy_peak_brush = std::abs(t.Evaluate(s).fy);
  return p;
}

namespace {

// The load exponents of K_x and K_y, Magic Formula and brush, over the result's points.
void SetExponents(TireFitResult* r) {
  std::vector<double> loads, kx_mf, kx_b, ky_mf, ky_b;
  for (const TireFitPoint& p : r->points) {
    loads.push_back(p.load);
    kx_mf.push_back(p.kx_mf);
    kx_b.push_back(p.kx_brush);
    ky_mf.push_back(p.ky_mf);
    ky_b.push_back(p.ky_brush);
  }
  r->kx_exponent_mf = LogLogSlope(loads, kx_mf);
  r->kx_exponent_brush = LogLogSlope(loads, kx_b);
  r->ky_exponent_mf = LogLogSlope(loads, ky_mf);
  r->ky_exponent_brush = LogLogSlope(loads, ky_b);
}

}  // namespace

TireFitResult FitBrushTire(const tire::TirParameters& tir, const TireFitOptions& options) {
  if (options.load_factors.size() < 2) {
    throw std::invalid_argument("fit-tire: at least two load factors are needed");
  }
  if (!(options.tread_depth > 0.0) || !(options.shore_a > 0.0 && options.shore_a < 100.0) ||
      options.num_strips < 1 || options.num_elements < 2) {
    throw std::invalid_argument("fit-tire: bad options (tread depth, hardness or grid)");
  }
  TireFitResult r;
  auto& notes = r.notes;
  if (tir.version == tire::MfVersion::kMf52) {
    notes.push_back(
        "MF 5.2 file: its equations are checked by hand only (no published "
        "reference outputs in the test data)");
  }
  const tire::MagicFormula mf(tir);
  const double r0 = tir.Get("UNLOADED_RADIUS");
  const double fz0 = tir.Get("FNOMIN") * tir.Get("LFZO");
  const double nompres = tir.Get("NOMPRES");
  r.nominal_load = fz0;
  r.pressure =
      options.pressure > 0.0
          ? options.pressure
          : (tir.Has("INFLPRES") && tir.Get("INFLPRES") > 0.0 ? tir.Get("INFLPRES") : nompres);
  if (!(r.pressure > 0.0)) {
    throw common::InputError(tir.file, 0, "NOMPRES",
                             "the fit needs an inflation pressure: the file gives neither "
                             "INFLPRES nor NOMPRES; pass --pressure-kpa");
  }
  if (tir.Get("LMUV") != 0.0) {
    notes.push_back(fmt::format(
        "LMUV = {:.6g}: the Magic Formula's friction falls with sliding speed; the fitted "
        "friction is constant in speed (not transferred)",
        tir.Get("LMUV")));
  }

  // Geometry from the file.
  tire::BrushTireParams& b = r.brush;
  auto& st = b.structure;
  st.unloaded_radius = r0;
  if (tir.Get("WIDTH") > 0.0) {
    st.tread_width = tir.Get("WIDTH");
    notes.push_back("tread_width = WIDTH of the file (the section width; ESTIMATE of the tread)");
  } else {
    st.tread_width = 0.9 * r0;
    notes.push_back("tread_width: ESTIMATE 0.9 R0 (the file gives no WIDTH)");
  }
  st.tread_depth = options.tread_depth;
  st.tread_density = kTreadDensity;
  st.net_to_gross = 1.0;
  notes.push_back(fmt::format(
      "tread_depth {:.3g} mm, hardness {:.3g} Shore A, density {:.4g} kg/m^3, net_to_gross 1: "
      "ESTIMATE (a .tir carries no tread data; the fitted carcass stiffnesses absorb them)",
      options.tread_depth * 1e3, options.shore_a, kTreadDensity));
  // k_z(p) = C_z (1 + PFZ1 dpi), dpi = (p - p0)/p0 (MF 6.1 vertical stiffness, Besselink et al.
  // 2010): linear in p, so k_z0 = C_z (1 - PFZ1), k_zp = C_z PFZ1 / p0.
  double cz = tir.Get("VERTICAL_STIFFNESS");
  if (!(cz > 0.0)) {
    cz = fz0 / (kDefaultDeflection * r0);
    notes.push_back(fmt::format(
        "vertical stiffness: ESTIMATE {:.4g} N/mm, a deflection of {:.0f} % of R0 at FNOMIN "
        "(the file gives no VERTICAL_STIFFNESS)",
        cz * 1e-3, kDefaultDeflection * 100.0));
  }
  const double pfz1 = tir.Get("PFZ1");
  st.vertical_stiffness_base = cz * (1.0 - pfz1);
  st.vertical_stiffness_per_pressure = nompres > 0.0 ? cz * pfz1 / nompres : 0.0;
  if (st.vertical_stiffness_base < 0.0) {  // PFZ1 > 1: keep k_z(p) at the fit pressure
    st.vertical_stiffness_base = st.VerticalStiffness(r.pressure);
    st.vertical_stiffness_per_pressure = 0.0;
  }
  st.crown_exponent = 2.0;
  st.num_strips = options.num_strips;
  st.contact_length = tire::ContactLengthModel::kSwift;
  if (tir.Get("Q_RA1") > 0.0 || tir.Get("Q_RA2") > 0.0) {
    st.contact_length_sqrt = tir.Get("Q_RA1");
    st.contact_length_linear = std::max(0.0, tir.Get("Q_RA2"));
    notes.push_back("contact length: Q_RA1, Q_RA2 of the file (MF-Swift law)");
  } else {
    st.contact_length_sqrt = std::sqrt(2.0);
    st.contact_length_linear = 0.0;
    notes.push_back(
        "contact length: q_a1 = sqrt(2), q_a2 = 0 (the chord's leading term; the file's "
        "Q_RA1, Q_RA2 are 0)");
  }
  b.patch.num_elements = options.num_elements;
  b.rubber.hardness_temperature = {273.15, 373.15};
  b.rubber.hardness_shore_a = {options.shore_a, options.shore_a};
  b.friction.model = tire::FrictionModel::kConstant;

  // The Magic Formula targets.
  for (double factor : options.load_factors) {
    tire::MfInput in;
    in.fz_n = factor * fz0;
    in.vx_mps = tir.Get("LONGVL") > 0.0 ? tir.Get("LONGVL") : kSpeed;
    in.p_pa = r.pressure;
    const tire::MfOutput out = mf.Evaluate(in);
    // ISO-W: K_xk > 0, K_ya < 0, D > 0 for a tire; anything else (a pressure polynomial far
    // outside its range, absent coefficients) is no tire to fit.
    const auto refuse = [&](const char* key, const char* what, double v) {
      const auto line = tir.line_of.find(key);
      throw common::InputError(
          tir.file, line == tir.line_of.end() ? 0 : line->second, key,
          fmt::format("at F_z = {:.6g} N and {:.6g} kPa the Magic Formula gives {} = {:.6g}; "
                      "the fit needs {}",
                      in.fz_n, r.pressure * 1e-3, what, v,
                      "K_x > 0, K_y < 0 (ISO-W) and positive peaks (check the coefficients and "
                      "--pressure-kpa)"));
    };
    if (!(out.kxk > 0.0) || !std::isfinite(out.kxk)) refuse("PKX1", "K_xk", out.kxk);
    if (!(out.kya < 0.0) || !std::isfinite(out.kya)) refuse("PKY1", "K_ya", out.kya);
    if (!(out.dx > 0.0) || !std::isfinite(out.dx)) refuse("PDX1", "D_x", out.dx);
    if (!(out.dy > 0.0) || !std::isfinite(out.dy)) refuse("PDY1", "D_y", out.dy);
    TireFitPoint p;
    p.load = in.fz_n;
    p.kx_mf = out.kxk;
    p.ky_mf = -out.kya;
    p.fx_peak_mf = out.dx;
    p.fy_peak_mf = out.dy;
    r.points.push_back(p);
  }

  // Stage 1: stiffnesses. x = (ln c_carcass, ln c_carcass,y, ln K_cx, ln K_cy, crown drop/R0).
  // The linear slip stiffness of the patch at N_x elements is the continuous brush value times (1 -
  // 1/N_x) (the discrete oracle of tire/test/contact_patch_test.cc), so the fit needs no march.
  const double discrete = 1.0 - 1.0 / options.num_elements;
  Stage stiffness;
  stiffness.f = [&](const std::vector<double>& x) {
    tire::BrushTireParams t = b;
    t.carcass_stiffness = std::exp(x[0]);
    t.carcass_stiffness_y = std::exp(x[1]);
    t.carcass_slip_stiffness_x = std::exp(x[2]);
    t.carcass_slip_stiffness_y = std::exp(x[3]);
    t.structure.crown_drop = x[4] * r0;
    tire::BrushTire tire(t);
    double sum = 0.0;
    for (const TireFitPoint& p : r.points) {
      tire.Prepare(FitCondition(p.load, r.pressure));
      sum += Square(std::log(tire.slip_stiffness_x() * discrete / p.kx_mf));
      sum += Square(std::log(tire.slip_stiffness_y() * discrete / p.ky_mf));
    }
    return sum;
  };
  std::vector<double> x1 = {std::log(1e8), std::log(1e8), std::log(100.0 * fz0),
                            std::log(100.0 * fz0), 0.02};
  Minimise(stiffness, x1,
           {std::log(1e6), std::log(1e6), std::log(1.0 * fz0), std::log(1.0 * fz0), 0.0},
           {std::log(1e11), std::log(1e11), std::log(1e5 * fz0), std::log(1e5 * fz0), 0.1},
           options.max_evaluations);
  b.carcass_stiffness = std::exp(x1[0]);
  b.carcass_stiffness_y = std::exp(x1[1]);
  b.carcass_slip_stiffness_x = std::exp(x1[2]);
  b.carcass_slip_stiffness_y = std::exp(x1[3]);
  st.crown_drop = x1[4] * r0;

  // Stage 2: friction. x = (ln mu, n_q, ln rho), mu at the mean contact pressure at FNOMIN.
  b.friction.reference_pressure = MeanPressure(b, fz0, r.pressure);
  Stage friction;
  friction.f = [&](const std::vector<double>& x) {
    tire::BrushTireParams t = b;
    t.friction.mu_constant = std::exp(x[0]);
    t.friction.pressure_exponent = x[1];
    t.friction.lateral_ratio = std::exp(x[2]);
    double sum = 0.0;
    for (const TireFitPoint& p : r.points) {
      const TireFitPoint e = EvaluateBrush(t, p.load, r.pressure);
      sum += Square(std::log(e.fx_peak_brush / p.fx_peak_mf));
      sum += Square(std::log(e.fy_peak_brush / p.fy_peak_mf));
    }
    return sum;
  };
  std::vector<double> x2 = {0.0, 0.1, 0.0};
  Minimise(friction, x2, {std::log(0.1), 0.0, std::log(0.3)}, {std::log(5.0), 1.0, std::log(3.0)},
           options.max_evaluations);
  b.friction.mu_constant = std::exp(x2[0]);
  b.friction.pressure_exponent = x2[1];
  b.friction.lateral_ratio = std::exp(x2[2]);
  r.evaluations = stiffness.evaluations + friction.evaluations;

  // The fitted brush at each load, through the patch.
  for (TireFitPoint& p : r.points) {
    const TireFitPoint e = EvaluateBrush(b, p.load, r.pressure);
    p.kx_brush = e.kx_brush;
    p.ky_brush = e.ky_brush;
    p.fx_peak_brush = e.fx_peak_brush;
    p.fy_peak_brush = e.fy_peak_brush;
  }
  SetExponents(&r);
  return r;
}

TireFitResult FitCarcass(const tire::TirParameters& tir, const tire::BrushTireParams& tire,
                         double pressure, double nominal_load, double temperature,
                         const std::vector<double>& load_factors) {
  if (load_factors.size() < 2 || !(pressure > 0.0) || !(nominal_load > 0.0) ||
      !(temperature > 0.0)) {
    throw std::invalid_argument(
        "fit-tire --carcass-of: needs two or more loads, a positive load, pressure and "
        "temperature");
  }
  if (tir.version == tire::MfVersion::kMf52) {
    throw common::InputError(tir.file, 0, "FITTYP", "the carcass fit needs MF 6.1 or 6.2");
  }
  const tire::MagicFormula mf(tir);
  TireFitResult r;
  r.brush = tire;
  r.pressure = pressure;
  r.nominal_load = nominal_load;
  for (double factor : load_factors) {
    tire::MfInput in;
    in.fz_n = factor * nominal_load;
    in.vx_mps = tir.Get("LONGVL") > 0.0 ? tir.Get("LONGVL") : kSpeed;
    in.p_pa = pressure;
    const tire::MfOutput out = mf.Evaluate(in);
    if (!(out.kxk > 0.0) || !(out.kya < 0.0) || !std::isfinite(out.kxk + out.kya)) {
      throw common::InputError(
          tir.file, 0, "PKX1",
          fmt::format("at F_z = {:.6g} N and {:.6g} kPa the Magic Formula gives K_x = {:.6g}, "
                      "K_y = {:.6g}; the fit needs K_x > 0, K_y < 0 (ISO-W)",
                      in.fz_n, pressure * 1e-3, out.kxk, out.kya));
    }
    TireFitPoint p;
    p.load = in.fz_n;
    p.kx_mf = out.kxk;
    p.ky_mf = -out.kya;
    r.points.push_back(p);
  }
  const double discrete = 1.0 - 1.0 / tire.patch.num_elements;
  auto condition = [&](double load) {
    tire::TireCondition c = FitCondition(load, pressure);
    c.surface_temperature = c.bulk_temperature = temperature;
    return c;
  };
  Stage stiffness;
  stiffness.f = [&](const std::vector<double>& x) {
    tire::BrushTireParams t = tire;
    t.carcass_stiffness = std::exp(x[0]);
    t.carcass_stiffness_y = std::exp(x[1]);
    t.carcass_slip_stiffness_x = std::exp(x[2]);
    t.carcass_slip_stiffness_y = std::exp(x[3]);
    tire::BrushTire b(t);
    double sum = 0.0;
    for (const TireFitPoint& p : r.points) {
      b.Prepare(condition(p.load));
      sum += Square(std::log(b.slip_stiffness_x() * discrete / p.kx_mf));
      sum += Square(std::log(b.slip_stiffness_y() * discrete / p.ky_mf));
    }
    return sum;
  };
  std::vector<double> x = {std::log(1e8), std::log(1e8), std::log(100.0 * nominal_load),
                           std::log(100.0 * nominal_load)};
  Minimise(
      stiffness, x,
      {std::log(1e6), std::log(1e6), std::log(1.0 * nominal_load), std::log(1.0 * nominal_load)},
      {std::log(1e11), std::log(1e11), std::log(1e5 * nominal_load), std::log(1e5 * nominal_load)},
      4000);
  r.evaluations = stiffness.evaluations;
  r.brush.carcass_stiffness = std::exp(x[0]);
  r.brush.carcass_stiffness_y = std::exp(x[1]);
  r.brush.carcass_slip_stiffness_x = std::exp(x[2]);
  r.brush.carcass_slip_stiffness_y = std::exp(x[3]);
  tire::BrushTire b(r.brush);
  for (TireFitPoint& p : r.points) {
    b.Prepare(condition(p.load));
    p.kx_brush = b.slip_stiffness_x() * discrete;
    p.ky_brush = b.slip_stiffness_y() * discrete;
  }
  SetExponents(&r);
  return r;
}

std::string CarcassFitToml(const TireFitResult& r, std::string_view source) {
  const auto& b = r.brush;
  std::string o;
  o += fmt::format(
      "# Carcass fitted by tirewear fit-tire --carcass-of to the K_x, K_y of {}\n"
      "# at {:.6g} kPa, loads around {:.6g} N (docs/tire_fit.md). Errors, 100 (brush / MF - 1):\n",
      source, r.pressure * 1e-3, r.nominal_load);
  o += "#   F_z [N]   K_x MF [kN]   err %   K_y MF [kN/rad]   err %\n";
  for (const TireFitPoint& p : r.points) {
    o += fmt::format("#   {:7.1f}   {:11.3f}  {:+6.2f}   {:15.3f}  {:+6.2f}\n", p.load,
                     p.kx_mf * 1e-3, 100.0 * (p.kx_brush / p.kx_mf - 1.0), p.ky_mf * 1e-3,
                     100.0 * (p.ky_brush / p.ky_mf - 1.0));
  }
  o += fmt::format(
      "# Load exponents (K ~ F_z^n): K_x {:.3f} (Magic Formula {:.3f}), K_y {:.3f} "
      "(Magic Formula {:.3f})\n[contact_patch]\n",
      r.kx_exponent_brush, r.kx_exponent_mf, r.ky_exponent_brush, r.ky_exponent_mf);
  o += fmt::format("carcass_stiffness_mpa_per_m = {:.4g}\n", b.carcass_stiffness * 1e-6);
  o += fmt::format("carcass_stiffness_y_mpa_per_m = {:.4g}\n", b.carcass_stiffness_y * 1e-6);
  o += fmt::format("carcass_slip_stiffness_x_kn = {:.4g}\n", b.carcass_slip_stiffness_x * 1e-3);
  o += fmt::format("carcass_slip_stiffness_y_kn_per_rad = {:.4g}\n",
                   b.carcass_slip_stiffness_y * 1e-3);
  return o;
}

std::string TireFitToml(const TireFitResult& r, std::string_view source) {
  const auto& b = r.brush;
  const auto& st = b.structure;
  std::string o;
  o += fmt::format("# Brush tire fitted to the Magic Formula file {} by tirewear fit-tire\n",
                   source);
  o += fmt::format(
      "# at {:.6g} kPa and camber 0 (docs/tire_fit.md). Paste these sections into a"
      " scenario.\n",
      r.pressure * 1e-3);
  o += "# Fit errors, 100 (brush / Magic Formula - 1) [%], at each load:\n";
  o += "#   F_z [N]     K_x     K_y  F_x,peak  F_y,peak\n";
  const auto pct = [](double brush, double mf) { return 100.0 * (brush / mf - 1.0); };
  for (const TireFitPoint& p : r.points) {
    o += fmt::format("#   {:8.1f}  {:+6.2f}  {:+6.2f}  {:+8.2f}  {:+8.2f}\n", p.load,
                     pct(p.kx_brush, p.kx_mf), pct(p.ky_brush, p.ky_mf),
                     pct(p.fx_peak_brush, p.fx_peak_mf), pct(p.fy_peak_brush, p.fy_peak_mf));
  }
  o += fmt::format(
      "# Load exponents (K ~ F_z^n): K_x {:.3f} (Magic Formula {:.3f}), K_y {:.3f} "
      "(Magic Formula {:.3f})\n",
      r.kx_exponent_brush, r.kx_exponent_mf, r.ky_exponent_brush, r.ky_exponent_mf);
  for (const std::string& n : r.notes) o += "# " + n + "\n";
  o += "# FIT: crown_drop_mm, carcass_stiffness_*, carcass_slip_stiffness_*, mu,\n";
  o += "# pressure_exponent and lateral_ratio are fitted to the file's K_x, K_y and peaks.\n\n";
  o += "[tire]\n";
  o += "model = \"brush\"\n";
  o += fmt::format("unloaded_radius_mm = {:.6g}\n", st.unloaded_radius * 1e3);
  o += fmt::format("tread_width_mm = {:.6g}\n", st.tread_width * 1e3);
  o += fmt::format("tread_depth_mm = {:.6g}\n", st.tread_depth * 1e3);
  o += fmt::format("tread_density_kg_m3 = {:.6g}\n", st.tread_density);
  o += fmt::format("net_to_gross = {:.6g}\n", st.net_to_gross);
  o +=
      fmt::format("vertical_stiffness_base_n_per_mm = {:.9g}\n", st.vertical_stiffness_base * 1e-3);
  o += fmt::format("vertical_stiffness_per_pressure_n_per_mm_per_kpa = {:.9g}\n",
                   st.vertical_stiffness_per_pressure);
  o += fmt::format("crown_drop_mm = {:.9g}\n", st.crown_drop * 1e3);
  o += fmt::format("crown_exponent = {:.6g}\n", st.crown_exponent);
  o += "contact_length = \"swift\"\n";
  o += fmt::format("contact_length_sqrt_coefficient = {:.9g}\n", st.contact_length_sqrt);
  o += fmt::format("contact_length_linear_coefficient = {:.9g}\n", st.contact_length_linear);
  o += fmt::format("num_strips = {}\n", st.num_strips);
  o += fmt::format("pressure_kpa = {:.9g}\n\n", r.pressure * 1e-3);
  o += "[contact_patch]\n";
  o += fmt::format("num_elements = {}\n", b.patch.num_elements);
  o += fmt::format("carcass_stiffness_mpa_per_m = {:.9g}\n", b.carcass_stiffness * 1e-6);
  o += fmt::format("carcass_stiffness_y_mpa_per_m = {:.9g}\n", b.carcass_stiffness_y * 1e-6);
  o += fmt::format("carcass_slip_stiffness_x_kn = {:.9g}\n", b.carcass_slip_stiffness_x * 1e-3);
  o += fmt::format("carcass_slip_stiffness_y_kn_per_rad = {:.9g}\n\n",
                   b.carcass_slip_stiffness_y * 1e-3);
  o += "[friction]\n";
  o += "model = \"constant\"\n";
  o += fmt::format("mu = {:.9g}\n", b.friction.mu_constant);
  o += fmt::format("pressure_exponent = {:.9g}\n", b.friction.pressure_exponent);
  o += fmt::format("reference_pressure_kpa = {:.9g}\n", b.friction.reference_pressure * 1e-3);
  o += fmt::format("lateral_ratio = {:.9g}\n\n", b.friction.lateral_ratio);
  o += "[rubber]\n";
  o += fmt::format("hardness_temperature_c = [{:.6g}, {:.6g}]\n",
                   b.rubber.hardness_temperature[0] - 273.15,
                   b.rubber.hardness_temperature[1] - 273.15);
  o += fmt::format("hardness_shore_a = [{:.6g}, {:.6g}]\n", b.rubber.hardness_shore_a[0],
                   b.rubber.hardness_shore_a[1]);
  return o;
}

}  // namespace tirewear::jobs
