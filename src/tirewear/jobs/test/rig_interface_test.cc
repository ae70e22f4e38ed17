// The simulation core's seams (sim/rig.h, tire/tire_force_model.h, sim/figures.h):
//   - a toy rig defined here runs through the unchanged simulation loop, checked against
//     closed forms (distance = V T; friction energy = the integral of the slip power, the brush
//     identity of Pacejka, "Tire and Vehicle Dynamics", 3rd ed., ch. 3; one record per
//     1/rate s) and the stage order every rig follows;
//   - a rig refuses a tire model that lacks an output it needs;
//   - the n-axle vehicle runs from vehicle files of 2 and 4 axles with wheel loads summing to
//     the weight (vertical equilibrium) at every recorded step;
//   - per-wheel figures in sweeps of the crane and of the rear axle.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tirewear/common/errors.h"
#include "tirewear/common/units.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/sweep_file.h"
#include "tirewear/io/vehicle_file.h"
#include "tirewear/jobs/sweep.h"
#include "tirewear/sim/figures.h"
#include "tirewear/sim/rig.h"
#include "tirewear/sim/runner.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace tirewear::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kSpeed = 15.0;      // V [m/s]
constexpr double kLoad = 3000.0;     // F_z [N]
constexpr double kSlipRatio = 0.02;  // kappa [-], the default of the toy rig
constexpr double kDuration = 30.0;   // [s]

/// One wheel on a flat road at constant speed, load and slip ratio: no slip solve, no
/// suspension. It integrates the slip power -(F_x V_sx + F_y V_sy) itself, as the oracle.
class ToyRig final : public Rig {
 public:
  explicit ToyRig(double slip_ratio = kSlipRatio) : slip_ratio_(slip_ratio) {
    wheels_ = {WheelDecl{"toy_wheel", 0.0, 0.0}};
    channels_ = {"fx_n", "slip_power_w"};
  }
  std::string_view type() const override { return "toy"; }
  tire::TireOutputSet required_outputs() const override { return tire::kOutputFx; }
  bool needs_speed_input() const override { return false; }
  void Kinematics(const StepContext&, std::span<WheelCorner>) override { order += "K"; }
  void TireForces(const StepContext&, std::span<WheelCorner> corners, StepOutcome*) override {
    order += "T";
    corners[0].Prepare(kLoad, 0.0, 0.0);
    tire::TireSlip slip;
    slip.speed = kSpeed;
    slip.slip_ratio = slip_ratio_;
    const tire::TireForces& f = corners[0].Evaluate(slip);
    slip_power = -(f.fx * f.slip_velocity_x + f.fy * f.slip_velocity_y);
  }
  void Integrate(const StepContext& c, std::span<WheelCorner> corners,
                 StepOutcome* outcome) override {
    order += "I";
    corners[0].Advance(c.dt, kSpeed, corners[0].WheelSpeed(kSpeed, slip_ratio_),
                       c.measured_temperature);
    slip_energy += slip_power * c.dt;
    outcome->distance += kSpeed * c.dt;
  }
  void Record(const StepContext&, std::span<const WheelCorner> corners,
              std::vector<double>* row) const override {
    row->insert(row->end(), {corners[0].forces().fx, slip_power});
  }
  double slip_ratio_;
  std::string order;
  double slip_power = 0.0;
  double slip_energy = 0.0;  // [J]
};

Scenario DrumScenario() {
  return io::ReadScenarioFile(TIREWEAR_SOURCE_DIR "/scenarios/r25b_drum.toml");
}

