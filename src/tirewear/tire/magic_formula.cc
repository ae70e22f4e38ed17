#include "tirewear/tire/magic_formula.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tirewear::tire {
namespace {

// Small constants that keep the divisions finite (Pacejka 3rd ed. sec. 4.3.2: epsilon_x,
// epsilon_y, epsilon_K; MFeval uses 1e-6).
constexpr double kEps = 1e-6;
// The decaying friction scale lambda_mu' = A_mu lambda_mu* / (1 + (A_mu - 1) lambda_mu*),
// A_mu = 10 (4.E8).
double LambdaPrime(double l) { return 10.0 * l / (1.0 + 9.0 * l); }
double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }
// The curvature factors E are at most 1 (4.E14, 4.E24, 4.E44, ...); MFeval clips them only
// where the limit checks are on (use mode 1xx).
double ClipE(bool limits, double e) { return limits && e > 1.0 ? 1.0 : e; }

}  // namespace

MagicFormula::MagicFormula(const TirParameters& p) {
  if (p.version == MfVersion::kMf52) {
    throw std::invalid_argument(p.file +
                                ": a MF 5.2 file (FITTYP 6/21); the model implements MF 6.1/6.2");
  }
  auto range = [&](const char* lo, const char* hi) {
    Range r;
    r.on = p.Has(lo) && p.Has(hi);
    r.lo = p.Get(lo);
    r.hi = p.Get(hi);
    return r;
  };
  kappa_range_ = range("KPUMIN", "KPUMAX");
  alpha_range_ = range("ALPMIN", "ALPMAX");
  gamma_range_ = range("CAMMIN", "CAMMAX");
  p_range_ = range("PRESMIN", "PRESMAX");
  lfzo_ = p.Get("LFZO");
  fz0_ = p.Get("FNOMIN") * lfzo_;  // F_z0' (4.E1)
  nompres_ = p.Get("NOMPRES");
  inflpres_ = p.Has("INFLPRES") ? p.Get("INFLPRES") : nompres_;
  vxlow_ = p.Has("VXLOW") ? p.Get("VXLOW") : 1.0;  // MFeval's default, m/s
  lcx_ = p.Get("LCX"), lmux_ = p.Get("LMUX"), lex_ = p.Get("LEX"), lkx_ = p.Get("LKX");
  lhx_ = p.Get("LHX"), lvx_ = p.Get("LVX"), lcy_ = p.Get("LCY"), lmuy_ = p.Get("LMUY");
  ley_ = p.Get("LEY"), lky_ = p.Get("LKY"), lkyc_ = p.Get("LKYC"), lhy_ = p.Get("LHY");
  lvy_ = p.Get("LVY"), lxal_ = p.Get("LXAL"), lyka_ = p.Get("LYKA"), lvyka_ = p.Get("LVYKA");
  pcx1_ = p.Get("PCX1"), pdx1_ = p.Get("PDX1"), pdx2_ = p.Get("PDX2"), pdx3_ = p.Get("PDX3");
  pex1_ = p.Get("PEX1"), pex2_ = p.Get("PEX2"), pex3_ = p.Get("PEX3"), pex4_ = p.Get("PEX4");
  pkx1_ = p.Get("PKX1"), pkx2_ = p.Get("PKX2"), pkx3_ = p.Get("PKX3");
  phx1_ = p.Get("PHX1"), phx2_ = p.Get("PHX2"), pvx1_ = p.Get("PVX1"), pvx2_ = p.Get("PVX2");
  ppx1_ = p.Get("PPX1"), ppx2_ = p.Get("PPX2"), ppx3_ = p.Get("PPX3"), ppx4_ = p.Get("PPX4");
  rbx1_ = p.Get("RBX1"), rbx2_ = p.Get("RBX2"), rbx3_ = p.Get("RBX3"), rcx1_ = p.Get("RCX1");
  rex1_ = p.Get("REX1"), rex2_ = p.Get("REX2"), rhx1_ = p.Get("RHX1");
  pcy1_ = p.Get("PCY1"), pdy1_ = p.Get("PDY1"), pdy2_ = p.Get("PDY2"), pdy3_ = p.Get("PDY3");
  pey1_ = p.Get("PEY1"), pey2_ = p.Get("PEY2"), pey3_ = p.Get("PEY3"), pey4_ = p.Get("PEY4");
  pey5_ = p.Get("PEY5"), pky1_ = p.Get("PKY1"), pky2_ = p.Get("PKY2"), pky3_ = p.Get("PKY3");
  pky4_ = p.Get("PKY4"), pky5_ = p.Get("PKY5"), pky6_ = p.Get("PKY6"), pky7_ = p.Get("PKY7");
  phy1_ = p.Get("PHY1"), phy2_ = p.Get("PHY2"), pvy1_ = p.Get("PVY1"), pvy2_ = p.Get("PVY2");
  pvy3_ = p.Get("PVY3"), pvy4_ = p.Get("PVY4"), ppy1_ = p.Get("PPY1"), ppy2_ = p.Get("PPY2");
  ppy3_ = p.Get("PPY3"), ppy4_ = p.Get("PPY4"), ppy5_ = p.Get("PPY5");
  rby1_ = p.Get("RBY1"), rby2_ = p.Get("RBY2"), rby3_ = p.Get("RBY3"), rby4_ = p.Get("RBY4");
  rcy1_ = p.Get("RCY1"), rey1_ = p.Get("REY1"), rey2_ = p.Get("REY2"), rhy1_ = p.Get("RHY1");
  rhy2_ = p.Get("RHY2"), rvy1_ = p.Get("RVY1"), rvy2_ = p.Get("RVY2"), rvy3_ = p.Get("RVY3");
  r0_ = p.Get("UNLOADED_RADIUS");
  qbz1_ = p.Get("QBZ1"), qbz2_ = p.Get("QBZ2"), qbz3_ = p.Get("QBZ3"), qbz4_ = p.Get("QBZ4");
  qbz5_ = p.Get("QBZ5"), qbz9_ = p.Get("QBZ9"), qbz10_ = p.Get("QBZ10"), qcz1_ = p.Get("QCZ1");
  qdz1_ = p.Get("QDZ1"), qdz2_ = p.Get("QDZ2"), qdz3_ = p.Get("QDZ3"), qdz4_ = p.Get("QDZ4");
  qdz6_ = p.Get("QDZ6"), qdz7_ = p.Get("QDZ7"), qdz8_ = p.Get("QDZ8"), qdz9_ = p.Get("QDZ9");
  qdz10_ = p.Get("QDZ10"), qdz11_ = p.Get("QDZ11"), qez1_ = p.Get("QEZ1"), qez2_ = p.Get("QEZ2");
  qez3_ = p.Get("QEZ3"), qez4_ = p.Get("QEZ4"), qez5_ = p.Get("QEZ5"), qhz1_ = p.Get("QHZ1");
  qhz2_ = p.Get("QHZ2"), qhz3_ = p.Get("QHZ3"), qhz4_ = p.Get("QHZ4"), ppz1_ = p.Get("PPZ1");
  ppz2_ = p.Get("PPZ2"), ssz1_ = p.Get("SSZ1"), ssz2_ = p.Get("SSZ2"), ssz3_ = p.Get("SSZ3");
  ssz4_ = p.Get("SSZ4"), ltr_ = p.Get("LTR"), lres_ = p.Get("LRES"), lkzc_ = p.Get("LKZC");
  ls_ = p.Get("LS");
  rvy4_ = p.Get("RVY4"), rvy5_ = p.Get("RVY5"), rvy6_ = p.Get("RVY6");
}

