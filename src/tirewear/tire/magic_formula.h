#pragma once
// Magic Formula 6.1 / 6.2 steady-state tyre forces: pure and combined slip F_x, F_y, M_z.
// Equations: Pacejka, Tire and Vehicle Dynamics, 3rd ed. (2012), ch. 4, eqs. 4.E1-4.E67 (the
// force part), with the inflation-pressure terms of Besselink, Schmeitz and Pacejka, "An
// improved Magic Formula/Swift tyre model that can handle inflation pressure changes",
// Vehicle System Dynamics 48 (2010) (PPX1-4, PPY1-5). No turn slip (zeta_i = 1), F_z, slips,
// camber and pressure clipped to the file's ranges unless MfInput::limits is false.
//
// Axes: ISO-W (TYDEX W) contact-patch axes as in MFeval and the reference outputs: kappa > 0
// is traction (F_x > 0), alpha > 0 gives F_y < 0 (K_ya = PKY1 ... is negative).
// Low speed: below VXLOW the longitudinal slip is scaled by |V_x| / VXLOW, as MFeval does
// (MFeval also reduces the shifts there; that part is not implemented, docs/magic_formula.md).
// M_z: pure and combined (4.E31-4.E49, 4.E71-4.E78). M_x, M_y and the radii are not
// implemented yet (docs/magic_formula.md).

#include "tirewear/tire/tir_parameters.h"

namespace tirewear::tire {

struct MfInput {
  double fz_n = 0.0;       // vertical load, N (> 0)
  double kappa = 0.0;      // longitudinal slip, - (> 0 traction)
  double alpha_rad = 0.0;  // slip angle, rad
  double gamma_rad = 0.0;  // inclination (camber) angle, rad
  double vx_mps = 0.0;     // longitudinal speed of the wheel centre, m/s
  double p_pa = 0.0;       // inflation pressure, Pa; <= 0: the file's INFLPRES (else NOMPRES)
  /// MFeval's use mode 1xx: kappa, alpha, gamma and the pressure are clipped to the file's
  /// [LONG_SLIP_RANGE], [SLIP_ANGLE_RANGE], [INCLINATION_ANGLE_RANGE] and
  /// [INFLATION_PRESSURE_RANGE] (where the file gives both bounds) before the equations;
  /// false: use mode 2xx, no clipping.
  bool limits = true;
};

struct MfOutput {
  double fx_n = 0.0, fy_n = 0.0;    // combined slip forces
  double fx0_n = 0.0, fy0_n = 0.0;  // pure slip forces (4.E9, 4.E19)
  double mux = 0.0, muy = 0.0;      // friction coefficients (4.E13, 4.E23)
  double kxk = 0.0;                 // longitudinal slip stiffness, N (4.E15)
  double kya = 0.0;                 // cornering stiffness, N/rad (4.E25)
  double mz_n_m = 0.0;              // combined slip aligning moment, N m (4.E71)
  double mz0_n_m = 0.0;             // pure slip aligning moment, N m (4.E31)
  double t_m = 0.0;                 // pneumatic trail under combined slip, m (4.E73)
  double mzr_n_m = 0.0;             // residual moment under combined slip, N m (4.E75)
  double gxa = 0.0, gyk = 0.0;      // combined-slip weights (4.E51, 4.E59)
  double dx = 0.0, dy = 0.0;        // peak factors (4.E12, 4.E22)
};

class MagicFormula {
 public:
  /// Throws std::invalid_argument for a MF 5.2 file (FITTYP 6/21: another equation set).
  explicit MagicFormula(const TirParameters& p);
  MfOutput Evaluate(const MfInput& in) const;

 private:
  struct Range {
    bool on = false;
    double lo = 0.0, hi = 0.0;
    double Clip(double x) const { return on ? (x < lo ? lo : (x > hi ? hi : x)) : x; }
  };
  Range kappa_range_, alpha_range_, gamma_range_, p_range_;
  double fz0_, nompres_, inflpres_, vxlow_;
  double lfzo_, lcx_, lmux_, lex_, lkx_, lhx_, lvx_, lcy_, lmuy_, ley_, lky_, lkyc_, lhy_, lvy_,
      lxal_, lyka_, lvyka_;
  double pcx1_, pdx1_, pdx2_, pdx3_, pex1_, pex2_, pex3_, pex4_, pkx1_, pkx2_, pkx3_, phx1_, phx2_,
      pvx1_, pvx2_, ppx1_, ppx2_, ppx3_, ppx4_;
  double rbx1_, rbx2_, rbx3_, rcx1_, rex1_, rex2_, rhx1_;
  double pcy1_, pdy1_, pdy2_, pdy3_, pey1_, pey2_, pey3_, pey4_, pey5_, pky1_, pky2_, pky3_, pky4_,
      pky5_, pky6_, pky7_, phy1_, phy2_, pvy1_, pvy2_, pvy3_, pvy4_, ppy1_, ppy2_, ppy3_, ppy4_,
      ppy5_;
  double r0_;
  double qbz1_, qbz2_, qbz3_, qbz4_, qbz5_, qbz9_, qbz10_, qcz1_, qdz1_, qdz2_, qdz3_, qdz4_, qdz6_,
      qdz7_, qdz8_, qdz9_, qdz10_, qdz11_, qez1_, qez2_, qez3_, qez4_, qez5_, qhz1_, qhz2_, qhz3_,
      qhz4_, ppz1_, ppz2_, ssz1_, ssz2_, ssz3_, ssz4_, ltr_, lres_, lkzc_, ls_;
  double rby1_, rby2_, rby3_, rby4_, rcy1_, rey1_, rey2_, rhy1_, rhy2_, rvy1_, rvy2_, rvy3_, rvy4_,
      rvy5_, rvy6_;
};

}  // namespace tirewear::tire
