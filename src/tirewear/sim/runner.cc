#include "tirewear/sim/runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "tirewear/common/errors.h"
#include "tirewear/common/trace.h"
#include "tirewear/common/units.h"
#include "tirewear/road/iso8608.h"
#include "tirewear/sim/rigs/make_rig.h"
#include "tirewear/sim/wheel_corner.h"
#include "tirewear/tire/rubber.h"

namespace tirewear::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Accumulates one phase's figures for one tire.
struct PhaseAccumulator {
  PhaseSummary sum;
  double temperature_time = 0.0;
  double mass0 = 0.0, volume0 = 0.0, energy0 = 0.0;
  std::int64_t steps0 = 0;

  void Begin(const PhaseConfig& p, const WheelCorner& c) {
    sum = PhaseSummary{};
    sum.name = p.name;
    sum.report = p.report;
    sum.min_hardness = std::numeric_limits<double>::infinity();
    sum.max_tread_temperature = -std::numeric_limits<double>::infinity();
    mass0 = c.tread().mass_lost();
    volume0 = c.tread().volume_lost();
    energy0 = c.friction_energy();
    steps0 = c.tread().steps();
    temperature_time = 0.0;
  }
  void Sample(const WheelCorner& c, double dt) {
    const double ts = c.temperatures().surface;
    temperature_time += ts * dt;
    sum.max_tread_temperature = std::max(sum.max_tread_temperature, ts);
    sum.min_hardness = std::min(sum.min_hardness, c.hardness());
  }
  void End(const WheelCorner& c, double duration, double distance, bool rest) {
    sum.duration = duration;
    sum.distance = distance;
    sum.mass_loss = c.tread().mass_lost() - mass0;
    sum.volume_loss = c.tread().volume_lost() - volume0;
    sum.friction_energy = c.friction_energy() - energy0;
    sum.wear_steps = c.tread().steps() - steps0;
    sum.mean_tread_temperature = duration > 0 ? temperature_time / duration : 0.0;
    if (rest) {
      sum.mean_tread_temperature = sum.max_tread_temperature = c.temperatures().surface;
      sum.min_hardness = c.hardness();
    }
  }
};

/// Sum of the reported phases of one tire.
PhaseSummary TotalOf(const std::vector<PhaseSummary>& phases) {
  PhaseSummary t;
  t.name = "total";
  t.min_hardness = std::numeric_limits<double>::infinity();
  t.max_tread_temperature = -std::numeric_limits<double>::infinity();
  double temp_time = 0.0;
  for (const auto& p : phases) {
    if (!p.report) continue;
    t.duration += p.duration;
    t.distance += p.distance;
    t.mass_loss += p.mass_loss;
    t.volume_loss += p.volume_loss;
    t.friction_energy += p.friction_energy;
    t.wear_steps += p.wear_steps;
    t.saturated_steps += p.saturated_steps;
    t.max_tread_temperature = std::max(t.max_tread_temperature, p.max_tread_temperature);
    t.min_hardness = std::min(t.min_hardness, p.min_hardness);
    temp_time += p.mean_tread_temperature * p.duration;
  }
  t.mean_tread_temperature = t.duration > 0 ? temp_time / t.duration : 0.0;
  return t;
}

/// The same phase over several tires: masses and energies add, the vehicle's distance and
/// duration are shared, temperatures average (means) or take extremes.
PhaseSummary Combine(const std::vector<const PhaseSummary*>& tires) {
  PhaseSummary c = *tires.front();
  if (tires.size() == 1) return c;
  c.mass_loss = c.volume_loss = c.friction_energy = 0.0;
  c.wear_steps = c.saturated_steps = 0;
  c.mean_tread_temperature = 0.0;
  for (const PhaseSummary* t : tires) {
    c.mass_loss += t->mass_loss;
    c.volume_loss += t->volume_loss;
    c.friction_energy += t->friction_energy;
    c.wear_steps += t->wear_steps;
    c.saturated_steps += t->saturated_steps;
    c.mean_tread_temperature += t->mean_tread_temperature / static_cast<double>(tires.size());
    c.max_tread_temperature = std::max(c.max_tread_temperature, t->max_tread_temperature);
    c.min_hardness = std::min(c.min_hardness, t->min_hardness);
  }
  return c;
}

/// Step count of a phase of `duration` [s] at steps of at most dt_max [s]: computed in double,
/// checked finite and within kMaxStepsPerPhase, then cast (issue 8 item 1: an int once
/// overflowed and ran a 60 s phase as one step). At least one step.
std::int64_t StepCount(const Scenario& s, const PhaseConfig& p, double duration, double dt_max,
                       const char* key) {
  const double n = std::ceil(duration / dt_max - 1e-9);
  if (!(std::isfinite(n) && n <= kMaxStepsPerPhase)) {
    throw common::InputError(
        s.source, 0, key,
        fmt::format("phase '{}' would need {} steps ({} s at steps of at most {} s), more than "
                    "the bound of {} steps per phase",
                    p.name, n, duration, dt_max, kMaxStepsPerPhase));
  }
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(n));
}