MfOutput MagicFormula::Evaluate(const MfInput& in) const {
  MfOutput o;
  const double fz = in.fz_n;
  const Range none;
  const double gamma = (in.limits ? gamma_range_ : none).Clip(in.gamma_rad);
  const double alpha = (in.limits ? alpha_range_ : none).Clip(in.alpha_rad);
  // Low speed: MFeval scales kappa by |V_x| / VXLOW below VXLOW.
  double kappa = (in.limits ? kappa_range_ : none).Clip(in.kappa);
  if (std::abs(in.vx_mps) < vxlow_) kappa *= std::abs(in.vx_mps) / vxlow_;
  const double p = (in.limits ? p_range_ : none).Clip(in.p_pa > 0.0 ? in.p_pa : inflpres_);
  const double dfz = (fz - fz0_) / fz0_;                                // 4.E2a
  const double dpi = nompres_ > 0.0 ? (p - nompres_) / nompres_ : 0.0;  // 4.E2b
  const double lmux_p = LambdaPrime(lmux_);  // LMUV = 0: lambda* = lambda
  const double lmuy_p = LambdaPrime(lmuy_);

  // Pure longitudinal slip, 4.E9-4.E18.
  const double shx = (phx1_ + phx2_ * dfz) * lhx_;                // 4.E17
  const double svx = fz * (pvx1_ + pvx2_ * dfz) * lvx_ * lmux_p;  // 4.E18
  const double kx = kappa + shx;                                  // 4.E10
  const double cx = pcx1_ * lcx_;                                 // 4.E11
  o.mux = (pdx1_ + pdx2_ * dfz) * (1.0 + ppx3_ * dpi + ppx4_ * dpi * dpi) *
          (1.0 - pdx3_ * gamma * gamma) * lmux_;  // 4.E13
  o.dx = o.mux * fz;                              // 4.E12
  const double ex = ClipE(in.limits, (pex1_ + pex2_ * dfz + pex3_ * dfz * dfz) *
                                         (1.0 - pex4_ * Sign(kx)) * lex_);  // 4.E14
  o.kxk = fz * (pkx1_ + pkx2_ * dfz) * std::exp(pkx3_ * dfz) *
          (1.0 + ppx1_ * dpi + ppx2_ * dpi * dpi) * lkx_;  // 4.E15
  const double bx = o.kxk / (cx * o.dx + kEps);            // 4.E16
  o.fx0_n =
      o.dx * std::sin(cx * std::atan(bx * kx - ex * (bx * kx - std::atan(bx * kx)))) + svx;  // 4.E9

  // Pure lateral slip, 4.E19-4.E30 (alpha* = alpha, gamma* = gamma: MFeval's default use mode).
  const double cy = pcy1_ * lcy_;  // 4.E21
  o.muy = (pdy1_ + pdy2_ * dfz) * (1.0 + ppy3_ * dpi + ppy4_ * dpi * dpi) *
          (1.0 - pdy3_ * gamma * gamma) * lmuy_;  // 4.E23
  o.dy = o.muy * fz;                              // 4.E22
  o.kya = pky1_ * fz0_ * (1.0 + ppy1_ * dpi) * (1.0 - pky3_ * std::abs(gamma)) *
          std::sin(pky4_ * std::atan((fz / fz0_) /
                                     ((pky2_ + pky5_ * gamma * gamma) * (1.0 + ppy2_ * dpi)))) *
          lky_;                                                                  // 4.E25
  const double svyg = fz * (pvy3_ + pvy4_ * dfz) * gamma * lkyc_ * lmuy_p;       // 4.E28
  const double kyg0 = fz * (pky6_ + pky7_ * dfz) * (1.0 + ppy5_ * dpi) * lkyc_;  // 4.E30
  const double kya_eps = o.kya + kEps * Sign(o.kya);
  const double shy = (phy1_ + phy2_ * dfz) * lhy_ + (kyg0 * gamma - svyg) / kya_eps;  // 4.E27
  const double svy = fz * (pvy1_ + pvy2_ * dfz) * lvy_ * lmuy_p + svyg;               // 4.E29
  const double ay = alpha + shy;                                                      // 4.E20
  const double ey =
      ClipE(in.limits, (pey1_ + pey2_ * dfz) *
                           (1.0 + pey5_ * gamma * gamma - (pey3_ + pey4_ * gamma) * Sign(ay)) *
                           ley_);                                  // 4.E24
  const double by = o.kya / (cy * o.dy + kEps * Sign(cy * o.dy));  // 4.E26
  o.fy0_n = o.dy * std::sin(cy * std::atan(by * ay - ey * (by * ay - std::atan(by * ay)))) +
            svy;  // 4.E19

  // Combined slip F_x, 4.E50-4.E57.
  const double cxa = rcx1_;                                  // 4.E55
  const double exa = ClipE(in.limits, rex1_ + rex2_ * dfz);  // 4.E56
  const double bxa =
      (rbx1_ + rbx3_ * gamma * gamma) * std::cos(std::atan(rbx2_ * kappa)) * lxal_;  // 4.E54
  const double as = alpha + rhx1_;                                                   // 4.E53
  auto gx = [&](double a) {
    return std::cos(cxa * std::atan(bxa * a - exa * (bxa * a - std::atan(bxa * a))));
  };
  o.gxa = gx(as) / gx(rhx1_);  // 4.E51
  o.fx_n = o.gxa * o.fx0_n;    // 4.E50

  // Combined slip F_y, 4.E58-4.E67.
  const double dvyk = o.muy * fz * (rvy1_ + rvy2_ * dfz + rvy3_ * gamma) *
                      std::cos(std::atan(rvy4_ * alpha));                          // 4.E67
  const double svyk = dvyk * std::sin(rvy5_ * std::atan(rvy6_ * kappa)) * lvyka_;  // 4.E66
  const double shyk = rhy1_ + rhy2_ * dfz;                                         // 4.E65
  const double eyk = ClipE(in.limits, rey1_ + rey2_ * dfz);                        // 4.E64
  const double cyk = rcy1_;                                                        // 4.E63
  const double byk = (rby1_ + rby4_ * gamma * gamma) *
                     std::cos(std::atan(rby2_ * (alpha - rby3_))) * lyka_;  // 4.E62
  auto gy = [&](double k) {
    return std::cos(cyk * std::atan(byk * k - eyk * (byk * k - std::atan(byk * k))));
  };
  o.gyk = gy(kappa + shyk) / gy(shyk);  // 4.E59
  o.fy_n = o.gyk * o.fy0_n + svyk;      // 4.E58

  // F_y' of 4.E74 as MFeval forms it: G_yk (of the actual camber) times the pure-slip lateral
  // force at gamma = 0 (4.E19-4.E30 evaluated again with gamma = 0); S_Vyk left out.
  double fy_prime = 0.0;
  {
    const double dy0 = (pdy1_ + pdy2_ * dfz) * (1.0 + ppy3_ * dpi + ppy4_ * dpi * dpi) * lmuy_ * fz;
    const double kya0 = pky1_ * fz0_ * (1.0 + ppy1_ * dpi) *
                        std::sin(pky4_ * std::atan((fz / fz0_) / (pky2_ * (1.0 + ppy2_ * dpi)))) *
                        lky_;
    const double ay0 = alpha + (phy1_ + phy2_ * dfz) * lhy_;
    const double svy0 = fz * (pvy1_ + pvy2_ * dfz) * lvy_ * lmuy_p;
    const double ey0 = ClipE(in.limits, (pey1_ + pey2_ * dfz) * (1.0 - pey3_ * Sign(ay0)) * ley_);
    const double by0 = kya0 / (cy * dy0 + kEps * Sign(cy * dy0));
    const double fy00 =
        dy0 * std::sin(cy * std::atan(by0 * ay0 - ey0 * (by0 * ay0 - std::atan(by0 * ay0)))) + svy0;
    fy_prime = o.gyk * fy00;
  }

  // Aligning moment, pure slip 4.E31-4.E49 with the forms of Besselink et al. 2010 for B_t
  // (QBZ4 gamma, QBZ5 |gamma|) as MFeval; no turn slip (zeta = 1), V_cx > 0.
  const double vx = std::abs(in.vx_mps) > 0.0 ? in.vx_mps : 1.0;
  const double vsy = std::tan(alpha) * vx;
  const double cos_a = vx / std::sqrt(vx * vx + vsy * vsy);  // cos'(alpha) = V_cx / V_c, 4.E6
  const double sgn_vx = Sign(vx);
  const double sht = qhz1_ + qhz2_ * dfz + (qhz3_ + qhz4_ * dfz) * gamma;  // 4.E35
  const double shf = shy + svy / kya_eps;                                  // 4.E38
  const double at = alpha + sht;                                           // 4.E34
  const double ar = alpha + shf;                                           // 4.E37
  const double bt = (qbz1_ + qbz2_ * dfz + qbz3_ * dfz * dfz) *
                    (1.0 + qbz4_ * gamma + qbz5_ * std::abs(gamma)) * lky_ / lmuy_;  // 4.E40
  const double ct = qcz1_;                                                           // 4.E41
  const double dt0 =
      fz * (r0_ / fz0_) * (qdz1_ + qdz2_ * dfz) * (1.0 - ppz1_ * dpi) * ltr_ * sgn_vx;  // 4.E42
  const double dt = dt0 * (1.0 + qdz3_ * gamma + qdz4_ * gamma * gamma);                // 4.E43
  const double et = ClipE(
      in.limits, (qez1_ + qez2_ * dfz + qez3_ * dfz * dfz) *
                     (1.0 + (qez4_ + qez5_ * gamma) * (2.0 / M_PI) * std::atan(bt * ct * at)));
  const double br = qbz9_ * lky_ / lmuy_ + qbz10_ * by * cy;  // 4.E45
  const double cr = 1.0;                                      // 4.E46
  const double dr = fz * r0_ *
                    ((qdz6_ + qdz7_ * dfz) * lres_ + ((qdz8_ + qdz9_ * dfz) * (1.0 + ppz2_ * dpi) +
                                                      (qdz10_ + qdz11_ * dfz) * std::abs(gamma)) *
                                                         gamma * lkzc_) *
                    lmuy_ * sgn_vx * cos_a;  // 4.E47
  auto trail = [&](double a) {
    return dt * std::cos(ct * std::atan(bt * a - et * (bt * a - std::atan(bt * a)))) * cos_a;
  };
  o.mz0_n_m = -trail(at) * o.fy0_n + dr * std::cos(cr * std::atan(br * ar));  // 4.E31-4.E36

  // Combined slip 4.E71-4.E78: M_z = -t F_y' + M_zr + s F_x.
  const double kr = o.kxk / kya_eps;
  // Equivalent slip angles in the form of Besselink et al. 2010 (as MFeval, which follows TNO
  // MF-Tyre 6.1 here): atan(sqrt(tan^2 alpha + (K_xk / K_ya')^2 kappa^2)) sgn(alpha).
  const double at_eq =
      std::atan(std::sqrt(std::tan(at) * std::tan(at) + kr * kr * kappa * kappa)) * Sign(at);
  const double ar_eq =
      std::atan(std::sqrt(std::tan(ar) * std::tan(ar) + kr * kr * kappa * kappa)) * Sign(ar);
  const double s =
      r0_ * (ssz1_ + ssz2_ * (o.fy_n / fz0_) + (ssz3_ + ssz4_ * dfz) * gamma) * ls_;  // 4.E76
  o.t_m = trail(at_eq);                                                               // 4.E73
  o.mzr_n_m = dr * std::cos(cr * std::atan(br * ar_eq));                              // 4.E75
  o.mz_n_m = -o.t_m * fy_prime + o.mzr_n_m + s * o.fx_n;                              // 4.E71
  return o;
}

}  // namespace tirewear::tire
