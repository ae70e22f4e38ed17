// The bundled passenger-car scenarios (issue 12): the generated UN R117 Annex 10 route driven by
// the car, mass balance and mirror symmetry, the GPS track's geometry, the WLTC (skipped without
// the data directory). Every band names its source.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tirewear/common/data_dir.h"
#include "tirewear/io/scenario_file.h"
#include "tirewear/io/tir_file.h"
#include "tirewear/jobs/tir_export.h"
#include "tirewear/road/r117.h"
#include "tirewear/sim/figures.h"
#include "tirewear/sim/runner.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif
#ifndef TIREWEAR_DEFAULT_DATA_DIR
#define TIREWEAR_DEFAULT_DATA_DIR ""
#endif

namespace tirewear {
namespace {

sim::Scenario Bundled(const std::string& name) {
  return io::ReadScenarioFile(std::string(TIREWEAR_SOURCE_DIR) + "/scenarios/" + name + ".toml");
}

double Figure(const sim::RunResult& r, const std::string& name) {
  for (const auto& [k, v] : sim::Figures(r)) {
    if (k == name) return v;
  }
  ADD_FAILURE() << "no figure " << name;
  return std::nan("");
}

// One column of the recorded time series (all phases, in order).
std::vector<double> Column(const sim::RunResult& r, const std::string& name) {
  const auto& cols = r.timeseries_columns;
  const auto it = std::find(cols.begin(), cols.end(), name);
  EXPECT_NE(it, cols.end()) << "no channel " << name;
  std::vector<double> out;
  if (it == cols.end()) return out;
  const std::size_t c = static_cast<std::size_t>(it - cols.begin()), n = cols.size();
  for (std::size_t i = c; i < r.timeseries.size(); i += n) out.push_back(r.timeseries[i]);
  return out;
}

// The R117 route scenario is run once for the tests below (about 20 s).
const sim::RunResult& R117Run() {
  static const sim::RunResult result = sim::RunScenario(Bundled("passenger_car_r117_route"));
  return result;
}

// UN R117 Annex 10 (as summarised from R117 Rev. 6 Amend. 2 and Giechaskiel et al., Vehicles
// 2025, 7(3), 91): over the whole route the spread (standard deviation) of the longitudinal
// acceleration is 0.45 m/s^2 +/- 10 % and of the lateral 0.93 m/s^2 +/- 10 %, after a 1 Hz
// Butterworth low-pass, the moving averages, and without the samples below 7 km/h. Measured on
// the simulated car (its accelerometer channels at 10 Hz), not on the generated profile.
TEST(PassengerCarR117, SimulatedCarReachesTheConvoySpreadsWithinTenPercent) {
  const sim::RunResult& r = R117Run();
  const std::vector<double> v_kmh = Column(r, "speed_kmh");
  const std::vector<double> ax = Column(r, "ax_ms2");
  const std::vector<double> ay = Column(r, "ay_ms2");
  ASSERT_GT(v_kmh.size(), 1000u);
  std::vector<double> time(v_kmh.size()), speed(v_kmh.size());
  for (std::size_t i = 0; i < time.size(); ++i) {
    time[i] = 0.1 * static_cast<double>(i);  // [output] timeseries_rate_hz = 10
    speed[i] = v_kmh[i] / 3.6;
  }
  const road::R117Spread spread = road::ProcessR117(time, speed, ax, ay);
  RecordProperty("sigma_long", std::to_string(spread.sigma_long));
  RecordProperty("sigma_lat", std::to_string(spread.sigma_lat));
  EXPECT_NEAR(spread.sigma_long, 0.45, 0.045) << "sigma_long";
  EXPECT_NEAR(spread.sigma_lat, 0.93, 0.093) << "sigma_lat";

  // Per section kind (the phases urban, rural, motorway): R117's ranges for urban-like
  // (sigma_long 0.45-0.90, sigma_lat 0.40-1.20 m/s^2) and motorway-like sections (0.10-0.45,
  // 0.15-1.00), the same summary. The filter runs over the whole record.
  std::vector<double> ends;
  for (std::size_t i = 1; i < r.timeseries_phase.size(); ++i) {
    if (r.timeseries_phase[i] != r.timeseries_phase[i - 1]) ends.push_back(time[i]);
  }
  ends.push_back(1e300);
  ASSERT_EQ(ends.size(), 3u);  // urban, rural, motorway
  const std::vector<road::R117Spread> sections =
      road::ProcessR117Sections(time, speed, ax, ay, ends);
  const road::R117Spread& urban = sections[0];
  const road::R117Spread& motorway = sections[2];
  RecordProperty("urban", std::to_string(urban.sigma_long) + " " + std::to_string(urban.sigma_lat));
  RecordProperty("motorway",
                 std::to_string(motorway.sigma_long) + " " + std::to_string(motorway.sigma_lat));
  EXPECT_GE(urban.sigma_long, 0.45);
  EXPECT_LE(urban.sigma_long, 0.90);
  EXPECT_GE(urban.sigma_lat, 0.40);
  EXPECT_LE(urban.sigma_lat, 1.20);
  EXPECT_GE(motorway.sigma_long, 0.10);
  EXPECT_LE(motorway.sigma_long, 0.45);
  EXPECT_GE(motorway.sigma_lat, 0.15);
  EXPECT_LE(motorway.sigma_lat, 1.00);
  // R117: motorway-like more than 35 % of the distance, urban-like more than 25 %.
  const double total = Figure(r, "total.distance_km");
  EXPECT_GT(Figure(r, "motorway.distance_km"), 0.35 * total);
  EXPECT_GT(Figure(r, "urban.distance_km"), 0.25 * total);
}

// Mass balance (conservation): the car's loss is the sum of its four tires', in every phase.
TEST(PassengerCarR117, CarLossIsTheSumOfItsTires) {
  const sim::RunResult& r = R117Run();
  for (const std::string owner : {"urban", "rural", "motorway", "total"}) {
    double sum = 0.0;
    for (const char* w : {"front_left", "front_right", "rear_left", "rear_right"}) {
      sum += Figure(r, std::string(w) + "." + owner + ".mass_loss_g");
    }
    EXPECT_NEAR(Figure(r, owner + ".mass_loss_g"), sum, 1e-12 * sum) << owner;
  }
}

// The calibration point (Giechaskiel et al., Sustainability 2024, 16, 522: mean of about 300
// on-road measurements, 110 mg/km per vehicle): the compound's coefficient was calibrated on this
// route (`tirewear calibrate`, docs/passenger_car.md) to the calibration's own tolerance, 1 %.
TEST(PassengerCarR117, CalibratedCompoundGivesTheReviewMeanOf110MgPerKm) {
  EXPECT_NEAR(Figure(R117Run(), "total.mg_per_km"), 110.0, 1.1);
}

// Checked on a figure it was not fitted to: the same review gives 68 mg/km/t beside its 110 mg/km
// per vehicle (Giechaskiel et al., Sustainability 2024, 16, 522); the calibration fixed only the
// latter. The car's mg/km over its test mass (the review's normalisation; the test mass set from
// R117's load condition, not fitted) is compared with 68 within 10 %.
TEST(PassengerCarR117, PerTonneFigureAgainstTheReviewsSixtyEight) {
  const double per_tonne = Figure(R117Run(), "abrasion_figures.mg_per_km_per_t");
  RecordProperty("mg_per_km_per_t", std::to_string(per_tonne));
  EXPECT_NEAR(per_tonne, 68.0, 6.8);
}

// Mirror symmetry: the car is symmetric (zero toe and camber, equal left and right), so the
// same route with its curvature mirrored wears the left tires as the original wears the right
// ones. Checked on the GPS track (curves both ways and a hill), mirrored by negating curvature.
TEST(PassengerCarSymmetry, MirroredRouteSwapsLeftAndRightWear) {
  sim::Scenario a = Bundled("passenger_car_gps");
  a.output.timeseries_rate = 0.0;
  sim::Scenario b = a;
  road::Route mirrored = *b.phases.at(0).route;
  for (double& k : mirrored.curvature) k = -k;
  b.phases.at(0).route = std::make_shared<const road::Route>(mirrored);
  sim::RunOptions o;
  o.record_timeseries = false;
  const sim::RunResult ra = sim::RunScenario(a, o);
  const sim::RunResult rb = sim::RunScenario(b, o);
  for (const std::string axle : {"front", "rear"}) {
    const double left_a = Figure(ra, axle + "_left.total.mass_loss_g");
    const double right_a = Figure(ra, axle + "_right.total.mass_loss_g");
    const double left_b = Figure(rb, axle + "_left.total.mass_loss_g");
    const double right_b = Figure(rb, axle + "_right.total.mass_loss_g");
    // The route turns both ways, so the two sides differ...
    EXPECT_GT(std::abs(left_a - right_a), 1e-3 * (left_a + right_a)) << axle;
    // ...and the mirror swaps them (to rounding of the mirrored arithmetic).
    EXPECT_NEAR(left_b, right_a, 1e-6 * right_a) << axle;
    EXPECT_NEAR(right_b, left_a, 1e-6 * left_a) << axle;
  }
}

// A straight level cycle wears left and right alike (mirror symmetry of the car with no curve).
TEST(PassengerCarSymmetry, StraightCycleWearsLeftAndRightAlike) {
  const std::string cycle = common::DataFile("cycles/wltc_class3b.csv", TIREWEAR_DEFAULT_DATA_DIR);
  if (cycle.empty()) {
    GTEST_SKIP() << "cycles/wltc_class3b.csv not in the data directory ("
                 << common::DataDir(TIREWEAR_DEFAULT_DATA_DIR)
                 << "): set TIREWEAR_DATA_DIR to run this test";
  }
  sim::Scenario s = Bundled("passenger_car_wltc");
  sim::RunOptions o;
  o.record_timeseries = false;
  const sim::RunResult r = sim::RunScenario(s, o);
  for (const std::string axle : {"front", "rear"}) {
    EXPECT_EQ(Figure(r, axle + "_left.total.mass_loss_g"),
              Figure(r, axle + "_right.total.mass_loss_g"))
        << axle;
  }
  // WLTC class 3b: 23.27 km in 1800 s (UN GTR No. 15, Annex 1); the car drives it.
  EXPECT_NEAR(Figure(r, "total.distance_km"), 23.27, 0.1);
}

// The GPS scenario's track (scenarios/data/make_gps_track.py) has four 60 m and two 100 m
// arcs; in the middle of each arc the route's curvature, recovered from the GPX after smoothing,
// is the arc's within 2 % (issue 12's band for a track of known geometry).
TEST(PassengerCarGps, BundledTrackGivesBackItsArcCurvature) {
  const sim::Scenario s = Bundled("passenger_car_gps");
  const road::Route& route = *s.phases.at(0).route;
  // Arc midpoints along the track [m] and their curvature [1/m] (from the generator's pieces:
  // straight, clothoid 30, arc, clothoid 30, ...).
  const double r60_arc = 3.14159265358979 / 2 * 60.0 - 30.0;    // 64.25 m
  const double r100_arc = 3.14159265358979 / 4 * 100.0 - 20.0;  // 58.54 m
  double s0 = 600.0 + 30.0;
  const double m1 = s0 + r60_arc / 2;
  s0 += r60_arc + 30.0 + 400.0 + 20.0;
  const double m2 = s0 + r100_arc / 2;
  s0 += r100_arc + 20.0 + 100.0 + 20.0;
  const double m3 = s0 + r100_arc / 2;
  s0 += r100_arc + 20.0 + 300.0 + 30.0;
  const double m4 = s0 + r60_arc / 2;
  s0 += r60_arc + 30.0 + 700.0 + 30.0;
  const double m5 = s0 + r60_arc / 2;
  const std::vector<std::pair<double, double>> arcs = {
      {m1, 1.0 / 60}, {m2, 1.0 / 100}, {m3, -1.0 / 100}, {m4, 1.0 / 60}, {m5, 1.0 / 60}};
  for (const auto& [at, kappa] : arcs) {
    EXPECT_NEAR(route.CurvatureAt(at), kappa, 0.02 * std::abs(kappa)) << "at " << at << " m";
  }
}

// The car's tire as a .tir the project writes (issue 12 item 1): the committed file is what
// `tirewear export-tir scenarios/passenger_car_r117_route.toml --load-n 4045` writes now (so it
// is up to date with the scenario's tire; the export is deterministic), and the project's
// reader reads it back (so fit-tire applies to it).
TEST(PassengerCarTire, CommittedTirIsTheExportOfTheScenariosTire) {
  const std::string path =
      std::string(TIREWEAR_SOURCE_DIR) + "/scenarios/tires/c_segment_205_55_r16.tir";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream committed;
  committed << in.rdbuf();
  jobs::TirExportOptions o;
  o.nominal_load = 4045.0;  // the car's mean static wheel load (4 x 4045 N = 1650 kg x g)
  const jobs::TirExportResult r = jobs::ExportTir(Bundled("passenger_car_r117_route"), o);
  EXPECT_EQ(jobs::TirExportText(r, "scenarios/passenger_car_r117_route.toml"), committed.str());
  const tire::TirParameters tir = io::ReadTirFile(path);
  EXPECT_NEAR(tir.Get("FNOMIN"), 4045.0, 1e-9);
}

}  // namespace
}  // namespace tirewear