/// What one corner noticed during one phase, counted in plain integers in the step loop and
/// turned into warnings once at the phase's end (docs/warnings.md).
struct CornerTally {
  std::int64_t saturated = 0;
  double shortfall = 0.0;           // largest |demand - F_x| of a saturated step [N]
  double saturated_time = 0.0;      // time of the saturated steps [s]
  double shortfall_integral = 0.0;  // integral of |demand - F_x| over them [N s]
  std::int64_t lifted = 0;
  std::int64_t held = 0;                    // steps with T_s outside the hardness table
  double excursion = 0.0;                   // furthest, signed (< 0 below the table) [K]
  double excursion_temperature = 0.0;       // T_s there [K]
  std::int64_t held_bulk = 0;               // the same at T_b (the brush patch's block modulus)
  double excursion_bulk = 0.0;              // [K]
  double excursion_bulk_temperature = 0.0;  // T_b there [K]
  std::int64_t deflection = 0;              // steps with F_z / k_z > R0 / 2 (loaded radius held)
  double deflection_worst = 0.0;            // largest F_z / k_z [m]
};

class Loop {
 public:
  Loop(const Scenario& s, Rig& rig, const RunOptions& o) : s_(s), rig_(rig), opt_(o) {
    const std::size_t n = rig.wheels().size();
    if (n == 0) throw std::invalid_argument("rig '" + std::string(rig.type()) + "' has no wheel");
    {
      // The rig's needs against the tire model's outputs, before anything else is set up.
      const std::unique_ptr<tire::TireForceModel> model = MakeTireModel(s.corner);
      const tire::TireOutputSet have = model->outputs();
      const tire::TireOutputSet need = rig.required_outputs();
      if ((have & need) != need) {
        throw common::InputError(
            s.source, 0, "tire.model",
            fmt::format("the {} rig needs {} from the tire model, but '{}' gives only {}",
                        rig.type(), tire::TireOutputNames(need), model->name(),
                        tire::TireOutputNames(have)));
      }
    }
    corners_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      try {
        corners_.emplace_back(s.corner);
      } catch (const std::invalid_argument& e) {
        throw common::InputError(s.source, 0, "wear.patch_model", e.what());
      }
    }
    rig_.SetUp(corners_);
    if (s.corner.temperature_from_trace) {
      temperature_trace_ = s.corner.temperature_trace;
      temperature_channel_ = temperature_trace_->Channel("temperature");
    }
    for (const auto& p : s.phases) {
      if (!p.rest) inputs_.push_back(BuildPhaseInputs(s, p, rig.needs_speed_input()));
    }
    // Progress counts rolling time only: a rest phase costs almost no wall time, so counting
    // its (long) duration would make the progress line's time-left estimate useless.
    for (const auto& in : inputs_) total_time_ += in.duration;
    ts_period_ = 1.0 / s.output.timeseries_rate;
    outcome_.saturated.assign(n, 0);
    outcome_.shortfall.assign(n, 0.0);
    outcome_.lifted.assign(n, 0);
    tally_.assign(n, CornerTally{});
    const double h0 = s.corner.structure.tread_depth;
    const double h_min = s.corner.min_tread_depth;
    if (!(h_min >= 0.0 && h_min < h0)) {
      throw common::InputError(
          s.source, 0, "wear.min_tread_depth_mm",
          fmt::format("must be in [0, {} mm) (below the tread depth), got {} mm", h0 * 1e3,
                      h_min * 1e3));
    }
    h_limit_ = h0 - h_min;
    brush_ = s.corner.tire_model == TireModelKind::kBrush;
  }

  /// The phase running now ("" between phases), for messages.
  const std::string& current_phase() const { return phase_name_; }

  RunResult Run() {
    RunResult r;
    r.scenario_name = s_.name;
    r.rig_type = std::string(rig_.type());
    r.tire_name = s_.corner.tire_name;
    r.tire_model = std::string(corners_[0].model().name());
    r.abrasion_setup.emissions = s_.emissions;
    r.abrasion_setup.new_tread_depth = s_.corner.structure.tread_depth;
    r.abrasion_setup.min_tread_depth = s_.corner.min_tread_depth;
    if (s_.rig.type == RigType::kDrum || s_.rig.type == RigType::kFlatTrack) {
      r.abrasion_setup.rig_load = s_.rig.load;
    }
    r.timeseries_columns = {"time_s"};
    r.timeseries_columns.insert(r.timeseries_columns.end(), rig_.channels().begin(),
                                rig_.channels().end());
    const std::size_t n = corners_.size();
    std::vector<std::vector<PhaseSummary>> phases(n);
    RunPhases(&phases, opt_.record_timeseries ? &r : nullptr, opt_.stop_after_phase);
    const auto& st = s_.corner.structure;
    for (std::size_t i = 0; i < n; ++i) {
      TireResult t;
      t.name = rig_.wheels()[i].name;
      t.phases = phases[i];
      t.total = TotalOf(t.phases);
      r.tires.push_back(std::move(t));
    }
    for (std::size_t k = 0; k < phases[0].size(); ++k) {
      std::vector<const PhaseSummary*> each;
      for (std::size_t i = 0; i < n; ++i) each.push_back(&phases[i][k]);
      r.phases.push_back(Combine(each));
    }
    r.total = TotalOf(r.phases);
    rig_.Finish(corners_, &r);
    if (s_.projection.target_distance > 0 && opt_.stop_after_phase.empty()) {
      in_projection_ = true;
      if (eol_.reached) {
        ProjectionAtEndOfLife(&r);
      } else if (s_.projection.phase.empty()) {
        FastForward(&r);
      } else {
        LinearProjection(&r);
      }
      in_projection_ = false;
    }
    phase_name_.clear();
    r.end_of_life = eol_;
    if (eol_.reached) {
      std::string when = fmt::format("after {:.6g} km", eol_.distance / 1e3);
      if (std::isfinite(eol_.time)) when += fmt::format(" and {:.6g} s", eol_.time);
      warnings_.Add(
          "tread_end_of_life", fmt::format("phase '{}', tire '{}'", eol_.phase, eol_.tire),
          fmt::format("tread worn {:.6g} mm deep, down to the minimum tread depth of {:.6g} mm "
                      "(of {:.6g} mm), {}; the run stopped there",
                      eol_.worn_depth * 1e3, s_.corner.min_tread_depth * 1e3,
                      s_.corner.structure.tread_depth * 1e3, when),
          eol_.worn_depth * 1e3);
    }
    r.warnings = warnings_;
    for (std::size_t i = 0; i < n; ++i) {
      TireResult& t = r.tires[i];
      t.num_strips = st.num_strips;
      t.num_sectors = s_.corner.num_sectors;
      t.strip_width = st.StripWidth();
      t.density = st.tread_density;
      for (int j = 0; j < t.num_strips; ++j) t.strip_y.push_back(st.StripCentre(j));
      t.depth_map = corners_[i].tread().DepthMap();
    }
    return r;
  }

 private:
  void RunPhases(std::vector<std::vector<PhaseSummary>>* phases, RunResult* rec,
                 const std::string& stop) {
    const std::size_t n = corners_.size();
    std::size_t rolling_index = 0;
    std::vector<PhaseAccumulator> acc(n);
    for (const auto& p : s_.phases) {
      for (std::size_t i = 0; i < n; ++i) acc[i].Begin(p, corners_[i]);
      if (eol_.reached) {
        // The tread is at its end: later phases do not roll; kept with zero duration and
        // distance (sim/runner.h EndOfLife).
        if (!p.rest) ++rolling_index;
        for (std::size_t i = 0; i < n; ++i) {
          acc[i].End(corners_[i], 0.0, 0.0, true);
          (*phases)[i].push_back(acc[i].sum);
        }
        if (!stop.empty() && p.name == stop) return;
        continue;
      }
      phase_name_ = p.name;
      const bool tracked = p.name == s_.projection.phase;
      if (tracked) {
        map_before_.clear();
        for (const auto& c : corners_) map_before_.push_back(c.tread().DepthMap());
      }
      double distance = 0.0;
      double duration = p.duration;
      if (p.rest) {
        RestPhase(p);
      } else {
        const PhaseInputs& in = inputs_[rolling_index++];
        const auto [d, t] = RollingPhase(p, in, &acc, rec);
        distance = d;
        duration = t;
      }
      run_distance_ += distance;
      for (std::size_t i = 0; i < n; ++i) {
        acc[i].End(corners_[i], duration, distance, p.rest);
        (*phases)[i].push_back(acc[i].sum);
      }
      if (tracked) {
        map_after_.clear();
        for (const auto& c : corners_) map_after_.push_back(c.tread().DepthMap());
        tracked_distance_ = distance;
      }
      if (!stop.empty() && p.name == stop) return;
    }
    if (!stop.empty()) {
      throw common::InputError(s_.source, 0, "phase", "no phase named '" + stop + "'");
    }
  }

  void RestPhase(const PhaseConfig& p) {
    const double dt_max = s_.simulation.rest_time_step;
    const std::int64_t n = StepCount(s_, p, p.duration, dt_max, "simulation.rest_time_step_s");
    const double dt = p.duration / static_cast<double>(n);
    // With a measured temperature trace there is no thermal model to cool.
    if (!temperature_trace_) {
      for (auto& c : corners_) {
        for (std::int64_t i = 0; i < n; ++i) c.Rest(dt, kNaN);
      }
    }
    time_ += p.duration;
    Progress(-1, p.name);
  }

  double MeasuredTemperature(double t) const {
    if (!temperature_trace_) return kNaN;
    return temperature_trace_->Sample(temperature_channel_, t);
  }

  /// One rolling phase: the rig's three stages per step, whatever the rig. Returns the distance
  /// [m] and the duration [s] rolled (shorter than the phase where the tread reached its end).
  std::pair<double, double> RollingPhase(const PhaseConfig& p, const PhaseInputs& in,
                                         std::vector<PhaseAccumulator>* acc, RunResult* rec) {
    const double dt_max = s_.simulation.time_step;
    const std::int64_t steps = StepCount(s_, p, in.duration, dt_max, "simulation.time_step_s");
    const double dt = in.duration / static_cast<double>(steps);
    const std::size_t n = corners_.size();
    StepContext c;
    c.phase = &p;
    c.inputs = &in;
    c.dt = dt;
    c.steps = steps;
    rig_.BeginPhase(c, corners_);
    for (auto& t : tally_) t = CornerTally{};
    for (auto& corner : corners_) corner.ResetClampCounts();
    double distance = 0.0, next_record = 0.0, rolled = in.duration;
    std::vector<double> row;
    for (std::int64_t k = 0; k < steps; ++k) {
      c.index = k;
      c.t0 = static_cast<double>(k) * dt;
      c.t1 = static_cast<double>(k + 1) * dt;
      c.tm = 0.5 * (c.t0 + c.t1);
      c.measured_temperature = MeasuredTemperature(c.tm);
      if (std::isfinite(c.measured_temperature)) {
        for (auto& corner : corners_) corner.ImposeTemperature(c.measured_temperature);
      }
      outcome_.distance = 0.0;
      std::fill(outcome_.saturated.begin(), outcome_.saturated.end(), 0);
      std::fill(outcome_.lifted.begin(), outcome_.lifted.end(), 0);
      rig_.Kinematics(c, corners_);
      rig_.TireForces(c, corners_, &outcome_);
      rig_.Integrate(c, corners_, &outcome_);
      bool worn_out = false;
      for (std::size_t i = 0; i < n; ++i) {
        const WheelCorner& corner = corners_[i];
        CornerTally& t = tally_[i];
        if (outcome_.saturated[i]) {
          ++(*acc)[i].sum.saturated_steps;
          ++t.saturated;
          t.shortfall = std::max(t.shortfall, outcome_.shortfall[i]);
          t.saturated_time += dt;
          t.shortfall_integral += outcome_.shortfall[i] * dt;
        }
        if (outcome_.lifted[i]) ++t.lifted;
        // The hardness table is read at T_s (hardness, wear) and, by the brush patch's
        // block shear modulus, at T_b (tire/brush_tire.cc); beyond its ends H(T) is
        // extrapolated (or held), counted here as hardness_extrapolated (table_held_at_end).
        const common::Table1D& table = corner.rubber().hardness_table();
        const double out_s = table.OutsideBy(corner.temperatures().surface);
        if (out_s != 0.0) {
          ++t.held;
          if (std::abs(out_s) > std::abs(t.excursion)) {
            t.excursion = out_s;
            t.excursion_temperature = corner.temperatures().surface;
          }
        }
        if (brush_) {
          const double out_b = table.OutsideBy(corner.temperatures().bulk);
          if (out_b != 0.0) {
            ++t.held_bulk;
            if (std::abs(out_b) > std::abs(t.excursion_bulk)) {
              t.excursion_bulk = out_b;
              t.excursion_bulk_temperature = corner.temperatures().bulk;
            }
          }
        }
        const double deflection = corner.load() / corner.vertical_stiffness();
        // Held at R0 / 2 only where no footprint gives the geometry (UniTire's radius, the
        // whole-patch wear law, the corner's patch length); the brush footprint refuses a
        // deflection beyond its combined radius instead.
        if (deflection > 0.5 * s_.corner.structure.unloaded_radius && !outcome_.lifted[i] &&
            (corner.footprint() == nullptr || !corner.element_wear())) {
          ++t.deflection;
          t.deflection_worst = std::max(t.deflection_worst, deflection);
        }
        (*acc)[i].Sample(corner, dt);
        if (corner.tread().MaxDepth() >= h_limit_ && !worn_out && !eol_.reached) {
          worn_out = true;
          eol_.reached = true;
          eol_.tire = rig_.wheels()[i].name;
          eol_.phase = in_projection_ ? "projection" : p.name;
          eol_.worn_depth = corner.tread().MaxDepth();
          eol_.time = in_projection_ ? kNaN : time_ + c.t1;
        }
      }
      distance += outcome_.distance;
      if (worn_out) eol_.distance = run_distance_ + distance;
      if (rec != nullptr && c.t0 + 1e-9 >= next_record) {
        row.clear();
        row.push_back(time_ + c.t0);
        rig_.Record(c, corners_, &row);
        rec->timeseries.insert(rec->timeseries.end(), row.begin(), row.end());
        rec->timeseries_phase.push_back(p.name);
        next_record += ts_period_;
      }
      if ((k & 1023) == 0) Progress(done_time_ + c.t1, p.name);
      if (worn_out) {
        rolled = c.t1;
        break;
      }
    }
    FlushWarnings(p.name);
    time_ += rolled;
    done_time_ += in.duration;
    return {distance, rolled};
  }

  /// The phase's per-corner tallies as warnings, once per phase (docs/warnings.md).
  void FlushWarnings(const std::string& phase) {
    const char* cycle = in_projection_ ? " (projection cycle)" : "";
    const auto& st = s_.corner.structure;
    for (std::size_t i = 0; i < corners_.size(); ++i) {
      const CornerTally& t = tally_[i];
      const WheelCorner& corner = corners_[i];
      const std::string where =
          fmt::format("phase '{}'{}, tire '{}'", phase, cycle, rig_.wheels()[i].name);
      if (t.saturated > 0) {
        // The wheel went dynamic (docs/wheel_dynamics.md): time [s] and mean shortfall [N].
        const double mean = t.shortfall_integral / t.saturated_time;
        warnings_.Add("slip_saturated", where,
                      fmt::format("the demanded longitudinal force or wheel torque exceeded the "
                                  "grip for {:.4g} s (mean shortfall {:.4g} N, largest {:.4g} N): "
                                  "the wheel spun up or locked (wheel dynamics)",
                                  t.saturated_time, mean, t.shortfall),
                      t.shortfall, t.saturated, t.saturated_time, mean);
      }
      if (t.lifted > 0) {
        warnings_.Add("wheel_lift", where,
                      fmt::format("wheel load at or below {} N: the wheel was off the ground "
                                  "(no contact, no wear)",
                                  kMinLoad),
                      kNaN, t.lifted);
      }
      const tire::Rubber& rubber = corner.rubber();
      const common::Table1D& table = rubber.hardness_table();
      const double lo = common::KelvinToCelsius(table.x().front());
      const double hi = common::KelvinToCelsius(table.x().back());
      if (rubber.extrapolation() == tire::HardnessExtrapolation::kLinear) {
        // Beyond the table H(T) follows the end segment's line (tire/rubber.h): the warning
        // says which end (the sign of `worst` too), the slope and the hardness reached.
        const auto message = [&](const char* node, const char* use, double worst, double temp) {
          const bool above = worst > 0.0;
          const double h = rubber.Hardness(temp);
          const bool bounded = rubber.AtExtrapolationBound(temp);
          return fmt::format(
              "{} {} the hardness table's {} ({:.6g} C): {} H extrapolated linearly with the end "
              "segment's slope {:.4g} Shore A/K, reaching {:.4g} Shore A at the furthest "
              "excursion{}",
              node, above ? "above" : "below", above ? "top" : "bottom", above ? hi : lo, use,
              above ? rubber.slope_above() : rubber.slope_below(), h,
              bounded ? fmt::format(" (held at the bound [{:.3g}, {:.3g}] Shore A)",
                                    tire::kMinExtrapolatedShoreA, tire::kMaxExtrapolatedShoreA)
                      : std::string());
        };
        if (t.held > 0) {
          warnings_.Add("hardness_extrapolated", where + ", table 'hardness' at T_s",
                        message("tread surface temperature", "the hardness (wear, friction) used",
                                t.excursion, t.excursion_temperature),
                        t.excursion, t.held);
        }
        if (t.held_bulk > 0) {
          warnings_.Add("hardness_extrapolated", where + ", table 'hardness' at T_b",
                        message("tread bulk temperature", "the block shear modulus used",
                                t.excursion_bulk, t.excursion_bulk_temperature),
                        t.excursion_bulk, t.held_bulk);
        }
      } else if (t.held > 0) {
        warnings_.Add("table_held_at_end", where + ", table 'hardness' at T_s",
                      fmt::format("tread surface temperature outside the hardness table's range "
                                  "[{:.6g}, {:.6g}] C; the hardness (wear, friction) was held at "
                                  "the end value",
                                  lo, hi),
                      t.excursion, t.held);
      }
      if (t.held_bulk > 0 && rubber.extrapolation() == tire::HardnessExtrapolation::kHold) {
        warnings_.Add("table_held_at_end", where + ", table 'hardness' at T_b",
                      fmt::format("tread bulk temperature outside the hardness table's range "
                                  "[{:.6g}, {:.6g}] C; the block shear modulus was taken at the "
                                  "end value",
                                  lo, hi),
                      t.excursion_bulk, t.held_bulk);
      }
      if (t.deflection > 0) {
        warnings_.Add("clamped", where + ", loaded_radius",
                      fmt::format("tire deflection F_z / k_z beyond half the unloaded radius "
                                  "({:.6g} mm); the loaded radius was held at R0 / 2",
                                  0.5 * st.unloaded_radius * 1e3),
                      t.deflection_worst * 1e3, t.deflection);
      }
      if (corner.worn_stiffness_held() > 0) {
        warnings_.Add("clamped", where + ", worn_vertical_stiffness",
                      "the worn tread's share of the vertical compliance w/(E_t A) exceeded what "
                      "the new tire's k_z holds at this contact area (a small load); the worn "
                      "compliance was held at half the new tire's (k_z at most doubled)",
                      std::numeric_limits<double>::quiet_NaN(), corner.worn_stiffness_held());
      }
      if (corner.rrc_clamped() > 0) {
        warnings_.Add("clamped", where + ", rolling_resistance_coefficient",
                      "the rolling-resistance polynomial rrc_0 + rrc_1 V + rrc_2 V^2 was negative "
                      "and was clamped at 0",
                      corner.rrc_clamp_worst(), corner.rrc_clamped());
      }
    }
  }

  void Progress(double done, const std::string& phase) const {
    if (opt_.progress && total_time_ > 0) {
      opt_.progress(std::min(1.0, (done < 0 ? done_time_ : done) / total_time_),
                    in_projection_ ? "projection (" + phase + ")" : "phase '" + phase + "'");
    }
  }

  /// Linear projection of one phase's wear to the target distance (Schuette and Sextro
  /// section 5: the constant-speed phase projected to 40,000 km).
  void LinearProjection(RunResult* r) {
    const auto& st = s_.corner.structure;
    const double sector_area =
        st.StripWidth() * st.unloaded_radius * 2.0 * 3.14159265358979323846 / s_.corner.num_sectors;
    if (!(tracked_distance_ > 0)) {
      throw common::InputError(
          s_.source, 0, "projection.phase",
          "the projected phase '" + s_.projection.phase + "' rolls no distance");
    }
    const double factor = s_.projection.target_distance / tracked_distance_;
    ProjectionResult sum;
    sum.enabled = sum.linear = true;
    sum.target_distance = sum.distance = s_.projection.target_distance;
    for (std::size_t i = 0; i < corners_.size(); ++i) {
      ProjectionResult pr;
      pr.enabled = pr.linear = true;
      pr.target_distance = pr.distance = s_.projection.target_distance;
      pr.strip_mass.assign(st.num_strips, 0.0);
      const int ns = s_.corner.num_sectors;
      // Over a long distance the wheel turns at random against the road, so the depth is the
      // strip's mean over its sectors (one phase's sector pattern does not repeat).
      for (int j = 0; j < st.num_strips; ++j) {
        for (int k = 0; k < ns; ++k) {
          const std::size_t e = static_cast<std::size_t>(j) * ns + k;
          pr.strip_mass[j] +=
              (map_after_[i][e] - map_before_[i][e]) * factor * sector_area * st.tread_density;
        }
        pr.mass_loss += pr.strip_mass[j];
        pr.max_depth =
            std::max(pr.max_depth, pr.strip_mass[j] / (st.tread_density * sector_area * ns));
      }
      pr.limited_by_tread = pr.max_depth > h_limit_;
      r->tires[i].projection = pr;
    }
    // The wear scales linearly with distance: the first tire to reach the limit ends the
    // projection at target x h_limit / max_depth, and every tire is cut to that distance.
    double scale = 1.0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < corners_.size(); ++i) {
      const ProjectionResult& pr = r->tires[i].projection;
      if (pr.limited_by_tread && h_limit_ / pr.max_depth < scale) {
        scale = h_limit_ / pr.max_depth;
        worst = i;
      }
    }
    for (std::size_t i = 0; i < corners_.size(); ++i) {
      ProjectionResult& pr = r->tires[i].projection;
      if (scale < 1.0) {
        pr.distance *= scale;
        pr.mass_loss *= scale;
        pr.max_depth *= scale;
        for (double& m : pr.strip_mass) m *= scale;
        pr.limited_by_tread = true;
      }
      sum.mass_loss += pr.mass_loss;
      sum.max_depth = std::max(sum.max_depth, pr.max_depth);
      sum.limited_by_tread = sum.limited_by_tread || pr.limited_by_tread;
    }
    sum.distance *= scale;
    r->projection = sum;
    if (scale < 1.0) {
      eol_.reached = true;
      eol_.tire = rig_.wheels()[worst].name;
      eol_.phase = "projection";
      eol_.distance = sum.distance;
      eol_.time = kNaN;
      eol_.worn_depth = r->tires[worst].projection.max_depth;
    }
  }

  /// Fast-forward: repeat the whole phase list as a representative cycle, scaling its wear
  /// with a factor that keeps each update below projection.max_update_depth
  /// (docs/model_reference.md, wear laws and tread state), until the target distance or the
  /// tread-depth limit.
  void FastForward(RunResult* r) {
    ProjectionResult& pr = r->projection;
    pr.enabled = true;
    pr.target_distance = s_.projection.target_distance;
    const double h_limit = s_.corner.structure.tread_depth - s_.corner.min_tread_depth;
    const std::size_t n = corners_.size();
    std::vector<std::vector<double>> before(n), after(n);
    for (std::size_t i = 0; i < n; ++i) {
      after[i] = corners_[i].tread().DepthMap();
      before[i].assign(after[i].size(), 0.0);
    }
    double cycle_distance = 0.0;  // every rolling phase wears, reported or not
    for (const auto& p : r->phases) cycle_distance += p.distance;
    if (cycle_distance <= 0) {
      throw common::InputError(s_.source, 0, "projection.target_distance_km",
                               "a projection needs phases that roll a distance");
    }
    auto max_depth = [&] {
      double m = 0.0;
      for (const auto& c : corners_) m = std::max(m, c.tread().MaxDepth());
      return m;
    };
    double distance = cycle_distance;
    constexpr int kMaxUpdates = 100000;
    while (distance < pr.target_distance - 1e-6 && pr.updates < kMaxUpdates) {
      std::vector<std::vector<double>> inc(n);
      double max_inc = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        inc[i].resize(after[i].size());
        for (std::size_t e = 0; e < inc[i].size(); ++e) {
          inc[i][e] = after[i][e] - before[i][e];
          max_inc = std::max(max_inc, inc[i][e]);
        }
      }
      if (max_inc <= 0) {  // no wear: the distance is reached without a depth change
        distance = pr.target_distance;
        break;
      }
      auto apply = [&](double factor) {
        for (std::size_t i = 0; i < n; ++i) {
          corners_[i].ApplyScaledWear(inc[i], factor, factor * cycle_distance);
        }
        distance += factor * cycle_distance;
        ++pr.updates;
      };
      const double room = h_limit - max_depth();
      const double remaining = (pr.target_distance - distance) / cycle_distance;  // cycles
      if (room <= max_inc || remaining <= 1.0) {
        // Last piece: scale the cycle's wear to the target or to the tread limit.
        const double factor = std::max(0.0, std::min(remaining, room / max_inc));
        pr.limited_by_tread = room / max_inc < remaining;
        if (factor > 0) apply(factor);
        break;
      }
      // Scale, leaving room for one more simulated cycle on the worn tread.
      const double factor = std::min(
          {remaining - 1.0, s_.projection.max_update_depth / max_inc, (room - max_inc) / max_inc});
      if (factor > 0) apply(factor);
      for (std::size_t i = 0; i < n; ++i) before[i] = corners_[i].tread().DepthMap();
      std::vector<std::vector<PhaseSummary>> scratch(n);
      run_distance_ = distance;
      RunPhases(&scratch, nullptr, "");
      cycle_distance = 0.0;
      for (const auto& p : scratch[0]) cycle_distance += p.distance;
      distance += cycle_distance;
      if (eol_.reached) {  // worn out within the re-simulated cycle: stop there
        pr.limited_by_tread = true;
        break;
      }
      for (std::size_t i = 0; i < n; ++i) after[i] = corners_[i].tread().DepthMap();
    }
    if (max_depth() >= h_limit) pr.limited_by_tread = true;
    pr.distance = distance;
    if (pr.limited_by_tread && !eol_.reached) {
      // A scaled update reached the limit: the end of life is at the projection's distance.
      std::size_t worst = 0;
      for (std::size_t i = 1; i < n; ++i) {
        if (corners_[i].tread().MaxDepth() > corners_[worst].tread().MaxDepth()) worst = i;
      }
      eol_.reached = true;
      eol_.tire = rig_.wheels()[worst].name;
      eol_.phase = "projection";
      eol_.distance = distance;
      eol_.time = kNaN;
      eol_.worn_depth = corners_[worst].tread().MaxDepth();
    }
    pr.mass_loss = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      ProjectionResult& tp = r->tires[i].projection;
      tp.enabled = true;
      tp.target_distance = pr.target_distance;
      tp.distance = distance;
      tp.updates = pr.updates;
      tp.mass_loss = corners_[i].tread().mass_lost();
      tp.max_depth = corners_[i].tread().MaxDepth();
      tp.limited_by_tread = tp.max_depth >= h_limit || pr.limited_by_tread;
      pr.mass_loss += tp.mass_loss;
    }
    pr.max_depth = max_depth();
  }

  /// End of life reached in the phases: the projection stops where the run stopped.
  void ProjectionAtEndOfLife(RunResult* r) {
    ProjectionResult& pr = r->projection;
    pr = ProjectionResult{};
    pr.enabled = true;
    pr.linear = !s_.projection.phase.empty();
    pr.target_distance = s_.projection.target_distance;
    pr.distance = eol_.distance;
    pr.limited_by_tread = true;
    for (std::size_t i = 0; i < corners_.size(); ++i) {
      ProjectionResult& tp = r->tires[i].projection;
      tp = pr;
      tp.mass_loss = corners_[i].tread().mass_lost();
      tp.max_depth = corners_[i].tread().MaxDepth();
      if (pr.linear) {
        const auto& st = s_.corner.structure;
        const std::vector<double> mean = corners_[i].tread().StripMeanDepth();
        tp.strip_mass.resize(mean.size());
        for (std::size_t j = 0; j < mean.size(); ++j) {
          tp.strip_mass[j] = mean[j] * st.StripWidth() * st.unloaded_radius * 2.0 *
                             3.14159265358979323846 * st.tread_density;
        }
      }
      pr.mass_loss += tp.mass_loss;
      pr.max_depth = std::max(pr.max_depth, tp.max_depth);
    }
  }

  const Scenario& s_;
  Rig& rig_;
  const RunOptions& opt_;
  std::vector<WheelCorner> corners_;
  std::vector<PhaseInputs> inputs_;
  std::optional<common::Trace> temperature_trace_;
  int temperature_channel_ = -1;
  double total_time_ = 0.0;  ///< rolling time of all phases [s] (progress)
  double done_time_ = 0.0;   ///< rolling time done [s]
  double time_ = 0.0;
  double ts_period_ = 1.0;
  StepOutcome outcome_;
  std::vector<CornerTally> tally_;  // per corner, this phase
  common::WarningList warnings_;
  EndOfLife eol_;
  double h_limit_ = 0.0;        // tread depth - minimum tread depth [m]
  double run_distance_ = 0.0;   // distance of the phases rolled so far (and projection) [m]
  bool in_projection_ = false;  // re-simulating cycles of the fast-forward
  bool brush_ = false;          // the brush patch reads the hardness table at T_b too
  std::string phase_name_;
  // Linear projection bookkeeping.
  std::vector<std::vector<double>> map_before_, map_after_;
  double tracked_distance_ = 0.0;
};

}  // namespace

