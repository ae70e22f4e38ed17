// The FFT evaluation of the ISO 8608 cosine sum (road/iso8608.h, "Long profiles") against the
// direct sum: the same finite Fourier sum, so the two agree to floating-point rounding, and
// kAuto keeps the direct sum (byte-identical realisations) for the profiles it covered before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "tirewear/road/iso8608.h"
#include "tirewear/road/road_profile.h"

namespace tirewear::road {
namespace {

constexpr int kLeft = 0;
constexpr int kRight = 1;

Iso8608Params Params(double length, Iso8608Method method, double coherence = 0.5) {
  Iso8608Params p;
  p.road_class = RoadClass::kC;
  p.length = length;
  p.step = 0.05;
  p.seed = 7;
  p.coherence = coherence;
  p.method = method;
  return p;
}

// Largest |direct - fft| over both tracks, relative to the profile's standard deviation.
double MaxDifference(const Iso8608Params& direct_params, const Iso8608Params& fft_params) {
  const RoadProfile a = GenerateIso8608(direct_params);
  const RoadProfile b = GenerateIso8608(fft_params);
  const double sigma = std::sqrt(direct_params.Variance());
  double worst = 0.0;
  for (int track : {kLeft, kRight}) {
    const std::vector<double>& x = a.samples(track);
    const std::vector<double>& y = b.samples(track);
    EXPECT_EQ(x.size(), y.size());
    for (std::size_t k = 0; k < x.size() && k < y.size(); ++k) {
      worst = std::max(worst, std::abs(x[k] - y[k]) / sigma);
    }
  }
  return worst;
}

TEST(Iso8608FftTest, FftEqualsTheDirectSumToRounding) {
  // A sum of K ~ 3000 terms of size <= sigma in double precision: rounding of order
  // K * 1e-16 sigma in the direct sum, log2(N) * 1e-16 in the FFT; 1e-11 bounds both.
  for (double length : {1000.0, 1234.5}) {
    EXPECT_LT(
        MaxDifference(Params(length, Iso8608Method::kDirect), Params(length, Iso8608Method::kFft)),
        1e-11)
        << "length " << length;
  }
  // Identical tracks stay identical (coherence 1: the same spectrum per track).
  const RoadProfile same = GenerateIso8608(Params(1000.0, Iso8608Method::kFft, 1.0));
  EXPECT_EQ(same.samples(kLeft), same.samples(kRight));
}

TEST(Iso8608FftTest, AutoKeepsTheDirectSumForShortRoadsAndTakesTheFftForLongOnes) {
  // The default 1 km road at 0.05 m (N K = 20000 x 2820 < 1e9): byte-identical to the direct sum.
  const RoadProfile autod = GenerateIso8608(Params(1000.0, Iso8608Method::kAuto));
  const RoadProfile direct = GenerateIso8608(Params(1000.0, Iso8608Method::kDirect));
  EXPECT_EQ(autod.samples(kLeft), direct.samples(kLeft));
  EXPECT_EQ(autod.samples(kRight), direct.samples(kRight));
  EXPECT_FALSE(Iso8608UsesFft(Params(1000.0, Iso8608Method::kAuto), 2820));
  // 20 km: N = 400000, K = 56000 -> 2.2e10 multiply-adds per track, beyond kIso8608DirectWork.
  EXPECT_TRUE(Iso8608UsesFft(Params(20000.0, Iso8608Method::kAuto), 56000));
}

TEST(Iso8608FftTest, LongRoadKeepsTheBandVariance) {
  // The variance over one period of exactly orthogonal cosines is the band integral of the
  // class PSD (road/iso8608.h), whatever the evaluation.
  const Iso8608Params p = Params(30000.0, Iso8608Method::kAuto);
  const RoadProfile road = GenerateIso8608(p);
  for (int track : {kLeft, kRight}) {
    const std::vector<double>& h = road.samples(track);
    double mean = 0.0;
    for (double x : h) mean += x;
    mean /= static_cast<double>(h.size());
    double var = 0.0;
    for (double x : h) var += (x - mean) * (x - mean);
    var /= static_cast<double>(h.size());
    EXPECT_NEAR(var / p.Variance(), 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace tirewear::road
