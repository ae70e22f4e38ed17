#include "tirewear/vehicle/multi_axle.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "tirewear/common/root.h"
#include "tirewear/common/units.h"
#include "tirewear/common/validate.h"

namespace tirewear::vehicle {
namespace {

using common::FormatNumber;
using common::kGravity;
using common::ParamChecker;

constexpr ParamChecker kParams("multi_axle.");
constexpr ParamChecker kDerivatives("MultiAxleDerivatives: ");
constexpr ParamChecker kAdvance("Advance: ");
constexpr double kBalanceTolerance = 1e-6;  ///< relative, mass and static-load balances

// Builds "axles[i].<name>" only when a check fails (no allocation on the success path).
void RequireAxle(bool ok, std::size_t i, std::string_view name, std::string_view expectation,
                 double value) {
  if (!ok) [[unlikely]] {
    std::string field;
    field.append("axles[").append(std::to_string(i)).append("].").append(name);
    kParams.Require(false, field, expectation, value);
  }
}

// Throws "<prefix><what> must be sized to the axle count (<n>), got <size>".
void RequireCount(const ParamChecker& check, std::string_view what, std::size_t n,
                  std::size_t size) {
  if (size != n) [[unlikely]] {
    std::string expectation;
    expectation.append("sized to the axle count (").append(std::to_string(n)).append(")");
    check.Require(false, what, expectation, std::to_string(size));
  }
}

double Fade(double u, double start, double end) {
  if (u <= start) return 1.0;
  if (u >= end) return 0.0;
  return 1.0 - (u - start) / (end - start);
}

void SteeringInto(const MultiAxleParams& p, double delta_1, double u, MultiAxleModel model,
                  std::vector<double>* delta) {
  const std::size_t n = p.axles.size();
  delta->resize(n);
  const double x1 = p.axles[0].x - p.steering_centre;
  const double tan_delta_1 = std::tan(delta_1);
  for (std::size_t i = 0; i < n; ++i) {
    const AxleSpec& a = p.axles[i];
    const double ratio = (a.x - p.steering_centre) / x1;
    const double geometric =
        model == MultiAxleModel::kNonlinear ? std::atan(ratio * tan_delta_1) : ratio * delta_1;
    double d = 0.0;
    switch (a.steer_mode) {
      case SteerMode::kFront:
        d = delta_1;
        break;
      case SteerMode::kFollow:
        d = geometric;
        break;
      case SteerMode::kLowSpeed:
        d = Fade(u, p.low_speed_fade_start, p.low_speed_fade_end) * geometric;
        break;
      case SteerMode::kMidSpeed:
        d = Fade(u, p.mid_speed_fade_start, p.mid_speed_fade_end) * geometric;
        break;
      case SteerMode::kFixed:
        d = 0.0;
        break;
    }
    (*delta)[i] = d;
  }
}

void ValidateOptions(const MultiAxleOptions& o) {
  constexpr ParamChecker check("multi_axle options.");
  check.Positive("force_tolerance", o.force_tolerance);
  if (o.max_iterations < 1) [[unlikely]] {
    check.Require(false, "max_iterations", ">= 1", std::to_string(o.max_iterations));
  }
}

void ValidateSteer(const ParamChecker& check, double delta_1) {
  check.Check(std::isfinite(delta_1) && std::abs(delta_1) < 0.5 * std::numbers::pi,
              "steer angle delta_1 must be finite with |delta_1| < pi/2 rad", delta_1);
}

// Constants of one evaluation that do not depend on the tire forces.
struct Constants {
  double m = 0.0;    // total mass
  double mb = 0.0;   // sprung mass
  double xb = 0.0;   // x_b = -sum m_i X_i / m_b, the sprung CG
  double ju = 0.0;   // J_u + m_b x_b^2 = sum (m_i X_i^2 + I_zz,i) + m_b x_b^2
  double i33 = 0.0;  // body yaw inertia I_z - J_u - m_b x_b^2
  double i13 = 0.0;  // I'_13 = I_13 + m_b x_b h, product of inertia about O
  double d0 = 0.0;   // sum (h_a0 - h_a,i) m_i
  double d1 = 0.0;   // sum (h_a0 - h_a,i) m_i X_i
};

Constants MakeConstants(const MultiAxleParams& p) {
  Constants c;
  c.m = p.mass;
  c.mb = p.sprung_mass;
  double first_moment = 0.0;
  for (const AxleSpec& a : p.axles) {
    const double d = p.roll_axis_height - a.roll_center_height;
    first_moment += a.unsprung_mass * a.x;
    c.ju += a.unsprung_mass * a.x * a.x + a.unsprung_yaw_inertia;
    c.d0 += d * a.unsprung_mass;
    c.d1 += d * a.unsprung_mass * a.x;
  }
  c.xb = p.sprung_mass > 0.0 ? -first_moment / p.sprung_mass : 0.0;
  c.ju += p.sprung_mass * c.xb * c.xb;
  c.i33 = p.yaw_inertia - c.ju;
  c.i13 = p.inertia_xz + p.sprung_mass * c.xb * p.sprung_cg_height;
  return c;
}

// Solves the 3x3 system a x = b by Gaussian elimination with partial pivoting.
std::array<double, 3> Solve3(std::array<std::array<double, 3>, 3> a, std::array<double, 3> b) {
  for (int col = 0; col < 3; ++col) {
    int pivot = col;
    for (int row = col + 1; row < 3; ++row) {
      if (std::abs(a[row][col]) > std::abs(a[pivot][col])) pivot = row;
    }
    if (!(std::abs(a[pivot][col]) > 0.0)) {
      throw std::runtime_error("MultiAxleDerivatives: singular mass matrix");
    }
    std::swap(a[col], a[pivot]);
    std::swap(b[col], b[pivot]);
    for (int row = col + 1; row < 3; ++row) {
      const double f = a[row][col] / a[col][col];
      for (int k = col; k < 3; ++k) a[row][k] -= f * a[col][k];
      b[row] -= f * b[col];
    }
  }
  std::array<double, 3> x{};
  for (int row = 2; row >= 0; --row) {
    double sum = b[row];
    for (int k = row + 1; k < 3; ++k) sum -= a[row][k] * x[k];
    x[row] = sum / a[row][row];
  }
  return x;
}

// Mass matrix and the force-independent right-hand side of the equations of motion.
struct Dynamics {
  std::array<std::array<double, 3>, 3> mass{};
  std::array<double, 3> rhs{};
};

Dynamics MakeDynamics(const MultiAxleParams& p, const Constants& c, const MultiAxleState& x,
                      double u, double du, MultiAxleModel model) {
  const double h = p.sprung_cg_height;
  const double mbh = c.mb * h;
  const double ix = p.roll_inertia + mbh * h;
  const double i13 = c.i13;
  const double k = p.roll_stiffness, cd = p.roll_damping;
  Dynamics d;
  if (model == MultiAxleModel::kLinear) {
    d.mass = {{{c.m, 0.0, -mbh}, {0.0, p.yaw_inertia, -i13}, {-mbh + c.d0, -i13 + c.d1, ix}}};
    d.rhs = {-c.m * u * x.r, 0.0,
             mbh * u * x.r - c.d0 * u * x.r - cd * x.phi_dot - k * x.phi + mbh * kGravity * x.phi};
    return d;
  }
  const double s = std::sin(x.phi), co = std::cos(x.phi);
  const double di = mbh * h + p.pitch_inertia - c.i33;  // m_b h^2 + I_22 - I_33
  const double jz = p.yaw_inertia + di * s * s;
  d.mass = {
      {{c.m, 0.0, -mbh * co}, {0.0, jz, -i13 * co}, {-mbh * co + c.d0, -i13 * co + c.d1, ix}}};
  d.rhs = {-c.m * u * x.r - mbh * s * (x.phi_dot * x.phi_dot + x.r * x.r),
           -i13 * s * x.phi_dot * x.phi_dot - 2.0 * di * s * co * x.r * x.phi_dot -
               mbh * s * (du - x.v * x.r),
           mbh * co * u * x.r - c.d0 * u * x.r + di * s * co * x.r * x.r - cd * x.phi_dot -
               k * x.phi + mbh * kGravity * s};
  return d;
}

void ResizeForces(std::size_t n, AxleForces* f) {
  f->fy_left.resize(n);
  f->fy_right.resize(n);
}

// Vehicle-y forces of the wheel-frame forces f at headings psi, and the accelerations they
// cause: returns (v_dot, r_dot, phi_ddot).
std::array<double, 3> Accelerations(const MultiAxleParams& p, const Dynamics& dyn,
                                    MultiAxleModel model, MultiAxleOutput* out) {
  const std::size_t n = p.axles.size();
  double fy = 0.0, nz = 0.0, q = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const AxleSpec& a = p.axles[i];
    const double fl = out->tire.fy_left[i], fr = out->tire.fy_right[i];
    double yl = fl, yr = fr;
    if (model == MultiAxleModel::kNonlinear) {
      const double pl = out->heading_left[i], pr = out->heading_right[i];
      yl = fl * std::cos(pl);
      yr = fr * std::cos(pr);
      nz += a.half_track * (fl * std::sin(pl) - fr * std::sin(pr));
    }
    out->vehicle.fy_left[i] = yl;
    out->vehicle.fy_right[i] = yr;
    const double axle = yl + yr;
    fy += axle;
    nz += a.x * axle;
    q += (p.roll_axis_height - a.roll_center_height) * axle;
  }
  return Solve3(dyn.mass, {dyn.rhs[0] + fy, dyn.rhs[1] + nz, dyn.rhs[2] + q});
}

// Loads, toe, headings, slip angles and wheel speeds for the current force iterate.
void WheelQuantities(const MultiAxleParams& p, const MultiAxleState& x, double u,
                     const std::array<double, 3>& acc, MultiAxleModel model, MultiAxleOutput* out) {
  const std::size_t n = p.axles.size();
  const bool nonlinear = model == MultiAxleModel::kNonlinear;
  const double roll_moment = p.roll_stiffness * x.phi + p.roll_damping * x.phi_dot;
  WheelInputs& w = out->wheels;
  for (std::size_t i = 0; i < n; ++i) {
    const AxleSpec& a = p.axles[i];
    // Vertical loads (eq. 18 as reconstructed in the header).
    const double ai = acc[0] + a.x * acc[1] + u * x.r;
    const double fb = out->vehicle.fy_left[i] + out->vehicle.fy_right[i] - a.unsprung_mass * ai;
    const double transfer = a.roll_share * roll_moment + a.roll_center_height * fb +
                            a.unsprung_cg_height * a.unsprung_mass * ai;
    double fzl = 0.5 * a.static_load - transfer / (2.0 * a.half_track);
    double fzr = a.static_load - fzl;
    if (fzl < 0.0) {
      fzl = 0.0;
      fzr = a.static_load;
    } else if (fzr < 0.0) {
      fzr = 0.0;
      fzl = a.static_load;
    }
    w.fz_left[i] = fzl;
    w.fz_right[i] = fzr;
    // Toe (table 2), headings and slip angles (eq. 17).
    const double toe_l = ToeLeft(a, out->vehicle.fy_left[i]);
    const double toe_r = ToeRight(a, out->vehicle.fy_right[i], p.toe_convention);
    out->toe_left[i] = toe_l;
    out->toe_right[i] = toe_r;
    const double base = out->delta[i] - a.roll_steer * x.phi;
    const double psi_l = base - toe_l, psi_r = base + toe_r;
    out->heading_left[i] = psi_l;
    out->heading_right[i] = psi_r;
    const double vy = x.v + a.x * x.r;
    if (nonlinear) {
      const double vxl = u - a.half_track * x.r, vxr = u + a.half_track * x.r;
      w.alpha_left[i] = std::atan(vy / vxl) - psi_l;
      w.alpha_right[i] = std::atan(vy / vxr) - psi_r;
      w.speed_left[i] = vxl * std::cos(psi_l) + vy * std::sin(psi_l);
      w.speed_right[i] = vxr * std::cos(psi_r) + vy * std::sin(psi_r);
    } else {
      w.alpha_left[i] = vy / u - psi_l;
      w.alpha_right[i] = vy / u - psi_r;
      w.speed_left[i] = u;
      w.speed_right[i] = u;
    }
  }
}

void CheckTireOutput(const AxleForces& f, std::size_t n) {
  RequireCount(kDerivatives, "the tire force function's fy_left", n, f.fy_left.size());
  RequireCount(kDerivatives, "the tire force function's fy_right", n, f.fy_right.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(f.fy_left[i]) || !std::isfinite(f.fy_right[i])) [[unlikely]] {
      const double bad = std::isfinite(f.fy_left[i]) ? f.fy_right[i] : f.fy_left[i];
      std::string statement;
      statement.append("the tire force function must return finite forces (axle ")
          .append(std::to_string(i + 1))
          .append(")");
      kDerivatives.Check(false, statement, bad);
    }
  }
}