RunResult Simulate(const Scenario& scenario, Rig& rig, const RunOptions& options) {
  Loop loop(scenario, rig, options);
  try {
    return loop.Run();
  } catch (const common::InputError&) {
    throw;  // names its file and key already
  } catch (const std::invalid_argument& e) {
    // A model refused a value met during the run: name the scenario and the phase that led
    // to it (issue 8 item 5).
    const std::string& phase = loop.current_phase();
    throw common::InputError(scenario.source, 0, phase.empty() ? "" : "phase '" + phase + "'",
                             std::string("during the run: ") + e.what());
  }
}

namespace {

/// Bound on the repeats of the projected phase in a projection run (as profile.NAME.repeat).
constexpr double kMaxProjectionRepeats = 1e6;

/// The scenario of one dedicated projection run (ProjectionConfig::Dedicated): the phases up
/// to the projected one (the later ones dropped), a lead-in copy of it, its profile repeated
/// `repeats` times under a name of its own, the road seed `seed`, the road `extra_length` longer,
/// no nested projection runs and no files of its own.
Scenario ProjectionRunScenario(const Scenario& s, int seed, int repeats, double extra_length) {
  Scenario v = s;
  v.projection.num_seeds = 0;
  v.projection.phase_length = 0.0;
  v.rig.road.seed = seed;
  if (extra_length > 0) {
    // A whole number of steps (road.length stays an integer multiple of road.step), that
    // number rounded up to one with prime factors 2, 3, 5 only, so that the long road's FFT
    // (road/iso8608.h) is fast.
    const double step = v.rig.road.step;
    const auto n = static_cast<std::int64_t>(std::ceil((v.rig.road.length + extra_length) / step));
    v.rig.road.length = static_cast<double>(road::Iso8608SmoothCount(n)) * step;
  }
  std::vector<PhaseConfig> phases;
  for (const PhaseConfig& p : s.phases) {
    if (p.name == s.projection.phase && !p.rest) {
      // Lead-in: the projected phase once, unreported, so that the transient where the
      // previous phase hands over (the rear axle's acceleration ending in the constant phase:
      // 7.6 times the mean wear rate in the first 10 s on one seed, docs/projection.md) is not
      // projected: the projection is of the phase's steady state.
      PhaseConfig lead = p;
      lead.name = p.name + "__lead_in";
      lead.report = false;
      phases.push_back(std::move(lead));
    }
    phases.push_back(p);
    if (p.name != s.projection.phase) continue;
    PhaseConfig& q = phases.back();
    if (repeats > 1) {
      if (q.profile.empty() || q.duration > 0) {
        throw common::InputError(s.source, 0, "projection.phase_length_km",
                                 "lengthening the projected phase '" + q.name +
                                     "' needs a phase driven by a [profile] without duration_s");
      }
      for (const ProfileConfig& pc : s.profiles) {
        if (pc.name != q.profile) continue;
        ProfileConfig copy = pc;
        if (static_cast<double>(pc.repeat) * repeats > kMaxProjectionRepeats) {
          throw common::InputError(s.source, 0, "projection.phase_length_km",
                                   "the projected phase's profile repeated " +
                                       std::to_string(pc.repeat) + " times already: expected " +
                                       "a shorter phase_length_km");
        }
        copy.name = pc.name + "__projection";
        copy.repeat = pc.repeat * repeats;
        q.profile = copy.name;
        v.profiles.push_back(std::move(copy));
        break;
      }
    }
    break;
  }
  v.phases = std::move(phases);
  return v;
}

/// Mean of the dedicated projection runs' linear projections (per tire and summed), with the
/// spread over the seeds.
void MeanOfProjectionRuns(const std::vector<int>& seeds, const std::vector<RunResult>& runs,
                          double phase_distance, RunResult* r) {
  const double n = static_cast<double>(runs.size());
  const auto mean_of = [&](auto get) {
    ProjectionResult m = get(runs[0]);
    m.mass_loss = m.max_depth = m.distance = 0.0;
    m.updates = 0;
    m.limited_by_tread = false;
    for (double& x : m.strip_mass) x = 0.0;
    for (const RunResult& run : runs) {
      const ProjectionResult& p = get(run);
      m.mass_loss += p.mass_loss / n;
      m.max_depth += p.max_depth / n;
      m.distance += p.distance / n;
      m.limited_by_tread = m.limited_by_tread || p.limited_by_tread;
      for (std::size_t j = 0; j < m.strip_mass.size() && j < p.strip_mass.size(); ++j) {
        m.strip_mass[j] += p.strip_mass[j] / n;
      }
      m.seed_mass.push_back(p.mass_loss);
    }
    double ss = 0.0;
    for (double x : m.seed_mass) ss += (x - m.mass_loss) * (x - m.mass_loss);
    m.mass_sd = runs.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
    m.seeds = seeds;
    m.phase_distance = phase_distance;
    return m;
  };
  r->projection =
      mean_of([](const RunResult& run) -> const ProjectionResult& { return run.projection; });
  for (std::size_t i = 0; i < r->tires.size(); ++i) {
    r->tires[i].projection = mean_of(
        [i](const RunResult& run) -> const ProjectionResult& { return run.tires[i].projection; });
  }
}

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  RunResult r;
  {
    const std::unique_ptr<Rig> rig = MakeRig(scenario);
    r = Simulate(scenario, *rig, options);
  }
  if (!scenario.projection.Dedicated() || !options.stop_after_phase.empty() ||
      scenario.projection.target_distance <= 0 || r.end_of_life.reached) {
    return r;
  }
  // The projected phase's distance in the scenario's own run sets the repeats of its profile.
  double phase_distance = 0.0;
  for (const PhaseSummary& p : r.phases) {
    if (p.name == scenario.projection.phase) phase_distance = p.distance;
  }
  if (!(phase_distance > 0)) {
    throw common::InputError(
        scenario.source, 0, "projection.phase",
        "the projected phase '" + scenario.projection.phase + "' rolls no distance");
  }
  // Repeats of the projected phase's profile, bounded like profile.NAME.repeat (1e6) before
  // the cast; the run budget ([simulation] max_steps, max_memory_mb) then bounds the runs.
  const double wanted = std::ceil(scenario.projection.phase_length / phase_distance - 1e-9);
  if (!(wanted <= kMaxProjectionRepeats)) {
    throw common::InputError(
        scenario.source, 0, "projection.phase_length_km",
        fmt::format("expected at most {:g} times the projected phase's {:.6g} km, got {:.6g} km",
                    kMaxProjectionRepeats, phase_distance / 1e3,
                    scenario.projection.phase_length / 1e3));
  }
  const int repeats = std::max(1, static_cast<int>(wanted));
  const double extra_length =
      scenario.rig.road.type == RoadType::kIso8608 ? phase_distance * (repeats + 1) : 0.0;
  // The projection runs' road holds (road.length + extra) / road.step samples per track,
  // bounded by the ISO 8608 generator's 5e7 (road/iso8608.cc).
  if (extra_length > 0 &&
      (scenario.rig.road.length + extra_length) / scenario.rig.road.step > 5e7) {
    throw common::InputError(
        scenario.source, 0, "projection.phase_length_km",
        fmt::format("the projection runs' road of {:.6g} km at road.step_mm = {:g} would need "
                    "more than 5e7 samples: expected a shorter phase_length_km",
                    (scenario.rig.road.length + extra_length) / 1e3, scenario.rig.road.step * 1e3));
  }
  const int num_seeds = std::max(1, scenario.projection.num_seeds);
  std::vector<int> seeds;
  std::vector<RunResult> runs;
  RunOptions quiet;
  quiet.record_timeseries = false;
  for (int k = 0; k < num_seeds; ++k) {
    const int seed = scenario.rig.road.seed + k;
    const Scenario v = ProjectionRunScenario(scenario, seed, repeats, extra_length);
    if (options.progress) {
      quiet.progress = [&options, k, num_seeds](double f, const std::string& where) {
        options.progress((k + f) / num_seeds, "projection run " + std::to_string(k + 1) + "/" +
                                                  std::to_string(num_seeds) + ", " + where);
      };
    }
    const std::unique_ptr<Rig> rig = MakeRig(v);
    runs.push_back(Simulate(v, *rig, quiet));
    seeds.push_back(seed);
    r.warnings.Merge(runs.back().warnings);
  }
  double run_phase_distance = 0.0;
  for (const PhaseSummary& p : runs[0].phases) {
    if (p.name == scenario.projection.phase) run_phase_distance = p.distance;
  }
  MeanOfProjectionRuns(seeds, runs, run_phase_distance, &r);
  return r;
}

}  // namespace tirewear::sim
