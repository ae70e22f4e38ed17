#include "tirewear/jobs/tir_export.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "tirewear/common/errors.h"
#include "tirewear/io/tir_writer.h"
#include "tirewear/jobs/bobyqa.h"
#include "tirewear/sim/wheel_corner.h"
#include "tirewear/tire/brush_tire.h"
#include "tirewear/tire/magic_formula.h"

namespace tirewear::jobs {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kSmallSlip = 1e-6;            // slip of the stiffness evaluation (adhesion)
constexpr double kMaxSlipRatio = 0.3;          // fitted kappa range +-0.3
constexpr double kSlipRatioStep = 0.01;        //
constexpr double kMaxSlipAngle = 15.0 * kDeg;  // fitted alpha range +-15 deg
constexpr double kSlipAngleStep = 0.5 * kDeg;  //
constexpr double kSlidingSlipRatio = 1.0;      // full sliding, for the brush's peak
constexpr double kSlidingBrakeRatio = -0.9;    // braking, likewise
constexpr double kSlidingSlipAngle = 0.6;      // rad, likewise

using Stage = BobyqaStage;

// The stages minimise by BOBYQA (jobs/bobyqa.h).
int Minimise(Stage& stage, std::vector<double>& x, const std::vector<double>& lo,
             const std::vector<double>& hi, int max_evaluations) {
  return MinimiseBobyqa(stage, x, lo, hi, max_evaluations);
}

double Square(double v) { return v * v; }

// The brush's pure-slip curves at one load.
struct Sample {
  double slip = 0.0;  // kappa [-] or alpha [rad]
  double f = 0.0;     // F_x or F_y [N]
  double mz = 0.0;    // M_z [N m] (lateral only)
};
struct BrushData {
  double load = 0.0;
  double kx = 0.0, ky = 0.0, dx = 0.0, dy = 0.0, mz_peak = 0.0;
  std::vector<Sample> fx, fy;
};
struct CombinedSample {
  double kappa = 0.0, alpha = 0.0, fx = 0.0, fy = 0.0;
};

tire::TireCondition Condition(double load, double pressure, double temperature) {
  tire::TireCondition c;
  c.load = load;
  c.pressure = pressure;
  c.surface_temperature = temperature;
  c.bulk_temperature = temperature;
  return c;
}

const tire::TireForces& Eval(tire::BrushTire& t, double speed, double kappa, double alpha) {
  tire::TireSlip s;
  s.speed = speed;
  s.slip_ratio = kappa;
  s.slip_angle = alpha;
  return t.Evaluate(s);
}

BrushData SampleBrush(tire::BrushTire& t, double load, double pressure, double temperature,
                      double speed) {
  t.Prepare(Condition(load, pressure, temperature));
  BrushData d;
  d.load = load;
  d.kx = Eval(t, speed, kSmallSlip, 0.0).fx / kSmallSlip;
  d.ky = -Eval(t, speed, 0.0, kSmallSlip).fy / std::tan(kSmallSlip);
  const int nk = static_cast<int>(std::lround(kMaxSlipRatio / kSlipRatioStep));
  for (int i = -nk; i <= nk; ++i) {
    const double k = i * kSlipRatioStep;
    const double f = Eval(t, speed, k, 0.0).fx;
    d.fx.push_back({k, f, 0.0});
    d.dx = std::max(d.dx, std::abs(f));
  }
  const int na = static_cast<int>(std::lround(kMaxSlipAngle / kSlipAngleStep));
  for (int i = -na; i <= na; ++i) {
    const double a = i * kSlipAngleStep;
    const tire::TireForces& f = Eval(t, speed, 0.0, a);
    d.fy.push_back({a, f.fy, f.mz});
    d.dy = std::max(d.dy, std::abs(f.fy));
    d.mz_peak = std::max(d.mz_peak, std::abs(f.mz));
  }
  // Full sliding: driving kappa = 1, braking kappa = -0.9 (a locked wheel, kappa = -1, has no
  // rolling speed), alpha = +-0.6 rad.
  d.dx = std::max(d.dx, std::abs(Eval(t, speed, kSlidingSlipRatio, 0.0).fx));
  d.dx = std::max(d.dx, std::abs(Eval(t, speed, kSlidingBrakeRatio, 0.0).fx));
  for (double sgn : {-1.0, 1.0}) {
    d.dy = std::max(d.dy, std::abs(Eval(t, speed, 0.0, sgn * kSlidingSlipAngle).fy));
  }
  return d;
}

void Set(tire::TirParameters* p, const std::vector<const char*>& keys,
         const std::vector<double>& x) {
  for (std::size_t i = 0; i < keys.size(); ++i) p->values[keys[i]] = x[i];
}

tire::MfOutput Mf(const tire::MagicFormula& mf, double load, double kappa, double alpha,
                  double speed, double pressure) {
  tire::MfInput in;
  in.fz_n = load;
  in.kappa = kappa;
  in.alpha_rad = alpha;
  in.vx_mps = speed;
  in.p_pa = pressure;
  in.all_outputs = false;
  return mf.Evaluate(in);
}

// PD1, PD2 of D/F_z = PD1 + PD2 dfz by weighted linear least squares: residual D_MF/D - 1.
std::pair<double, double> FitPeak(const std::vector<BrushData>& data, double fz0, bool lateral) {
  double s11 = 0.0, s12 = 0.0, s22 = 0.0, b1 = 0.0, b2 = 0.0;
  for (const BrushData& d : data) {
    const double u = d.load / (lateral ? d.dy : d.dx);
    const double dfz = (d.load - fz0) / fz0;
    s11 += u * u;
    s12 += u * u * dfz;
    s22 += u * u * dfz * dfz;
    b1 += u;
    b2 += u * dfz;
  }
  const double det = s11 * s22 - s12 * s12;
  if (!(std::abs(det) > 0.0)) return {b1 / s11, 0.0};
  return {(b1 * s22 - b2 * s12) / det, (s11 * b2 - s12 * b1) / det};
}

// ISO metric size designation "205/55 R16" (also "245/40ZR18"): section width [m], aspect
// ratio [-] and rim radius [m] (rim diameter in inches / 2); false where the name is none.
bool ParseSize(const std::string& name, double* width, double* aspect, double* rim_radius) {
  // The pattern DDD / DD [letters]R DD (spaces allowed around '/' and before the rim digits,
  // letters case-insensitive), searched from every position; a hand scan rather than
  // std::regex, whose GCC 12 instantiation trips -Wmaybe-uninitialized under the sanitizers.
  const auto digits = [&](std::size_t at, std::size_t n, double* v) {
    if (at + n > name.size()) return false;
    double x = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const char c = name[at + k];
      if (c < '0' || c > '9') return false;
      x = 10.0 * x + (c - '0');
    }
    *v = x;
    return true;
  };
  const auto spaces = [&](std::size_t at) {
    while (at < name.size() && (name[at] == ' ' || name[at] == '\t')) ++at;
    return at;
  };
  const auto letter = [&](std::size_t at) {
    return at < name.size() && std::isalpha(static_cast<unsigned char>(name[at])) != 0;
  };
  for (std::size_t start = 0; start + 3 <= name.size(); ++start) {
    double w = 0.0, a = 0.0, rim = 0.0;
    if (!digits(start, 3, &w)) continue;
    std::size_t at = spaces(start + 3);
    if (at >= name.size() || name[at] != '/') continue;
    at = spaces(at + 1);
    if (!digits(at, 2, &a)) continue;
    at = spaces(at + 2);
    // Up to two letters before the R (ZR, VR, ...): the R is the last letter of the run.
    std::size_t run = at;
    while (letter(run) && run - at < 3) ++run;
    if (run == at || run - at > 3 ||
        std::toupper(static_cast<unsigned char>(name[run - 1])) != 'R') {
      continue;
    }
    at = spaces(run);
    if (!digits(at, 2, &rim)) continue;
    *width = w * 1e-3;
    *aspect = a * 1e-2;
    *rim_radius = rim * 0.0254 / 2.0;  // 1 in = 0.0254 m exactly
    return true;
  }
  return false;
}