// The evaluation without re-validating params and options (Advance validates once per step).
MultiAxleRates Evaluate(const MultiAxleParams& p, const MultiAxleState& x, double u, double du,
                        double delta_1, const TireForceFn& tire, const MultiAxleOptions& o,
                        MultiAxleOutput* out) {
  kDerivatives.Check(std::isfinite(u) && u > 0.0,
                     "speed u must be > 0 m/s (the slip angles of eq. 17 divide by it)", u);
  kDerivatives.Check(std::isfinite(du), "speed rate du/dt must be finite", du);
  ValidateSteer(kDerivatives, delta_1);
  kDerivatives.Check(std::isfinite(x.v), "state.v must be finite", x.v);
  kDerivatives.Check(std::isfinite(x.r), "state.r must be finite", x.r);
  kDerivatives.Check(std::isfinite(x.phi), "state.phi must be finite", x.phi);
  kDerivatives.Check(std::isfinite(x.phi_dot), "state.phi_dot must be finite", x.phi_dot);
  const std::size_t n = p.axles.size();
  if (o.model == MultiAxleModel::kNonlinear) {
    for (std::size_t i = 0; i < n; ++i) {
      const double slowest = u - p.axles[i].half_track * std::abs(x.r);
      if (!(slowest > 0.0)) [[unlikely]] {
        std::string statement;
        statement.append("wheel forward speed u - B_w |r|/2 of axle ")
            .append(std::to_string(i + 1))
            .append(" must be > 0 m/s (eq. 17 divides by it)");
        kDerivatives.Check(false, statement, slowest);
      }
    }
  }
  const bool warm = out->tire.fy_left.size() == n && out->tire.fy_right.size() == n &&
                    out->heading_left.size() == n && out->heading_right.size() == n;
  if (!warm) {
    out->tire.fy_left.assign(n, 0.0);
    out->tire.fy_right.assign(n, 0.0);
    out->heading_left.assign(n, 0.0);
    out->heading_right.assign(n, 0.0);
  }
  out->toe_left.resize(n);
  out->toe_right.resize(n);
  ResizeForces(n, &out->vehicle);
  ResizeForces(n, &out->previous);
  ResizeForces(n, &out->previous_next);
  WheelInputs& w = out->wheels;
  for (auto* v :
       {&w.alpha_left, &w.alpha_right, &w.fz_left, &w.fz_right, &w.speed_left, &w.speed_right}) {
    v->resize(n);
  }
  SteeringInto(p, delta_1, u, o.model, &out->delta);
  const Constants c = MakeConstants(p);
  const Dynamics dyn = MakeDynamics(p, c, x, u, du, o.model);

  int evaluations = 0;
  for (;;) {
    const std::array<double, 3> acc = Accelerations(p, dyn, o.model, out);
    WheelQuantities(p, x, u, acc, o.model, out);
    tire(out->wheels, &out->next);
    ++evaluations;
    CheckTireOutput(out->next, n);
    double residual = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      residual = std::max({residual, std::abs(out->next.fy_left[i] - out->tire.fy_left[i]),
                           std::abs(out->next.fy_right[i] - out->tire.fy_right[i])});
    }
    if (residual <= o.force_tolerance) {
      std::swap(out->tire, out->next);  // the forces the tire gave at these loads and angles
      break;
    }
    if (evaluations >= o.max_iterations) [[unlikely]] {
      throw std::runtime_error(
          "MultiAxleDerivatives: the toe / load-transfer loop did not converge in " +
          std::to_string(evaluations) + " tire evaluations (largest force change " +
          FormatNumber(residual) + " N, tolerance " + FormatNumber(o.force_tolerance) +
          " N); a toe compliance times cornering stiffness near 1 diverges");
    }
    // Next iterate: per-wheel Aitken (secant) step F + (G - F)/(1 - lambda), lambda the
    // measured slope dG/dF of the wheel's own force, when lambda < 0.9 (negative feedback of
    // any strength converges in one step for a linear tire); otherwise the plain step G.
    auto update = [&](std::vector<double>& f, std::vector<double>& g, std::vector<double>& f0,
                      std::vector<double>& g0) {
      for (std::size_t i = 0; i < n; ++i) {
        double next = g[i];
        const double df = f[i] - f0[i];
        if (evaluations >= 2 && std::abs(df) > 1e-12 * (1.0 + std::abs(f[i]))) {
          const double lambda = (g[i] - g0[i]) / df;
          if (lambda < 0.9) next = f[i] + (g[i] - f[i]) / (1.0 - lambda);
        }
        f0[i] = f[i];
        g0[i] = g[i];
        f[i] = next;
      }
    };
    update(out->tire.fy_left, out->next.fy_left, out->previous.fy_left, out->previous_next.fy_left);
    update(out->tire.fy_right, out->next.fy_right, out->previous.fy_right,
           out->previous_next.fy_right);
  }
  const std::array<double, 3> acc = Accelerations(p, dyn, o.model, out);
  out->rates = {acc[0], acc[1], x.phi_dot, acc[2]};
  out->lateral_accel = acc[0] + u * x.r;
  out->iterations = evaluations;
  return out->rates;
}