TEST(RigInterface, ToyRigRunsThroughTheLoopUnchanged) {
  Scenario s = DrumScenario();  // its tire, thermal and wear model
  s.phases.resize(1);
  s.phases[0] = PhaseConfig{};
  s.phases[0].name = "toy";
  s.phases[0].duration = kDuration;
  s.phases[0].speed = kSpeed;
  s.projection = ProjectionConfig{};
  ToyRig rig;
  const RunResult r = Simulate(s, rig);
  const int steps = static_cast<int>(std::ceil(kDuration / s.simulation.time_step - 1e-9));
  std::string expected_order;
  for (int k = 0; k < steps; ++k) expected_order += "KTI";
  EXPECT_EQ(rig.order, expected_order);
  ASSERT_EQ(r.tires.size(), 1u);
  EXPECT_EQ(r.tires[0].name, "toy_wheel");
  EXPECT_EQ(r.rig_type, "toy");
  EXPECT_NEAR(r.total.distance, kSpeed * kDuration, 1e-9 * kSpeed * kDuration);
  EXPECT_NEAR(r.total.friction_energy, rig.slip_energy, 1e-9 * rig.slip_energy);
  EXPECT_GT(r.total.mass_loss, 0.0);
  // One row per simulated second (timeseries_rate_hz = 1 in the drum scenario).
  EXPECT_EQ(r.timeseries_columns, (std::vector<std::string>{"time_s", "fx_n", "slip_power_w"}));
  EXPECT_EQ(r.timeseries_phase.size(),
            static_cast<std::size_t>(std::lround(kDuration * s.output.timeseries_rate)));
  // The figures name the wheel and the sum alike.
  const auto figures = Figures(r);
  bool wheel = false, sum = false;
  for (const auto& [name, value] : figures) {
    if (name == "toy_wheel.total.mass_loss_g") wheel = value == r.tires[0].total.mass_loss * 1e3;
    if (name == "total.mass_loss_g") sum = value == r.total.mass_loss * 1e3;
  }
  EXPECT_TRUE(wheel);
  EXPECT_TRUE(sum);
}

// The identity holds at every slip ratio, and the friction work grows with the slip (brush
// theory: slip power F_x V_sx rises monotonically with kappa below saturation).
TEST(RigInterface, ToyRigFrictionWorkIsTheSlipWorkAtEverySlipRatio) {
  Scenario s = DrumScenario();
  s.phases.resize(1);
  s.phases[0] = PhaseConfig{};
  s.phases[0].name = "toy";
  s.phases[0].duration = 10.0;
  s.phases[0].speed = kSpeed;
  s.projection = ProjectionConfig{};
  double previous = 0.0;
  for (double kappa : {0.005, 0.02, 0.05, 0.1}) {
    ToyRig rig(kappa);
    const RunResult r = Simulate(s, rig);
    EXPECT_NEAR(r.total.friction_energy, rig.slip_energy, 1e-9 * rig.slip_energy) << kappa;
    EXPECT_GT(r.total.friction_energy, previous) << kappa;
    previous = r.total.friction_energy;
  }
}

TEST(RigInterface, RigRefusesATireModelWithoutTheOutputItNeeds) {
  Scenario s = DrumScenario();
  s.corner.tire_model = TireModelKind::kUniTire;
  try {
    RunScenario(s);
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("r25b_drum.toml: key 'tire.model': the drum rig needs F_x "
                                    "from the tire model, but 'unitire' gives only F_y"));
  }
}

Scenario VehicleScenario(const std::string& vehicle_file) {
  Scenario s = io::ReadScenarioFile(TIREWEAR_SOURCE_DIR "/scenarios/crane_6axle.toml");
  const vehicle::VehicleSpec v =
      io::ReadVehicleFile(TIREWEAR_SOURCE_DIR "/scenarios/vehicles/" + vehicle_file);
  s.rig.multi_axle.vehicle = v.params;
  s.rig.multi_axle.file = v.source;
  s.rig.multi_axle.compare_linear = false;
  s.phases.resize(1);
  s.phases[0].duration = 60.0;
  s.output.timeseries_rate = 10.0;
  return s;
}