// The 1-based line of `key = ...` in [section] of the TOML file at `path` (0 where not found or
// unreadable): the line an error about that key names.
int KeyLine(const std::string& path, std::string_view section, std::string_view key) {
  std::ifstream in(path);
  std::string line;
  bool inside = false;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::size_t b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '#') continue;
    if (line[b] == '[') {
      const std::size_t e = line.find(']', b);
      inside = e != std::string::npos && line.substr(b + 1, e - b - 1) == section;
      continue;
    }
    if (inside && line.compare(b, key.size(), key) == 0) {
      const std::size_t eq = line.find_first_not_of(" \t", b + key.size());
      if (eq != std::string::npos && line[eq] == '=') return n;
    }
  }
  return 0;
}

}  // namespace

TirExportResult ExportTir(const sim::Scenario& s, const TirExportOptions& o) {
  if (s.corner.tire_model != sim::TireModelKind::kBrush) {
    throw common::InputError(s.source, KeyLine(s.source, "tire", "model"), "tire.model",
                             "export-tir fits the Magic Formula to a brush tire (model = "
                             "\"brush\"); this scenario's tire is another model");
  }
  if (o.load_factors.size() < 2 || !(o.speed > 1.0) || o.max_evaluations < 10) {
    throw std::invalid_argument(
        "export-tir: needs two or more load factors, a speed > 1 m/s and >= 10 evaluations");
  }
  TirExportResult r;
  r.nominal_load = o.nominal_load > 0.0 ? o.nominal_load : s.rig.load;
  if (!(r.nominal_load > 0.0)) {
    throw common::InputError(s.source, 0, "--load-n",
                             "the scenario's [rig] gives no wheel load (load_n); pass --load-n "
                             "FNOMIN [N] > 0");
  }
  r.pressure = o.pressure > 0.0 ? o.pressure : s.corner.inflation_pressure;
  r.temperature = o.temperature > 0.0 ? o.temperature : s.corner.initial_temperature;
  r.speed = o.speed;
  const double fz0 = r.nominal_load, p = r.pressure, v = r.speed;
  auto& notes = r.notes;

  const tire::BrushTireParams bp = sim::BrushParamsOf(s.corner);
  const auto& st = bp.structure;
  tire::BrushTire brush(bp);
  std::vector<BrushData> data;
  for (double f : o.load_factors) data.push_back(SampleBrush(brush, f * fz0, p, r.temperature, v));

  // Geometry, operating conditions, ranges.
  tire::TirParameters& t = r.tir;
  t.file = "<export-tir>";
  t.fittyp = 61;
  t.version = tire::MfVersion::kMf61;
  t.strings["TYRESIDE"] = "LEFT";
  auto& val = t.values;
  val["FITTYP"] = 61.0;
  val["LMUV"] = 0.0;  // friction constant in slip speed (the fit is at one speed)
  val["LONGVL"] = v;
  val["VXLOW"] = 1.0;  // MFeval's default [m/s]
  val["ROAD_INCREMENT"] = 0.01;
  val["ROAD_DIRECTION"] = 1.0;
  val["UNLOADED_RADIUS"] = st.unloaded_radius;
  val["WIDTH"] = st.tread_width;
  double section = 0.0, aspect = 0.0, rim = 0.0;
  if (ParseSize(s.corner.tire_name, &section, &aspect, &rim)) {
    val["ASPECT_RATIO"] = aspect;
    val["RIM_RADIUS"] = rim;
    notes.push_back(fmt::format(
        "ASPECT_RATIO, RIM_RADIUS from the size designation '{}'; WIDTH is the brush's tread "
        "width ({:.4g} mm; the designation's section width is {:.4g} mm)",
        s.corner.tire_name, st.tread_width * 1e3, section * 1e3));
  } else {
    notes.push_back(
        "WIDTH is the brush's tread width; no size designation in the tire name, so "
        "no ASPECT_RATIO or RIM_RADIUS");
  }
  val["INFLPRES"] = p;
  val["NOMPRES"] = p;
  val["FNOMIN"] = fz0;
  // k_z(p) = k_z0 + k_zp p = C_z (1 + PFZ1 dpi), C_z = k_z(p0), PFZ1 = k_zp p0 / C_z (exact).
  const double cz = st.VerticalStiffness(p);
  val["VERTICAL_STIFFNESS"] = cz;
  val["PFZ1"] = st.vertical_stiffness_per_pressure * p / cz;
  val["Q_FZ2"] = 0.0;  // the brush's vertical spring is linear
  val["Q_RE0"] = 1.0;
  val["Q_V1"] = 0.0;
  val["Q_V2"] = 0.0;
  // Effective rolling radius R_e = R0 - F_z0/C_z (F_reff F_z/F_z0) (Pacejka 3rd ed. A3.2 with
  // B_reff = D_reff = 0): F_reff from the brush's footprint at FNOMIN.
  {
    brush.Prepare(Condition(fz0, p, r.temperature));
    val["BREFF"] = 0.0;
    val["DREFF"] = 0.0;
    val["FREFF"] = (st.unloaded_radius - brush.effective_radius()) * cz / fz0;
  }
  if (st.contact_length == tire::ContactLengthModel::kSwift) {
    val["Q_RA1"] = st.contact_length_sqrt;
    val["Q_RA2"] = st.contact_length_linear;
  } else {
    notes.push_back(
        "contact length: the scenario does not use the Swift law, Q_RA1/Q_RA2 not "
        "written");
  }
  val["PRESMIN"] = 0.5 * p;
  val["PRESMAX"] = 1.5 * p;
  val["FZMIN"] = 0.0;
  val["FZMAX"] = 3.0 * fz0;
  val["KPUMIN"] = -1.0;
  val["KPUMAX"] = 1.0;
  val["ALPMIN"] = -kPi / 2.0;
  val["ALPMAX"] = kPi / 2.0;
  val["CAMMIN"] = -10.0 * kDeg;
  val["CAMMAX"] = 10.0 * kDeg;
  // Every coefficient of the pure and combined slip forces and of M_z starts at 0 (no shifts,
  // no camber or pressure terms, no M_zr); the fitted ones are set below.
  for (const char* k :
       {"PCX1", "PDX1", "PDX2", "PDX3", "PEX1", "PEX2", "PEX3", "PEX4",  "PKX1",  "PKX2", "PKX3",
        "PHX1", "PHX2", "PVX1", "PVX2", "PPX1", "PPX2", "PPX3", "PPX4",  "RBX1",  "RBX2", "RBX3",
        "RCX1", "REX1", "REX2", "RHX1", "PCY1", "PDY1", "PDY2", "PDY3",  "PEY1",  "PEY2", "PEY3",
        "PEY4", "PEY5", "PKY1", "PKY2", "PKY3", "PKY4", "PKY5", "PKY6",  "PKY7",  "PHY1", "PHY2",
        "PVY1", "PVY2", "PVY3", "PVY4", "PPY1", "PPY2", "PPY3", "PPY4",  "PPY5",  "RBY1", "RBY2",
        "RBY3", "RBY4", "RCY1", "REY1", "REY2", "RHY1", "RHY2", "RVY1",  "RVY2",  "RVY3", "RVY4",
        "RVY5", "RVY6", "QBZ1", "QBZ2", "QBZ3", "QBZ4", "QBZ5", "QBZ9",  "QBZ10", "QCZ1", "QDZ1",
        "QDZ2", "QDZ3", "QDZ4", "QDZ6", "QDZ7", "QDZ8", "QDZ9", "QDZ10", "QDZ11", "QEZ1", "QEZ2",
        "QEZ3", "QEZ4", "QEZ5", "QHZ1", "QHZ2", "QHZ3", "QHZ4", "PPZ1",  "PPZ2",  "SSZ1", "SSZ2",
        "SSZ3", "SSZ4"}) {
    val[k] = 0.0;
  }
  // Rolling resistance moment M_y = -R0 F_z0 QSY1 (F_z/F_z0)^QSY7 (Besselink et al. 2010 with
  // QSY2-6, QSY8 = 0): the scenario's constant RRC as QSY1 with QSY7 = 1 (F_rr = RRC F_z).
  val["QSY1"] = s.corner.rrc_0;
  val["QSY7"] = 1.0;
  if (s.corner.rrc_1 != 0.0 || s.corner.rrc_2 != 0.0) {
    notes.push_back("rolling resistance: only the constant RRC term is written (QSY1)");
  }
  // Relaxation lengths sigma = K / C (Besselink et al. 2010 eq. 19): the overall carcass
  // stiffnesses from the scenario's relaxation lengths where it gives them.
  const BrushData& nominal = data[static_cast<std::size_t>(
      std::min_element(o.load_factors.begin(), o.load_factors.end(),
                       [](double a, double b) { return std::abs(a - 1.0) < std::abs(b - 1.0); }) -
      o.load_factors.begin())];
  if (s.corner.relaxation_length_x > 0.0) {
    val["LONGITUDINAL_STIFFNESS"] = nominal.kx / s.corner.relaxation_length_x;
  }
  if (s.corner.relaxation_length_y > 0.0) {
    val["LATERAL_STIFFNESS"] = nominal.ky / s.corner.relaxation_length_y;
  }

  int evaluations = 0;
  auto run = [&](const std::vector<const char*>& keys, std::vector<double> x,
                 const std::vector<double>& lo, const std::vector<double>& hi,
                 const std::function<double(const tire::MagicFormula&)>& residual) {
    Stage stage;
    stage.f = [&](const std::vector<double>& xs) {
      tire::TirParameters trial = t;
      Set(&trial, keys, xs);
      return residual(tire::MagicFormula(trial));
    };
    Minimise(stage, x, lo, hi, o.max_evaluations);
    evaluations += stage.evaluations;
    Set(&t, keys, x);
  };

  // 1-2. Longitudinal: D_x, K_x, then the shape.
  {
    const auto [d1, d2] = FitPeak(data, fz0, false);
    val["PDX1"] = d1;
    val["PDX2"] = d2;
    run({"PKX1", "PKX2", "PKX3"}, {nominal.kx / fz0, 0.0, 0.0}, {1.0, -100.0, -5.0},
        {300.0, 100.0, 5.0}, [&](const tire::MagicFormula& mf) {
          double sum = 0.0;
          for (const BrushData& d : data) {
            sum += Square(std::log(Mf(mf, d.load, 0.0, 0.0, v, p).kxk / d.kx));
          }
          return sum;
        });
    run({"PCX1", "PEX1", "PEX2", "PEX3", "PEX4"}, {1.6, 0.0, 0.0, 0.0, 0.0},
        {1.0, -10.0, -10.0, -10.0, -1.0}, {2.5, 1.0, 10.0, 10.0, 1.0},
        [&](const tire::MagicFormula& mf) {
          double sum = 0.0;
          for (const BrushData& d : data) {
            for (const Sample& q : d.fx) {
              sum += Square((Mf(mf, d.load, q.slip, 0.0, v, p).fx0_n - q.f) / d.dx);
            }
          }
          return sum;
        });
  }
  // 3. Lateral: D_y, K_y, then the shape.
  {
    const auto [d1, d2] = FitPeak(data, fz0, true);
    val["PDY1"] = d1;
    val["PDY2"] = d2;
    run({"PKY1", "PKY2", "PKY4"}, {-nominal.ky / (fz0 * std::sin(2.0 * std::atan(0.5))), 2.0, 2.0},
        {-300.0, 0.3, 1.0}, {-1.0, 20.0, 3.0}, [&](const tire::MagicFormula& mf) {
          double sum = 0.0;
          for (const BrushData& d : data) {
            sum += Square(std::log(-Mf(mf, d.load, 0.0, 0.0, v, p).kya / d.ky));
          }
          return sum;
        });
    run({"PCY1", "PEY1", "PEY2", "PEY3"}, {1.3, 0.0, 0.0, 0.0}, {1.0, -10.0, -10.0, -1.0},
        {2.5, 1.0, 10.0, 1.0}, [&](const tire::MagicFormula& mf) {
          double sum = 0.0;
          for (const BrushData& d : data) {
            for (const Sample& q : d.fy) {
              sum += Square((Mf(mf, d.load, 0.0, q.slip, v, p).fy0_n - q.f) / d.dy);
            }
          }
          return sum;
        });
  }
  // 4. Aligning moment: the pneumatic trail. Start: the brush's trail at small slip.
  {
    const Sample& small = nominal.fy[nominal.fy.size() / 2 + 1];  // alpha = +0.5 deg
    const double trail = small.f != 0.0 ? -small.mz / small.f : 0.0;
    run({"QBZ1", "QBZ2", "QBZ3", "QCZ1", "QDZ1", "QDZ2", "QEZ1", "QEZ2"},
        {10.0, 0.0, 0.0, 1.2, std::clamp(trail / st.unloaded_radius, 0.002, 0.9), 0.0, 0.0, 0.0},
        {0.5, -20.0, -20.0, 0.5, 0.001, -1.0, -20.0, -20.0},
        {60.0, 20.0, 20.0, 2.5, 1.0, 1.0, 1.0, 20.0}, [&](const tire::MagicFormula& mf) {
          double sum = 0.0;
          for (const BrushData& d : data) {
            if (!(d.mz_peak > 0.0)) continue;
            for (const Sample& q : d.fy) {
              sum += Square((Mf(mf, d.load, 0.0, q.slip, v, p).mz_n_m - q.mz) / d.mz_peak);
            }
          }
          return sum;
        });
  }
  // 5. Combined slip at FNOMIN.
  std::vector<CombinedSample> combined;
  brush.Prepare(Condition(nominal.load, p, r.temperature));
  for (double k : {-0.2, -0.1, -0.05, -0.02, 0.02, 0.05, 0.1, 0.2}) {
    for (double a : {1.0, 2.0, 4.0, 8.0}) {
      const tire::TireForces& f = Eval(brush, v, k, a * kDeg);
      combined.push_back({k, a * kDeg, f.fx, f.fy});
    }
  }
  const auto combined_errors = [&](const tire::MagicFormula& mf, double* ex, double* ey) {
    *ex = *ey = 0.0;
    for (const CombinedSample& c : combined) {
      const tire::MfOutput m = Mf(mf, nominal.load, c.kappa, c.alpha, v, p);
      *ex += Square((m.fx_n - c.fx) / nominal.dx);
      *ey += Square((m.fy_n - c.fy) / nominal.dy);
    }
  };
  run({"RBX1", "RBX2", "RCX1", "RBY1", "RBY2", "RCY1"}, {10.0, 10.0, 1.0, 10.0, 10.0, 1.0},
      {1.0, 0.0, 0.3, 1.0, 0.0, 0.3}, {100.0, 100.0, 2.0, 100.0, 100.0, 2.0},
      [&](const tire::MagicFormula& mf) {
        double ex = 0.0, ey = 0.0;
        combined_errors(mf, &ex, &ey);
        return ex + ey;
      });
  r.evaluations = evaluations;

  // The fitted file against the brush.
  const tire::MagicFormula mf(t);
  for (const BrushData& d : data) {
    TirExportPoint q;
    q.load = d.load;
    const tire::MfOutput m0 = Mf(mf, d.load, 0.0, 0.0, v, p);
    q.kx_brush = d.kx;
    q.kx_mf = m0.kxk;
    q.ky_brush = d.ky;
    q.ky_mf = -m0.kya;
    q.dx_brush = d.dx;
    q.dx_mf = m0.dx;
    q.dy_brush = d.dy;
    q.dy_mf = m0.dy;
    q.mz_peak_brush = d.mz_peak;
    double sx = 0.0, sy = 0.0, sz = 0.0;
    for (const Sample& c : d.fx)
      sx += Square((Mf(mf, d.load, c.slip, 0.0, v, p).fx0_n - c.f) / d.dx);
    for (const Sample& c : d.fy) {
      const tire::MfOutput m = Mf(mf, d.load, 0.0, c.slip, v, p);
      sy += Square((m.fy0_n - c.f) / d.dy);
      sz += Square((m.mz_n_m - c.mz) / std::max(d.mz_peak, 1e-12));
    }
    q.fx_rms = std::sqrt(sx / static_cast<double>(d.fx.size()));
    q.fy_rms = std::sqrt(sy / static_cast<double>(d.fy.size()));
    q.mz_rms = std::sqrt(sz / static_cast<double>(d.fy.size()));
    r.points.push_back(q);
  }
  double ex = 0.0, ey = 0.0;
  combined_errors(mf, &ex, &ey);
  r.combined_fx_rms = std::sqrt(ex / static_cast<double>(combined.size()));
  r.combined_fy_rms = std::sqrt(ey / static_cast<double>(combined.size()));
  if (s.corner.friction.model != tire::FrictionModel::kConstant) {
    notes.push_back(fmt::format(
        "the brush's friction depends on sliding speed; fitted at V = {:.4g} m/s (LONGVL), "
        "LMUV = 0 keeps the Magic Formula's friction constant in speed",
        v));
  }
  return r;
}