MultiAxleState Add(const MultiAxleState& s, const MultiAxleRates& k, double h) {
  return {s.v + h * k.v_dot, s.r + h * k.r_dot, s.phi + h * k.phi_dot, s.phi_dot + h * k.phi_ddot};
}

}  // namespace

void MultiAxleParams::Validate() const {
  const ParamChecker& c = kParams;
  const std::size_t n = axles.size();
  if (n < 2) [[unlikely]]
    c.Require(false, "axles", "at least 2 axles", std::to_string(n));
  double sum_unsprung = 0.0, sum_share = 0.0, sum_load = 0.0, sum_moment = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const AxleSpec& a = axles[i];
    RequireAxle(std::isfinite(a.x), i, "x", "finite", a.x);
    if (i > 0)
      RequireAxle(a.x < axles[i - 1].x, i, "x", "< the axle ahead's x (front to rear)", a.x);
    RequireAxle(a.half_track > 0.0 && std::isfinite(a.half_track), i, "half_track", "> 0",
                a.half_track);
    RequireAxle(std::isfinite(a.roll_steer), i, "roll_steer", "finite", a.roll_steer);
    RequireAxle(std::isfinite(a.toe_slope_left), i, "toe_slope_left", "finite", a.toe_slope_left);
    RequireAxle(std::isfinite(a.toe_offset_left), i, "toe_offset_left", "finite",
                a.toe_offset_left);
    RequireAxle(std::isfinite(a.toe_slope_right), i, "toe_slope_right", "finite",
                a.toe_slope_right);
    RequireAxle(std::isfinite(a.toe_offset_right), i, "toe_offset_right", "finite",
                a.toe_offset_right);
    RequireAxle(a.unsprung_mass >= 0.0 && std::isfinite(a.unsprung_mass), i, "unsprung_mass",
                ">= 0", a.unsprung_mass);
    RequireAxle(a.unsprung_yaw_inertia >= 0.0 && std::isfinite(a.unsprung_yaw_inertia), i,
                "unsprung_yaw_inertia", ">= 0", a.unsprung_yaw_inertia);
    RequireAxle(a.unsprung_cg_height >= 0.0 && std::isfinite(a.unsprung_cg_height), i,
                "unsprung_cg_height", ">= 0", a.unsprung_cg_height);
    RequireAxle(a.roll_center_height >= 0.0 && std::isfinite(a.roll_center_height), i,
                "roll_center_height", ">= 0", a.roll_center_height);
    RequireAxle(a.roll_share >= 0.0 && a.roll_share <= 1.0, i, "roll_share", "in [0, 1]",
                a.roll_share);
    RequireAxle(a.static_load > 0.0 && std::isfinite(a.static_load), i, "static_load", "> 0",
                a.static_load);
    const bool front = a.steer_mode == SteerMode::kFront;
    RequireAxle(front == (i == 0), i, "steer_mode",
                i == 0 ? "kFront (axle 1 takes the steering input)"
                       : "other than kFront (only axles[0] is the steering input)",
                static_cast<double>(static_cast<int>(a.steer_mode)));
    sum_unsprung += a.unsprung_mass;
    sum_share += a.roll_share;
    sum_load += a.static_load;
    sum_moment += a.static_load * a.x;
  }
  c.Positive("sprung_mass", sprung_mass);
  c.Positive("mass", mass);
  if (std::abs(mass - sprung_mass - sum_unsprung) > kBalanceTolerance * mass) [[unlikely]] {
    c.Require(false, "mass",
              "sprung_mass + sum of axles[].unsprung_mass = " +
                  FormatNumber(sprung_mass + sum_unsprung) + " kg",
              mass);
  }
  c.Positive("yaw_inertia", yaw_inertia);
  c.Positive("roll_inertia", roll_inertia);
  c.NonNegative("pitch_inertia", pitch_inertia);
  c.Require(std::isfinite(inertia_xz), "inertia_xz", "finite", inertia_xz);
  c.NonNegative("sprung_cg_height", sprung_cg_height);
  c.NonNegative("roll_axis_height", roll_axis_height);
  c.NonNegative("roll_stiffness", roll_stiffness);
  c.NonNegative("roll_damping", roll_damping);
  c.Require(std::isfinite(steering_centre) && steering_centre < axles[0].x, "steering_centre",
            "< axles[0].x (behind the front axle)", steering_centre);
  c.NonNegative("low_speed_fade_start", low_speed_fade_start);
  c.Require(low_speed_fade_end > low_speed_fade_start && std::isfinite(low_speed_fade_end),
            "low_speed_fade_end", "> low_speed_fade_start", low_speed_fade_end);
  c.NonNegative("mid_speed_fade_start", mid_speed_fade_start);
  c.Require(mid_speed_fade_end > mid_speed_fade_start && std::isfinite(mid_speed_fade_end),
            "mid_speed_fade_end", "> mid_speed_fade_start", mid_speed_fade_end);
  const Constants k = MakeConstants(*this);
  if (!(k.i33 > 0.0)) [[unlikely]] {
    c.Require(false, "yaw_inertia",
              "> sum of (m_i X_i^2 + I_zz,i) + m_b x_b^2 = " + FormatNumber(k.ju) +
                  " kg m^2 (the body's own yaw inertia I_33 = I_z - that)",
              yaw_inertia);
  }
  if (std::abs(sum_share - 1.0) > kBalanceTolerance) [[unlikely]] {
    c.Check(false, "axles[].roll_share must sum to 1", sum_share);
  }
  const double weight = mass * kGravity;
  if (std::abs(sum_load - weight) > kBalanceTolerance * weight) [[unlikely]] {
    c.Check(false,
            "axles[].static_load must sum to the weight m g = " + FormatNumber(weight) + " N",
            sum_load);
  }
  const double wheelbase = axles.front().x - axles.back().x;
  if (std::abs(sum_moment) > kBalanceTolerance * weight * wheelbase) [[unlikely]] {
    c.Check(false,
            "axles[].static_load must balance about the CG (sum of F_z0,i X_i = 0 N m; see "
            "StaticAxleLoads)",
            sum_moment);
  }
}

