// UN R117 Annex 10 signal processing and route generator (road/r117.h).
#include "tirewear/road/r117.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "tirewear/common/units.h"

namespace tirewear::road {
namespace {

constexpr double kPi = std::numbers::pi;

// Amplitude of the sinusoid of frequency f in y over whole periods after `skip` samples
// (projection on sin and cos: exact for a pure tone over whole periods).
double Amplitude(const std::vector<double>& y, double dt, double f, std::size_t skip,
                 std::size_t count) {
  double s = 0.0, c = 0.0;
  for (std::size_t i = skip; i < skip + count; ++i) {
    s += y[i] * std::sin(2.0 * kPi * f * static_cast<double>(i) * dt);
    c += y[i] * std::cos(2.0 * kPi * f * static_cast<double>(i) * dt);
  }
  return 2.0 * std::hypot(s, c) / static_cast<double>(count);
}

TEST(ButterworthTest, ClosedFormGain) {
  // |H| = 1 / sqrt(1 + (f/fc)^(2n)): 1/sqrt(2) at the cut-off for every order.
  for (int n = 1; n <= 4; ++n) EXPECT_DOUBLE_EQ(ButterworthGain(1.0, 1.0, n), 1.0 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(ButterworthGain(2.0, 1.0, 2), 1.0 / std::sqrt(17.0));
}

TEST(ButterworthTest, FilterGainMatchesTheClosedForm) {
  // Sampled at 100 Hz. The bilinear transform with the cut-off pre-warped maps the analogue
  // gain exactly onto the warped frequency: |H_d(f)| = |H|(tan(pi f / fs) / tan(pi fc / fs))
  // (closed form), checked to 0.5 %; and for the order used (2) up to 2 Hz the plain analogue
  // closed form holds to 1 % (the warping is 0.1 % in frequency there). The forward-backward
  // (zero-phase) run has the squared gain.
  const double dt = 0.01, fc = 1.0;
  for (int order : {1, 2, 3, 4}) {
    for (double f : {0.25, 0.5, 1.0, 2.0, 4.0}) {
      const auto periods_samples = static_cast<std::size_t>(std::llround(20.0 / f / dt));
      std::vector<double> x(3 * periods_samples);
      for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = std::sin(2.0 * kPi * f * static_cast<double>(i) * dt);
      }
      const double warped =
          ButterworthGain(std::tan(kPi * f * dt) / std::tan(kPi * fc * dt), 1.0, order);
      const std::vector<double> causal = ButterworthLowPass(x, dt, fc, order, false);
      const double gain = Amplitude(causal, dt, f, periods_samples, periods_samples);
      EXPECT_NEAR(gain, warped, 0.005 * warped) << "order " << order << " f " << f;
      if (order == 2 && f <= 2.0) {
        EXPECT_NEAR(gain, ButterworthGain(f, fc, order), 0.01 * warped) << f;
      }
      const std::vector<double> zero = ButterworthLowPass(x, dt, fc, order, true);
      EXPECT_NEAR(Amplitude(zero, dt, f, periods_samples, periods_samples), warped * warped,
                  0.01 * warped * warped)
          << "order " << order << " f " << f;
    }
  }
  // A constant passes unchanged (unit DC gain, steady initial state).
  const std::vector<double> c = ButterworthLowPass(std::vector<double>(500, 3.5), dt, fc, 2, true);
  for (double v : c) EXPECT_NEAR(v, 3.5, 1e-9);
  EXPECT_THROW(ButterworthLowPass(c, dt, 60.0, 2, true), std::invalid_argument);  // > Nyquist
}

TEST(MovingAverageTest, KnownSignals) {
  // 1 s at 100 Hz: 100 samples made odd, 101. The mean of n samples of sin(w t) centred at t
  // is sin(w t) sin(n w dt / 2) / (n sin(w dt / 2)) (Dirichlet kernel); a line is unchanged.
  const double dt = 0.01, w = 2.0 * kPi * 0.7;
  std::vector<double> x(1000), line(1000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::sin(w * static_cast<double>(i) * dt);
    line[i] = 2.0 + 0.5 * static_cast<double>(i) * dt;
  }
  const std::vector<double> y = MovingAverage(x, dt, 1.0);
  const double n = 101.0;
  const double gain = std::sin(n * w * dt / 2.0) / (n * std::sin(w * dt / 2.0));
  for (std::size_t i = 50; i < 950; ++i) EXPECT_NEAR(y[i], gain * x[i], 1e-12) << i;
  const std::vector<double> l = MovingAverage(line, dt, 2.0);
  for (std::size_t i = 0; i < l.size(); ++i) EXPECT_NEAR(l[i], line[i], 1e-12);  // ends too
  EXPECT_EQ(MovingAverage(x, dt, 0.0), x);
}

TEST(ProcessR117Test, SamplesBelowSevenKmhAreExcluded) {
  // 0-100 s at 5 km/h with a_x = 1 (excluded), 100-300 s at 20 km/h with a_x a 0.05 Hz sine of
  // amplitude 0.6 (passed by the 1 Hz filter with gain 1 - 1e-6 and the 1 s average with
  // gain 0.9959): sigma_long = 0.6 * 0.9959 / sqrt(2) (RMS of a sine over whole periods) within
  // 2 % for the filter's 2 s of transition at the boundary.
  const double dt = 0.1;
  std::vector<double> t, v, ax, ay;
  for (int i = 0; i < 3000; ++i) {
    t.push_back(i * dt);
    const bool slow = i < 1000;
    v.push_back((slow ? 5.0 : 20.0) * common::kKmhToMs);
    ax.push_back(slow ? 1.0 : 0.6 * std::sin(2.0 * kPi * 0.05 * i * dt));
    ay.push_back(0.0);
  }
  const R117Spread r = ProcessR117(t, v, ax, ay);
  EXPECT_EQ(r.samples, 2000u);
  EXPECT_NEAR(r.sigma_long, 0.6 * 0.9959 / std::sqrt(2.0), 0.02 * 0.42);
  EXPECT_NEAR(r.sigma_lat, 0.0, 1e-12);
  // Everything kept (threshold 0): the 1 m/s^2 part raises the spread.
  R117Processing all;
  all.min_speed_kmh = 0.0;
  EXPECT_GT(ProcessR117(t, v, ax, ay, all).sigma_long, 0.5);
  // A speed of exactly 7 km/h is kept ("below" is excluded).
  std::vector<double> v7(t.size(), 7.0 * common::kKmhToMs);
  EXPECT_EQ(ProcessR117(t, v7, ax, ay).samples, 3000u);
  std::vector<double> slow(t.size(), 1.0);
  EXPECT_THROW(ProcessR117(t, slow, ax, ay), std::invalid_argument);
  t[5] += 0.01;
  EXPECT_THROW(ProcessR117(t, v, ax, ay), std::invalid_argument);  // non-uniform
}

TEST(R117GeneratorTest, ReachesTheTargetSpreadsForSeveralSeeds) {
  // UN R117 Annex 10 (summary in the header): whole route sigma_long 0.45 and sigma_lat 0.93
  // m/s^2 within 10 %; motorway sections > 35 % of the distance with sigma_long 0.10-0.45 and
  // sigma_lat 0.15-1.00; urban > 25 % with 0.45-0.90 and 0.40-1.20. The generated profile
  // (a_x = dv/dt, a_y = v^2 kappa) processed as R117 prescribes.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    R117Options options;
    options.seed = seed;
    const R117Route r = GenerateR117Route(options);
    std::vector<double> t, v, ax, ay;
    SampleRouteAccelerations(r.whole, 0.1, &t, &v, &ax, &ay);
    const R117Spread whole = ProcessR117(t, v, ax, ay);
    EXPECT_NEAR(whole.sigma_long, 0.45, 0.045) << "seed " << seed;
    EXPECT_NEAR(whole.sigma_lat, 0.93, 0.093) << "seed " << seed;
    std::vector<double> ends;
    double urban_m = 0.0, motorway_m = 0.0;
    for (const R117Section& s : r.sections) {
      ends.push_back(s.start_time_s + s.route.Duration());
      const double length = s.route.distance.back();
      if (s.kind == R117SectionKind::kUrban) urban_m += length;
      if (s.kind == R117SectionKind::kMotorway) motorway_m += length;
    }
    EXPECT_GT(urban_m / r.whole.distance.back(), 0.25);
    EXPECT_GT(motorway_m / r.whole.distance.back(), 0.35);
    const std::vector<R117Spread> per = ProcessR117Sections(t, v, ax, ay, ends);
    ASSERT_EQ(per.size(), r.sections.size());
    for (std::size_t k = 0; k < per.size(); ++k) {
      const R117SectionKind kind = r.sections[k].kind;
      if (kind == R117SectionKind::kUrban) {
        EXPECT_GE(per[k].sigma_long, 0.45) << seed << " " << k;
        EXPECT_LE(per[k].sigma_long, 0.90) << seed << " " << k;
        EXPECT_GE(per[k].sigma_lat, 0.40) << seed << " " << k;
        EXPECT_LE(per[k].sigma_lat, 1.20) << seed << " " << k;
      } else if (kind == R117SectionKind::kMotorway) {
        EXPECT_GE(per[k].sigma_long, 0.10) << seed << " " << k;
        EXPECT_LE(per[k].sigma_long, 0.45) << seed << " " << k;
        EXPECT_GE(per[k].sigma_lat, 0.15) << seed << " " << k;
        EXPECT_LE(per[k].sigma_lat, 1.00) << seed << " " << k;
      }
    }
  }
}

TEST(R117GeneratorTest, SameSeedSameRouteAndSectionsJoin) {
  R117Options options;
  options.seed = 7;
  const R117Route a = GenerateR117Route(options);
  const R117Route b = GenerateR117Route(options);
  EXPECT_EQ(a.whole.time, b.whole.time);
  EXPECT_EQ(a.whole.speed, b.whole.speed);
  EXPECT_EQ(a.whole.curvature, b.whole.curvature);
  options.seed = 8;
  EXPECT_NE(GenerateR117Route(options).whole.curvature, a.whole.curvature);
  // The whole route is its sections end to end (durations and lengths add up).
  double duration = 0.0, length = 0.0;
  for (const R117Section& s : a.sections) {
    EXPECT_DOUBLE_EQ(s.start_time_s, duration);
    s.route.Validate();
    EXPECT_EQ(s.route.speed.front(), 0.0);
    EXPECT_EQ(s.route.speed.back(), 0.0);
    duration += s.route.Duration();
    length += s.route.distance.back();
  }
  EXPECT_NEAR(a.whole.Duration(), duration, 1e-6);
  EXPECT_NEAR(a.whole.distance.back(), length, 1e-6);
  a.whole.Validate();
  // Options checked.
  options.lengths_m = {1000.0};
  EXPECT_THROW(GenerateR117Route(options), std::invalid_argument);
}

}  // namespace
}  // namespace tirewear::road