std::string TirExportText(const TirExportResult& r, std::string_view source) {
  std::vector<std::string> h;
  h.push_back("Magic Formula 6.1 tyre property file fitted by tirewear export-tir");
  h.push_back(fmt::format("to the brush tire of the scenario {}", source));
  h.push_back(
      fmt::format("at {:.6g} kPa, tread {:.4g} C, V = {:.4g} m/s, camber 0, new tread, flat road;",
                  r.pressure * 1e-3, r.temperature - 273.15, r.speed));
  h.push_back("kappa -0.3..0.3, alpha -15..15 deg, loads 0.5-1.5 x FNOMIN (docs/tire_fit.md).");
  h.push_back("Fit errors, 100 (MF / brush - 1) [%] for K and D; RMS of (MF - brush) relative");
  h.push_back("to the brush's peak [%] over each curve:");
  h.push_back("  F_z [N]     K_x     K_y     D_x     D_y  F_x0 rms  F_y0 rms  M_z0 rms");
  const auto pct = [](double mf, double brush) { return 100.0 * (mf / brush - 1.0); };
  for (const TirExportPoint& q : r.points) {
    h.push_back(fmt::format(
        "  {:7.1f}  {:+6.2f}  {:+6.2f}  {:+6.2f}  {:+6.2f}  {:8.2f}  {:8.2f}  "
        "{:8.2f}",
        q.load, pct(q.kx_mf, q.kx_brush), pct(q.ky_mf, q.ky_brush), pct(q.dx_mf, q.dx_brush),
        pct(q.dy_mf, q.dy_brush), 100.0 * q.fx_rms, 100.0 * q.fy_rms, 100.0 * q.mz_rms));
  }
  h.push_back(fmt::format(
      "Combined slip at FNOMIN (8 kappa x 4 alpha): RMS F_x {:.2f} %, F_y {:.2f} % of D",
      100.0 * r.combined_fx_rms, 100.0 * r.combined_fy_rms));
  h.push_back("Shifts, camber and pressure coefficients are 0 (camber 0, one pressure; PFZ1");
  h.push_back("carries k_z(p)); M_zr is 0 (QDZ6-11, QBZ9-10). Not for use away from the pressure");
  h.push_back("fitted or with camber.");
  for (const std::string& n : r.notes) h.push_back("Note: " + n);
  h.push_back("");
  return io::WriteTir(r.tir, h);
}

}  // namespace tirewear::jobs