std::vector<double> StaticAxleLoads(std::span<const double> x, double weight,
                                    std::span<const double> stiffness) {
  constexpr ParamChecker check("StaticAxleLoads: ");
  const std::size_t n = x.size();
  check.Require(n >= 2, "x", "at least 2 axle positions", std::to_string(n));
  check.Positive("weight", weight);
  if (!stiffness.empty()) RequireCount(check, "stiffness", n, stiffness.size());
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double k = stiffness.empty() ? 1.0 : stiffness[i];
    check.Positive("stiffness", k);
    check.Require(std::isfinite(x[i]), "x", "finite", x[i]);
    s0 += k;
    s1 += k * x[i];
    s2 += k * x[i] * x[i];
  }
  // [s0 s1; s1 s2] [a; b] = [W; 0]
  const double det = s0 * s2 - s1 * s1;
  check.Check(det > 1e-12 * s0 * s2, "axle positions x must not all coincide", det);
  const double a = weight * s2 / det, b = -weight * s1 / det;
  std::vector<double> loads(n);
  for (std::size_t i = 0; i < n; ++i) {
    loads[i] = (stiffness.empty() ? 1.0 : stiffness[i]) * (a + b * x[i]);
  }
  return loads;
}

double CgHeight(const MultiAxleParams& p) {
  double moment = p.sprung_mass * (p.roll_axis_height + p.sprung_cg_height);
  for (const AxleSpec& a : p.axles) moment += a.unsprung_mass * a.unsprung_cg_height;
  return moment / p.mass;
}

