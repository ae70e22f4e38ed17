#pragma once
// Tread state: worn depth w(j, k) per strip j and circumferential sector k, and the wear-step
// progression (docs/model_reference.md, wear laws and tread state; Ly et al. 2025 section 3.2
// remeshes the tread after each 0.001 mm wear step).
//
// Wear is deposited per strip as a volume together with the arc of tread material that passed
// through the contact patch during the step: from (theta_begin - a/R) to (theta_end + a/R),
// theta the wheel angle [rad]. The volume is spread uniformly over that arc, which is exact for
// a patch that is steady over the step; a locked wheel puts all of it on the sectors in the
// patch, so flat spots appear. Whole revolutions are added to a per-strip uniform layer in O(1).
// Depth = volume / (sector area), sector area = strip width * R0 * (2 pi / N_s).
//
// Two maps are kept: the accumulated map (all wear so far) and the committed map (the tread
// geometry the footprint and block stiffness see). A wear step commits the accumulated map;
// it is due when the largest depth change since the last commit reaches step_depth, or when
// the distance since the last commit reaches step_distance (if > 0).
//
// The tread is finite: no cell's worn depth ever exceeds the tread depth h0. A deposit that
// would wear through is cut at h0 and only the volume actually removed is counted (mass lost
// <= rho x tread volume, issue 8 item 3); removed_beyond_tread() keeps what was cut off, and
// MaxDepth() is tracked as deposits arrive (O(1)), so a run can stop at its minimum tread depth
// after every step.
//
// Validated against: hand-computed deposits and conservation of volume
// (wear/test/tread_state_test.cc).

#include <cstdint>
#include <span>
#include <vector>

namespace tirewear::wear {

struct TreadStateParams {
  int num_strips = 22;         ///< N_y, >= 1
  int num_sectors = 88;        ///< N_s, >= 1
  double strip_width = 0.0;    ///< w_s [m], > 0
  double radius = 0.0;         ///< R0, unworn outer radius [m], > 0
  double tread_depth = 0.0;    ///< h0 [m], > 0
  double density = 0.0;        ///< rho [kg/m^3], > 0
  double step_depth = 1.0e-6;  ///< depth change that triggers a wear step [m], > 0
  double step_distance = 0.0;  ///< distance that triggers a wear step [m], >= 0 (0 = off)
  void Validate() const;       ///< throws std::invalid_argument naming the field
};

class TreadState {
 public:
  explicit TreadState(const TreadStateParams& params);  ///< validates

  /// Adds volume [m^3] >= 0 to strip j, spread over the material arc
  /// [theta_begin - half_arc, theta_end + half_arc] [rad] (theta_end >= theta_begin is not
  /// required: the arc is taken between the two in either direction).
  void Deposit(int strip, double volume, double theta_begin, double theta_end, double half_arc);
  /// Deposit(j, volume, ...) for every strip j, the arc worked out once (whole-patch wear).
  void DepositAllStrips(double volume, double theta_begin, double theta_end, double half_arc);
  /// Adds volume [m^3] >= 0 to every strip as a layer of even depth round the circumference,
  /// V / (w_s 2 pi R0) (a law without circumferential resolution: whole-patch wear).
  void DepositLayer(double volume);
  /// Adds rolled distance [m] (for the distance trigger and reports).
  void AddDistance(double distance);

  bool StepDue() const;
  /// Commits the accumulated map to the geometry; returns the number of steps so far.
  std::int64_t CommitStep();

  /// Committed worn depth per strip averaged over the sectors within +-half_arc of theta
  /// (the material now in the patch) [m], written to out (N_y).
  void CommittedDepthInPatch(double theta, double half_arc, std::span<double> out) const;
  /// Committed mean depth of the whole tread [m] (radius reduction).
  double CommittedMeanDepth() const;
  /// Accumulated depth (N_y x N_s) [m], row-major by strip; includes the uniform layer.
  std::vector<double> DepthMap() const;
  /// Accumulated depth per strip averaged over sectors (N_y) [m].
  std::vector<double> StripMeanDepth() const;
  double MaxDepth() const { return max_depth_; }  ///< largest accumulated depth [m], <= h0
  /// Volume that deposits would have removed below the tread base and that was not removed
  /// (the tread was already gone there) [m^3].
  double volume_beyond_tread() const { return volume_beyond_tread_; }
  double volume_lost() const { return volume_; }                  ///< [m^3]
  double mass_lost() const { return volume_ * params_.density; }  ///< [kg]
  std::int64_t steps() const { return steps_; }
  double distance() const { return distance_; }  ///< [m]
  const TreadStateParams& params() const { return params_; }

 private:
  void DepositStrips(int first, int last, double volume, double theta_begin, double theta_end,
                     double half_arc);
  /// After a deposit on strip j: cuts every cell deeper than h0 back to h0 (the strip's uniform
  /// layer folded into its sectors first), taking the cut volume off volume_.
  void LimitToTread(int strip);
  /// Updates max_depth_ from strip j and cuts it at the tread depth where needed.
  void AfterDeposit(int strip) {
    const double top = strip_sector_max_[strip] + uniform_depth_[strip];
    if (top > params_.tread_depth) {
      LimitToTread(strip);
    } else if (top > max_depth_) {
      max_depth_ = top;
    }
  }

  TreadStateParams params_;
  std::vector<double> sector_depth_;       // accumulated, excluding uniform layer (N_y x N_s) [m]
  std::vector<double> uniform_depth_;      // accumulated uniform layer per strip (N_y) [m]
  std::vector<double> committed_;          // committed total depth (N_y x N_s) [m]
  std::vector<double> committed_at_step_;  // accumulated total at last commit (N_y x N_s)
  std::vector<double> strip_max_change_;   // largest depth change since commit per strip (N_y) [m]
  double max_change_since_commit_ = 0.0;   // upper bound of depth change since commit [m]
  std::vector<double> strip_sector_max_;   // largest sector_depth_ per strip (N_y) [m]
  double committed_mean_ = 0.0;            // mean of committed_ [m]
  double max_depth_ = 0.0;                 // largest accumulated total depth [m]
  double volume_beyond_tread_ = 0.0;       // cut off at the tread base [m^3]
  double volume_ = 0.0;
  double distance_ = 0.0;
  double distance_at_commit_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace tirewear::wear
