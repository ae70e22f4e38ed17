#include "tirewear/road/iso8608.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tirewear/common/validate.h"

// Eigen's FFT (the kissfft back end, header only, mixed radix for any N) for long profiles.
#include <unsupported/Eigen/FFT>

namespace tirewear::road {
namespace {

constexpr common::ParamChecker kCheck("iso8608.");
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Largest number of samples per track (two tracks of doubles: 800 MB).
constexpr double kMaxSamples = 50'000'000.0;
// Tolerance on L/dx being an integer and on n L landing on a harmonic [relative / absolute].
constexpr double kGridTolerance = 1e-9;

// Concatenation by append: a chain of operator+ trips GCC 12's -Wrestrict false positive at
// -O3.
std::string Cat(std::initializer_list<std::string_view> pieces) {
  std::string s;
  for (std::string_view p : pieces) s.append(p);
  return s;
}

int ClassIndex(RoadClass road_class) { return static_cast<int>(road_class); }

// U in [0, 1) from the top 53 bits of one raw 64-bit engine output.
double Uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

// integral_a^b G_d(n0) (n/n0)^(-w) dn [m^2], 0 < a <= b.
double PsdIntegral(double gd_n0, double waviness, double a, double b) {
  const double n0 = kIso8608ReferenceFrequency;
  if (waviness == 2.0) return gd_n0 * n0 * n0 * (1.0 / a - 1.0 / b);
  if (std::abs(waviness - 1.0) < 1e-12) return gd_n0 * n0 * std::log(b / a);
  const double e = 1.0 - waviness;
  return gd_n0 * std::pow(n0, waviness) * (std::pow(b, e) - std::pow(a, e)) / e;
}

// beta in [0, pi] with sin(beta)/beta = c, c in [0, 1] (sinc decreases monotonically there).
double CoherencePhaseSpread(double c) {
  if (c >= 1.0) return 0.0;
  if (c <= 0.0) return std::numbers::pi;
  double lo = 0.0;
  double hi = std::numbers::pi;
  for (int iter = 0; iter < 200; ++iter) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (std::sin(mid) / mid > c) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Harmonic range [m_lo, m_hi] of the band; m_hi < m_lo when the band holds no harmonic.
std::pair<std::int64_t, std::int64_t> HarmonicRange(const Iso8608Params& p) {
  const auto lo = static_cast<std::int64_t>(std::ceil(p.n_min * p.length - kGridTolerance));
  const auto hi = static_cast<std::int64_t>(std::floor(p.n_max * p.length + kGridTolerance));
  return {lo, hi};
}

}  // namespace

RoadClass ParseRoadClass(std::string_view text) {
  if (text.size() == 1) {
    const char c = text.front();
    if (c >= 'A' && c <= 'H') return static_cast<RoadClass>(c - 'A');
    if (c >= 'a' && c <= 'h') return static_cast<RoadClass>(c - 'a');
  }
  std::string message = "road class must be one of A-H, got '";
  message.append(text).append("'");
  throw std::invalid_argument(message);
}

char RoadClassLetter(RoadClass road_class) {
  return static_cast<char>('A' + ClassIndex(road_class));
}

double RoadClassPsd(RoadClass road_class) {
  const int k = ClassIndex(road_class);
  if (k < 0 || k > 7) {
    throw std::invalid_argument(
        Cat({"road class index must be in [0, 7] (A-H), got ", std::to_string(k)}));
  }
  return 16e-6 * std::ldexp(1.0, 2 * k);  // 16e-6 * 4^k, exact power of two
}

double Iso8608Psd(RoadClass road_class, double n, double waviness) {
  if (!(n > 0.0) || !std::isfinite(n)) {
    throw std::invalid_argument(Cat(
        {"Iso8608Psd: spatial frequency n must be > 0 cycles/m, got ", common::FormatNumber(n)}));
  }
  const double ratio = n / kIso8608ReferenceFrequency;
  const double shape = waviness == 2.0 ? 1.0 / (ratio * ratio) : std::pow(ratio, -waviness);
  return RoadClassPsd(road_class) * shape;
}

void Iso8608Params::Validate() const {
  const int k = ClassIndex(road_class);
  kCheck.Require(k >= 0 && k <= 7, "road_class", "one of A-H", std::to_string(k));
  kCheck.Positive("length", length);
  kCheck.Positive("step", step);
  const double ratio = length / step;
  const double n = std::round(ratio);
  kCheck.Require(std::abs(ratio - n) <= kGridTolerance * ratio, "length",
                 Cat({"an integer multiple of step = ", common::FormatNumber(step), " m"}), length);
  kCheck.Require(n >= 2.0 && n <= kMaxSamples, "length / step",
                 "in [2, 5e7] (the number of samples)", ratio);
  kCheck.Positive("n_min", n_min);
  kCheck.Require(n_max > n_min && std::isfinite(n_max), "n_max",
                 Cat({"> n_min = ", common::FormatNumber(n_min), " cycles/m"}), n_max);
  const double nyquist = 0.5 / step;
  kCheck.Require(n_max < nyquist, "n_max",
                 Cat({"below the Nyquist frequency 1/(2 step) = ", common::FormatNumber(nyquist),
                      " cycles/m"}),
                 n_max);
  const auto [m_lo, m_hi] = HarmonicRange(*this);
  kCheck.Require(m_hi >= m_lo, "n_max",
                 Cat({"such that [n_min, n_max] holds a harmonic m/length (spacing ",
                      common::FormatNumber(1.0 / length), " cycles/m)"}),
                 n_max);
  kCheck.Require(num_waves >= 0, "num_waves", ">= 0 (0 = every harmonic)",
                 std::to_string(num_waves));
  kCheck.Fraction("coherence", coherence);
  kCheck.Require(waviness >= 0.0 && waviness <= 5.0, "waviness", "in [0, 5]", waviness);
}

int Iso8608Params::NumSamples() const { return static_cast<int>(std::round(length / step)); }

double Iso8608Params::Variance() const {
  return PsdIntegral(RoadClassPsd(road_class), waviness, n_min, n_max);
}

std::vector<Iso8608Wave> Iso8608Waves(const Iso8608Params& params) {
  params.Validate();
  const auto [m_lo, m_hi] = HarmonicRange(params);
  const std::int64_t harmonics = m_hi - m_lo + 1;
  std::int64_t stride = 1;
  if (params.num_waves > 0 && harmonics > params.num_waves) {
    stride = (harmonics + params.num_waves - 1) / params.num_waves;
  }
  const std::int64_t count = (harmonics - 1) / stride + 1;
  const double gd_n0 = RoadClassPsd(params.road_class);
  const double beta = CoherencePhaseSpread(params.coherence);
  const double length = params.length;

  std::vector<Iso8608Wave> waves(static_cast<std::size_t>(count));
  std::mt19937_64 engine(params.seed);
  double lower_edge = params.n_min;
  for (std::size_t i = 0; i < waves.size(); ++i) {
    Iso8608Wave& wave = waves[i];
    wave.harmonic = m_lo + static_cast<std::int64_t>(i) * stride;
    wave.frequency = static_cast<double>(wave.harmonic) / length;
    const double upper_edge =
        i + 1 < waves.size()
            ? 0.5 * (wave.frequency + static_cast<double>(wave.harmonic + stride) / length)
            : params.n_max;
    wave.amplitude = std::sqrt(2.0 * PsdIntegral(gd_n0, params.waviness, lower_edge, upper_edge));
    lower_edge = upper_edge;
    wave.phase_left = kTwoPi * Uniform01(engine);
    const double delta = beta * (2.0 * Uniform01(engine) - 1.0);
    wave.phase_right = wave.phase_left + delta;
  }
  return waves;
}

namespace {

// Direct sum h_k = sum_i a_i C[(m_i k) mod N] - b_i S[(m_i k) mod N] (file comment).
void DirectSum(const std::vector<Iso8608Wave>& waves, std::size_t n, std::vector<double>* left,
               std::vector<double>* right) {
  // C[r], S[r] = cos, sin(2 pi r / N), interleaved so one lookup touches one cache line.
  std::vector<double> table(2 * n);
  for (std::size_t r = 0; r < n; ++r) {
    const double angle = kTwoPi * static_cast<double>(r) / static_cast<double>(n);
    table[2 * r] = std::cos(angle);
    table[2 * r + 1] = std::sin(angle);
  }
  for (const Iso8608Wave& wave : waves) {
    // A cos(theta + phi) = a cos(theta) - b sin(theta), a = A cos(phi), b = A sin(phi).
    const double al = wave.amplitude * std::cos(wave.phase_left);
    const double bl = wave.amplitude * std::sin(wave.phase_left);
    const double ar = wave.amplitude * std::cos(wave.phase_right);
    const double br = wave.amplitude * std::sin(wave.phase_right);
    const auto m = static_cast<std::size_t>(wave.harmonic);  // 0 < m < N/2
    std::size_t r = 0;                                       // (m k) mod N
    for (std::size_t k = 0; k < n; ++k) {
      const double c = table[2 * r];
      const double s = table[2 * r + 1];
      (*left)[k] += al * c - bl * s;
      (*right)[k] += ar * c - br * s;
      r += m;
      if (r >= n) r -= n;
    }
  }
}

// The same sum by one inverse FFT per track: with X[m_i] = A_i e^{i phi_i} (zero elsewhere),
// h_k = Re sum_m X[m] e^{2 pi i m k / N} = sum_i A_i cos(2 pi m_i k / N + phi_i).
void FftSum(const std::vector<Iso8608Wave>& waves, std::size_t n, std::vector<double>* left,
            std::vector<double>* right) {
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);  // no 1/N: the plain sum above
  std::vector<std::complex<double>> spectrum(n);
  std::vector<std::complex<double>> signal(n);
  for (int track = 0; track < 2; ++track) {
    std::fill(spectrum.begin(), spectrum.end(), std::complex<double>(0.0, 0.0));
    for (const Iso8608Wave& wave : waves) {
      const double phase = track == 0 ? wave.phase_left : wave.phase_right;
      spectrum[static_cast<std::size_t>(wave.harmonic)] = std::polar(wave.amplitude, phase);
    }
    fft.inv(signal, spectrum);
    std::vector<double>& out = track == 0 ? *left : *right;
    for (std::size_t k = 0; k < n; ++k) out[k] = signal[k].real();
  }
}

}  // namespace

std::int64_t Iso8608FftWork(std::int64_t n) {
  // kissfft runs a radix-p pass of O(N p) for each prime factor p of N (p = 2, 3, 4, 5 have
  // their own butterflies): the sum of the prime factors, with multiplicity, times N.
  std::int64_t sum = 0;
  std::int64_t rest = n;
  for (std::int64_t p = 2; p * p <= rest; ++p) {
    while (rest % p == 0) {
      sum += p;
      rest /= p;
    }
  }
  if (rest > 1) sum += rest;
  return sum;
}

std::int64_t Iso8608SmoothCount(std::int64_t n) {
  for (std::int64_t m = std::max<std::int64_t>(n, 1);; ++m) {
    std::int64_t r = m;
    for (std::int64_t p : {2, 3, 5}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

bool Iso8608UsesFft(const Iso8608Params& params, std::size_t num_waves) {
  switch (params.method) {
    case Iso8608Method::kDirect:
      return false;
    case Iso8608Method::kFft:
      return true;
    case Iso8608Method::kAuto:
      break;
  }
  // The direct sum costs N K; the FFT about N times the sum of N's prime factors per track
  // (a length whose N has a large prime factor keeps the direct sum: exact either way).
  const double direct = static_cast<double>(params.NumSamples()) * static_cast<double>(num_waves);
  const double fft = static_cast<double>(params.NumSamples()) *
                     static_cast<double>(Iso8608FftWork(params.NumSamples()));
  return direct > kIso8608DirectWork && fft < direct;
}

RoadProfile GenerateIso8608(const Iso8608Params& params) {
  const std::vector<Iso8608Wave> waves = Iso8608Waves(params);
  const auto n = static_cast<std::size_t>(params.NumSamples());
  std::vector<double> left(n, 0.0);
  std::vector<double> right(n, 0.0);
  if (Iso8608UsesFft(params, waves.size())) {
    FftSum(waves, n, &left, &right);
  } else {
    DirectSum(waves, n, &left, &right);
  }

  std::string source = "ISO 8608 class ";
  source.push_back(RoadClassLetter(params.road_class));
  source.append(" (seed ").append(std::to_string(params.seed)).append(")");
  return RoadProfile(0.0, params.length / static_cast<double>(n), std::move(left), std::move(right),
                     RoadProfile::Extension::kPeriodic, std::move(source));
}

}  // namespace tirewear::road