void ApplyPaperToeTable(MultiAxleParams* params) {
  constexpr ParamChecker check("ApplyPaperToeTable: ");
  const std::size_t n = params->axles.size();
  check.Require(n == kPaperToeTable.size(), "axle count",
                "6 (table 2 of the multi-axle study has one row per axle of the six-axle crane)",
                std::to_string(n));
  constexpr double d = common::kDegToRad;
  for (std::size_t i = 0; i < n; ++i) {
    const PaperToeRow& row = kPaperToeTable[i];
    AxleSpec& a = params->axles[i];
    a.toe_slope_left = row.slope_left * d;
    a.toe_offset_left = row.offset_left * d;
    a.toe_slope_right = row.slope_right * d;
    a.toe_offset_right = row.offset_right * d;
  }
}

double HydroPneumaticForce(double displacement) {
  const double x = displacement * 1e3;                                     // mm
  return 1e3 * (-50.1307 + x * (0.4912 + x * (-4.3e-3 + x * 3.2484e-5)));  // kN -> N
}

double HydroPneumaticStiffness(double displacement) {
  const double x = displacement * 1e3;
  // eq. 21: 0.4912 - 8.6e-3 x + 9.7452e-5 x^2 [kN/mm] = 1e6 N/m per kN/mm.
  return 1e6 * (0.4912 + x * (-2.0 * 4.3e-3 + x * 3.0 * 3.2484e-5));
}

