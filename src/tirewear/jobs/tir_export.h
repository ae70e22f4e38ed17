#pragma once
// A Magic Formula 6.1 tyre property file fitted to a scenario's brush tire (tirewear export-tir;
// docs/tire_fit.md, "export-tir"): the inverse of jobs/tire_fit.h.
//
// The brush tire of the scenario ([tire], [contact_patch], [friction], [rubber]) is evaluated
// through its contact patch at camber 0, the chosen pressure, tread temperature and speed, new
// tread, flat road, at loads 0.5-1.5 x FNOMIN: pure longitudinal slip F_x0(kappa) for kappa in
// [-0.3, 0.3] (step 0.01), pure lateral slip F_y0(alpha) and M_z0(alpha) for alpha in
// [-15, 15] deg (step 0.5 deg), and combined slip at FNOMIN on a grid of kappa and alpha. The
// Magic Formula 6.1 coefficients are then fitted stage by stage (NLopt, derivative-free BOBYQA
// inside bounds; deterministic), the model side always being tire::MagicFormula itself on the
// parameters to be written (so the file reproduces what was fitted):
//   1. D_x: PDX1, PDX2 by weighted linear least squares on D_x/F_z = PDX1 + PDX2 dfz (4.E13),
//      residual D_x,MF / D_x,brush - 1 at each load; K_x: PKX1, PKX2, PKX3 (4.E15), residual
//      ln(K_x,MF / K_x,brush);
//   2. the F_x0 shape with D_x, K_x held: PCX1, PEX1, PEX2, PEX3, PEX4, residual
//      (F_x0,MF - F_x0,brush) / D_x,brush at every kappa and load, equally weighted;
//   3. likewise D_y (PDY1, PDY2), K_y (PKY1, PKY2, PKY4; 4.E25) and the F_y0 shape (PCY1, PEY1,
//      PEY2, PEY3) over alpha, residual normalised by D_y,brush;
//   4. M_z0 (pneumatic trail 4.E33-4.E44): QBZ1, QBZ2, QBZ3, QCZ1, QDZ1, QDZ2, QEZ1, QEZ2,
//      residual (M_z0,MF - M_z0,brush) / max |M_z0,brush| at each load; the residual moment
//      M_zr is zero (QDZ6-QDZ11, QBZ9, QBZ10 = 0: the brush at camber 0 is symmetric);
//   5. combined slip at FNOMIN (4.E50-4.E62): RBX1, RBX2, RCX1, RBY1, RBY2, RCY1, residual the
//      F_x and F_y errors normalised by D_x, D_y, kappa in {+-0.02, +-0.05, +-0.1, +-0.2} and
//      alpha in {1, 2, 4, 8} deg.
// Shifts (PHX, PVX, PHY, PVY, RHX, RHY, RVY) are zero: the brush at camber 0 has no conicity or
// ply steer. Camber and pressure coefficients are zero (the fit is at one pressure and camber
// 0; PFZ1 carries the brush's k_z(p)), so the file describes the tire at the pressure fitted.
// Brush "peak" D: the largest |F| of the sampled curve and of full sliding (kappa = 1 and -0.9,
// alpha =
// +-0.6 rad), over both slip directions; K_x = F_x / kappa at kappa = 1e-6, K_y = -F_y / tan
// alpha at alpha = 1e-6 rad (as jobs/tire_fit.h EvaluateBrush).
// Geometry: UNLOADED_RADIUS, WIDTH (the tread width), VERTICAL_STIFFNESS at NOMPRES and PFZ1
// from k_z(p) = k_z0 + k_zp p (exact: C_z (1 + PFZ1 dpi)), Q_RA1, Q_RA2 from the Swift contact
// length coefficients where the scenario uses them.

#include <string>
#include <string_view>
#include <vector>

#include "tirewear/sim/scenario.h"
#include "tirewear/tire/tir_parameters.h"

namespace tirewear::jobs {

struct TirExportOptions {
  double nominal_load = 0.0;  ///< FNOMIN [N]; <= 0: the scenario's [rig] load
  double pressure = 0.0;      ///< [Pa]; <= 0: the scenario's tire pressure
  double temperature = 0.0;   ///< tread surface and bulk [K]; <= 0: the initial temperature
  double speed = 16.7;        ///< LONGVL and the brush's speed [m/s], > 1 (MFeval's default)
  std::vector<double> load_factors = {0.5, 0.75, 1.0, 1.25, 1.5};  ///< x FNOMIN
  int max_evaluations = 3000;                                      ///< NLopt, per stage
};

/// Brush and fitted Magic Formula at one load.
struct TirExportPoint {
  double load = 0.0;                   ///< F_z [N]
  double kx_brush = 0.0, kx_mf = 0.0;  ///< K_x [N per unit slip]
  double ky_brush = 0.0, ky_mf = 0.0;  ///< K_y [N/rad], magnitude
  double dx_brush = 0.0, dx_mf = 0.0;  ///< peak |F_x| [N] (MF: D_x)
  double dy_brush = 0.0, dy_mf = 0.0;  ///< peak |F_y| [N] (MF: D_y)
  double mz_peak_brush = 0.0;          ///< max |M_z0| of the brush over alpha [N m]
  /// RMS over the curve of (MF - brush), relative to D_x, D_y and max |M_z0| of the brush [-].
  double fx_rms = 0.0, fy_rms = 0.0, mz_rms = 0.0;
};

struct TirExportResult {
  tire::TirParameters tir;  ///< the fitted parameter set (SI), as WriteTir writes it
  double nominal_load = 0.0, pressure = 0.0, temperature = 0.0, speed = 0.0;
  std::vector<TirExportPoint> points;
  double combined_fx_rms = 0.0, combined_fy_rms = 0.0;  ///< relative to D_x, D_y at FNOMIN
  std::vector<std::string> notes;
  int evaluations = 0;  ///< objective evaluations, all stages
};

/// Fits. Throws common::InputError (scenario file, key) where the scenario's tire is not a brush
/// tire ("tire.model") or no load is known ("--load-n"), std::invalid_argument for bad options.
TirExportResult ExportTir(const sim::Scenario& scenario, const TirExportOptions& options = {});

/// The .tir text (io/tir_writer.h) with a header naming the scenario and the fit errors.
std::string TirExportText(const TirExportResult& result, std::string_view scenario_source);

}  // namespace tirewear::jobs