TEST(RigInterface, VehiclesOfTwoAndFourAxlesRunWithLoadsSummingToTheWeight) {
  for (const char* file : {"two_axle_truck.toml", "four_axle_truck.toml"}) {
    const Scenario s = VehicleScenario(file);
    const std::size_t n = s.rig.multi_axle.vehicle.axles.size();
    const RunResult r = RunScenario(s);
    ASSERT_EQ(r.tires.size(), 2 * n) << file;
    EXPECT_EQ(r.tires.back().name, "axle" + std::to_string(n) + "_right");
    const double weight = s.rig.multi_axle.vehicle.mass * common::kGravity;  // standard gravity
    const std::size_t nc = r.timeseries_columns.size();
    ASSERT_GT(r.timeseries_phase.size(), 100u);
    for (std::size_t row = 0; row < r.timeseries_phase.size(); ++row) {
      double sum = 0.0;
      for (std::size_t c = 0; c < nc; ++c) {
        if (r.timeseries_columns[c].ends_with("_fz_n")) sum += r.timeseries[row * nc + c];
      }
      ASSERT_NEAR(sum, weight, 1e-9 * weight) << file << " row " << row;
    }
    EXPECT_GT(r.total.mass_loss, 0.0) << file;
  }
}

std::string WriteSweep(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tirewear_rig_interface_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(RigInterface, PerWheelFigureRanksACraneSweep) {
  const std::string path = WriteSweep("crane_wheel.toml", R"([scenario]
name = "crane_wheel_sweep"
[sweep]
base = ")" TIREWEAR_SOURCE_DIR R"(/scenarios/crane_6axle.toml"
mode = "list"
figure = "axle1_left.total.mass_loss_g"
[sweep.values]
"vehicle.initial_toe_deg" = [0.0, 1.0]
"phase[0].duration_s" = [20.0, 20.0]
"phase[1].duration_s" = [20.0, 20.0]
"phase[2].duration_s" = [20.0, 20.0]
"phase[3].duration_s" = [20.0, 20.0]
"vehicle.compare_linear" = [false, false]
)");
  const io::SweepSpec spec = io::ReadSweepFile(path);
  const jobs::SweepResult r = jobs::RunSweep(spec, TIREWEAR_SOURCE_DIR "/scenarios", path, 2, "");
  ASSERT_EQ(r.failed, 0) << r.cases[0].error;
  const double* zero = r.cases[0].Figure("axle1_left.total.mass_loss_g");
  const double* half = r.cases[1].Figure("axle1_left.total.mass_loss_g");
  ASSERT_NE(zero, nullptr);
  ASSERT_NE(half, nullptr);
  // The study's section 5: more initial toe, more lateral wear (here of one wheel). 1 deg:
  // the first 20 s of the traces turn left, where toe-in relieves the left wheel's slip; with
  // 0.5 deg that relief outweighs the straight-line scrub on this wheel (issue 11 tire).
  EXPECT_GT(*half, *zero);
  EXPECT_EQ(r.best, 0);
  EXPECT_NE(r.cases[0].Figure("axle6_right.lateral_wear.height_mm"), nullptr);
}

TEST(RigInterface, PerWheelFigureRanksARearAxleSweep) {
  const std::string path = WriteSweep("axle_wheel.toml", R"([scenario]
name = "axle_wheel_sweep"
[sweep]
base = ")" TIREWEAR_SOURCE_DIR R"(/scenarios/rear_axle_series.toml"
mode = "list"
figure = "left.acceleration.friction_energy_j"
goal = "max"
[sweep.values]
"axle.camber_arcmin" = [-30.0, -90.0]
[projection]
num_seeds = 0
phase_length_km = 0.0
)");
  const io::SweepSpec spec = io::ReadSweepFile(path);
  const jobs::SweepResult r = jobs::RunSweep(spec, TIREWEAR_SOURCE_DIR "/scenarios", path, 2, "");
  ASSERT_EQ(r.failed, 0) << r.cases[0].error;
  const double* small = r.cases[0].Figure("left.acceleration.friction_energy_j");
  const double* large = r.cases[1].Figure("left.acceleration.friction_energy_j");
  ASSERT_NE(small, nullptr);
  ASSERT_NE(large, nullptr);
  // Schuette and Sextro, Vehicles 2021, section 5 / figure 16: a larger camber magnitude, more
  // friction work (as in RearAxle.SmallerCamberGivesLessFrictionWorkInAccelerationAndDeceleration;
  // at constant speed it is a known gap since issue 11).
  EXPECT_GT(*large, *small);
  EXPECT_EQ(r.best, 1);
}

}  // namespace
}  // namespace tirewear::sim