double HydroPneumaticDisplacement(double load) {
  constexpr ParamChecker check("HydroPneumaticDisplacement: ");
  check.Check(std::isfinite(load), "load must be finite [N]", load);
  auto f = [load](double x) { return HydroPneumaticForce(x) - load; };
  double lo = 0.0, hi = 0.2;  // [m]; widened until it brackets (F_s is monotonic)
  while (f(lo) > 0.0) lo -= 0.2;
  while (f(hi) < 0.0) hi += 0.2;
  return common::FindRootBrent(f, lo, hi, f(lo), f(hi), 1e-12, 1e-9, 200).x;
}

RollStiffnessDamping RollStiffnessFromSprings(std::span<const double> k_left,
                                              std::span<const double> k_right,
                                              std::span<const double> c_left,
                                              std::span<const double> c_right,
                                              double spring_spacing, double damper_spacing) {
  constexpr ParamChecker check("RollStiffnessFromSprings: ");
  const std::size_t n = k_left.size();
  check.Require(n >= 1, "k_left", "at least one axle", std::to_string(n));
  RequireCount(check, "k_right", n, k_right.size());
  RequireCount(check, "c_left", n, c_left.size());
  RequireCount(check, "c_right", n, c_right.size());
  check.Positive("spring_spacing B_K", spring_spacing);
  check.Positive("damper_spacing B_C", damper_spacing);
  double k = 0.0, c = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    check.NonNegative("k_left", k_left[i]);
    check.NonNegative("k_right", k_right[i]);
    check.NonNegative("c_left", c_left[i]);
    check.NonNegative("c_right", c_right[i]);
    k += k_left[i] + k_right[i];
    c += c_left[i] + c_right[i];
  }
  return {0.25 * spring_spacing * spring_spacing * k, 0.25 * damper_spacing * damper_spacing * c};
}

std::vector<double> SteeringAngles(const MultiAxleParams& params, double delta_1, double speed_u,
                                   MultiAxleModel model) {
  constexpr ParamChecker check("SteeringAngles: ");
  params.Validate();
  ValidateSteer(check, delta_1);
  check.Check(std::isfinite(speed_u) && speed_u >= 0.0, "speed u must be >= 0 m/s", speed_u);
  std::vector<double> delta;
  SteeringInto(params, delta_1, speed_u, model, &delta);
  return delta;
}

MultiAxleParams CraneSixAxleEstimate() {
  // A six-axle all-terrain crane of about 72 t (the class of the paper's test vehicle, Figs.
  // 7-8). The multi-axle steering study ("Tire Wear Estimation Based on Nonlinear Lateral
  // Dynamic of Multi-Axle Steering Vehicle", Int. J. Automotive Technology) prints no vehicle
  // parameter: every value here is an ESTIMATE except the toe table (table 2), the
  // hydro-pneumatic spring law (eqs. 20-23) and the steering modes (eqs. 32-36).
  MultiAxleParams p;
  p.mass = 72000.0;  // ESTIMATE: ~72 t road weight, 12 t per axle, 58.9 kN per tire.
  // ESTIMATE: axle spacings 1.65, 2.60, 1.65, 2.00, 1.65 m (9.55 m first to last axle), CG at
  // their mean so that equal springs give equal axle loads.
  const std::array<double, 6> from_front = {0.0, 1.65, 4.25, 5.90, 7.90, 9.55};
  double mean = 0.0;
  for (double s : from_front) mean += s / 6.0;
  std::vector<double> x;
  for (double s : from_front) x.push_back(mean - s);  // 4.875, 3.225, ..., -4.675 m
  const std::vector<double> loads = StaticAxleLoads(x, p.mass * kGravity);
  const std::array<SteerMode, 6> modes = {SteerMode::kFront,    SteerMode::kFollow,
                                          SteerMode::kLowSpeed, SteerMode::kLowSpeed,
                                          SteerMode::kMidSpeed, SteerMode::kMidSpeed};
  constexpr double kUnsprung = 1150.0;  // ESTIMATE: axle, hubs, brakes and two 445/95 R25
                                        // wheels (tire ~180 kg, rim ~100 kg each) [kg]
  p.axles.resize(6);
  for (std::size_t i = 0; i < 6; ++i) {
    AxleSpec& a = p.axles[i];
    a.x = x[i];
    a.half_track = 1.25;  // ESTIMATE: 2.50 m track, 3.0 m wide vehicle
    a.roll_steer = 0.0;   // ESTIMATE: no roll-steer data; E_i = 0
    a.unsprung_mass = kUnsprung;
    a.unsprung_yaw_inertia = 1000.0;  // ESTIMATE: two wheels at 1.25 m plus the axle beam
    a.unsprung_cg_height = 0.70;      // ESTIMATE: loaded radius R0 - F_z/k_z ~ 0.74 - 0.04 m
    a.roll_center_height = 0.75;      // ESTIMATE
    a.roll_share = 1.0 / 6.0;         // eq. 23: the same hydro-pneumatic spring on every wheel
    a.static_load = loads[i];         // equal springs: 117.7 kN per axle
    a.steer_mode = modes[i];
  }
  ApplyPaperToeTable(&p);
  p.sprung_mass = p.mass - 6.0 * kUnsprung;  // 65100 kg
  // ESTIMATE: sprung body about 13 m x 2.75 m x 2.5 m (box inertias m (a^2 + b^2)/12), the
  // boom and superstructure raising the roll value: I_33 ~ 9.6e5, so I_z = I_33 + J_u with
  // J_u = sum m_i X_i^2 + I_zz,i = 8.3e4.
  p.yaw_inertia = 1.05e6;
  p.pitch_inertia = 9.5e5;    // ESTIMATE
  p.roll_inertia = 8.0e4;     // ESTIMATE (box: 7.5e4)
  p.inertia_xz = 1.0e4;       // ESTIMATE: small, boom and cab ahead of and above the CG
  p.roll_axis_height = 0.75;  // ESTIMATE: the roll centres' height
  p.sprung_cg_height = 1.05;  // ESTIMATE: sprung CG 1.80 m above ground, h_cg = 1.70 m
  // Roll stiffness and damping from the hydro-pneumatic springs (eqs. 13, 20-23), each spring
  // at its static displacement under half the axle's sprung load (strut at the wheel, lever
  // ratio 1: ESTIMATE), B_K = B_C = 1.70 m (ESTIMATE).
  const double spring_load = 0.5 * (loads[0] - kUnsprung * kGravity);  // 53.2 kN
  const double ks = HydroPneumaticStiffness(HydroPneumaticDisplacement(spring_load));
  const std::vector<double> k(6, ks), c(6, kHydroPneumaticDamping);
  const RollStiffnessDamping roll = RollStiffnessFromSprings(k, k, c, c, 1.70, 1.70);
  p.roll_stiffness = roll.stiffness;  // ~1.4e7 N m/rad (k_s ~ 1.6e6 N/m at x ~ 161 mm)
  p.roll_damping = roll.damping;      // ~2.6e6 N m s/rad (roll damping ratio ~ 0.9)
  p.steering_centre = -0.20;          // ESTIMATE: between axles 3 and 4
  p.Validate();
  return p;
}

MultiAxleRates MultiAxleDerivatives(const MultiAxleParams& params, const MultiAxleState& state,
                                    const MultiAxleInputs& inputs, const TireForceFn& tire,
                                    const MultiAxleOptions& options, MultiAxleOutput* out) {
  params.Validate();
  ValidateOptions(options);
  if (!tire) throw std::invalid_argument("MultiAxleDerivatives: tire force function is empty");
  if (out == nullptr) throw std::invalid_argument("MultiAxleDerivatives: out is null");
  return Evaluate(params, state, inputs.speed, inputs.speed_rate, inputs.steer, tire, options, out);
}

void Advance(const MultiAxleParams& params, const MultiAxleInputs& inputs, const TireForceFn& tire,
             double dt, const MultiAxleOptions& options, MultiAxleState* state,
             MultiAxleWorkspace* workspace) {
  params.Validate();
  ValidateOptions(options);
  kAdvance.Check(std::isfinite(dt) && dt > 0.0, "dt must be > 0 s", dt);
  kAdvance.Check(std::isfinite(inputs.speed) && inputs.speed > 0.0,
                 "inputs.speed u must be > 0 m/s (the slip angles of eq. 17 divide by it)",
                 inputs.speed);
  kAdvance.Check(std::isfinite(inputs.steer_rate), "inputs.steer_rate must be finite",
                 inputs.steer_rate);
  if (!tire) throw std::invalid_argument("Advance: tire force function is empty");
  if (state == nullptr || workspace == nullptr) {
    throw std::invalid_argument("Advance: state and workspace must not be null");
  }
  const MultiAxleState s0 = *state;
  auto stage = [&](const MultiAxleState& s, double fraction, MultiAxleOutput* out) {
    const double t = fraction * dt;
    return Evaluate(params, s, inputs.speed + t * inputs.speed_rate, inputs.speed_rate,
                    inputs.steer + t * inputs.steer_rate, tire, options, out);
  };
  const MultiAxleRates k1 = stage(s0, 0.0, &workspace->start);
  // Warm-start the later stages from the first (same-size copies: no allocation).
  workspace->stage.tire = workspace->start.tire;
  workspace->stage.heading_left = workspace->start.heading_left;
  workspace->stage.heading_right = workspace->start.heading_right;
  const MultiAxleRates k2 = stage(Add(s0, k1, 0.5 * dt), 0.5, &workspace->stage);
  const MultiAxleRates k3 = stage(Add(s0, k2, 0.5 * dt), 0.5, &workspace->stage);
  const MultiAxleRates k4 = stage(Add(s0, k3, dt), 1.0, &workspace->stage);
  const double w = dt / 6.0;
  state->v = s0.v + w * (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot);
  state->r = s0.r + w * (k1.r_dot + 2.0 * k2.r_dot + 2.0 * k3.r_dot + k4.r_dot);
  state->phi = s0.phi + w * (k1.phi_dot + 2.0 * k2.phi_dot + 2.0 * k3.phi_dot + k4.phi_dot);
  state->phi_dot =
      s0.phi_dot + w * (k1.phi_ddot + 2.0 * k2.phi_ddot + 2.0 * k3.phi_ddot + k4.phi_ddot);
}

}  // namespace tirewear::vehicle
