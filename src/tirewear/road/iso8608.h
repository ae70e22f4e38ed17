#pragma once
// ISO 8608 random road profiles (docs/model_reference.md, rigs and roads; ISO 8608:2016).
//
// Standard: ISO 8608:2016, Mechanical vibration - Road surface profiles - Reporting of
// measured data. Its classification is used: the one-sided displacement PSD
//   G_d(n) = G_d(n0) * (n / n0)^(-w)        [m^3 = m^2 per cycle/m]
// with n the spatial frequency [cycles/m], n0 = 0.1 cycles/m, waviness w = 2, and the road
// classes A-H whose geometric means (class centres) are
//   G_d(n0) = 16e-6 * 4^k m^3,  k = 0 (A) .. 7 (H)   (16, 64, 256, ..., 262144 x 1e-6 m^3).
// One-sided convention: integral_0^inf G_d(n) dn = variance of the height. The standard's text
// was not used; the values are those restated by the public sources in iso8608.md. Note that
// the "2^k" shortcut of Agostinacchio et al. gives each class's upper limit, not its centre.
//
// Synthesis: a sum of cosines with random phases (the spectral representation of Shinozuka &
// Jan, J. Sound Vib. 25 (1972) 111-128; for roads: D. Cebon, Handbook of Vehicle-Road
// Interaction, 1999; J.G.S. da Silva, Computers & Structures 82 (2004) 871-881;
// M. Agostinacchio, D. Ciampa, S. Olita, European Transport Research Review 6 (2014) 267-275):
//   h_left(x)  = sum_i A_i cos(2 pi n_i x + phi_i)
//   h_right(x) = sum_i A_i cos(2 pi n_i x + phi_i + delta_i)
// Frequencies: harmonics of the profile length L, n_i = m_i / L with integers
//   m_i = m_lo + i*j,  m_lo = ceil(n_min L),  m_hi = floor(n_max L),  i = 0 .. K-1,
// so the profile is exactly periodic over L (RoadProfile::Extension::kPeriodic) and a long run
// can loop over it. The stride j is 1 (every harmonic, dn = 1/L) unless num_waves caps the
// count: j = ceil(H / num_waves), H = m_hi - m_lo + 1, giving K = ceil(H / j) <= num_waves
// waves spaced dn = j/L.
// Amplitudes: each wave carries the PSD integrated over its own frequency cell,
//   A_i = sqrt(2 * integral_{e_i}^{e_i+1} G_d(n) dn),  e_0 = n_min,  e_K = n_max,
//   e_i = (n_i-1 + n_i) / 2 otherwise,
// which equals the textbook A_i = sqrt(2 G_d(n_i) dn) to second order in dn/n_i (for w = 2
// the ratio of the two A_i^2 is 1 / (1 - (dn/(2 n_i))^2): 1 + 1e-4 at n = 0.05 cycles/m for
// L = 1000 m) and makes the profile's variance over a period exactly the integral of G_d over
// [n_min, n_max] (for w = 2: G_d(n0) n0^2 (1/n_min - 1/n_max); class A with the default band:
// sigma = 3.806 mm).
// Phases: phi_i = 2 pi U, uniform on [0, 2 pi), and delta_i = beta (2 U' - 1), uniform on
// [-beta, beta], with U, U' = (u >> 11) * 2^-53 from consecutive raw 64-bit outputs u of
// std::mt19937_64(seed) (two per wave, in order of increasing frequency; no std::
// distribution, so the phases are identical with every standard library). The left track
// does not depend on the coherence.
// Two-track coherence c in [0, 1]: beta solves sin(beta)/beta = c. Each track keeps the
// amplitudes A_i, so each track's PSD is exactly G_d whatever c is; the ensemble-mean
// coherency between the tracks is E[exp(i delta)] = sin(beta)/beta = c at every frequency
// (real, constant), the magnitude-squared coherence is c^2 and the expected correlation
// coefficient of the two tracks is c. c = 1 gives identical tracks (beta = 0); c = 0 gives
// delta uniform on the whole circle, hence independent phases (independent tracks).
// Sampling: N = L/dx samples x_k = k dx, evaluated exactly as
//   h_k = sum_i a_i C[(m_i k) mod N] - b_i S[(m_i k) mod N],  a_i = A_i cos(phi_i),
//   b_i = A_i sin(phi_i),  C[r] = cos(2 pi r/N),  S[r] = sin(2 pi r/N)
// (one table, integer phase index, no accumulated round-off); cost O(N K), no sin/cos per
// sample (measured: about 0.1 s for the default 1 km at 0.05 m with 2820 waves, both tracks).
// Long profiles: the same sum is an inverse DFT, h_k = Re sum_m X[m] exp(2 pi i m k / N) with
// X[m_i] = A_i exp(i phi_i), evaluated by one FFT per track (Eigen's kissfft, any N, O(N log N)).
// Method kAuto (the default) takes the direct sum while N K <= kIso8608DirectWork (every
// profile up to about 4.2 km at 0.05 m, N K = 56 L^2 with L in m: those realisations are
// byte-identical to earlier versions) and the FFT above it where that is cheaper (N without a
// large prime factor); the two agree to rounding (under 1e-11 of sigma, tested).
// Between samples the profile is linear (RoadProfile). Requires dx < 1/(2 n_max).
//
// Assumptions: stationary Gaussian-like road (the sum of many cosines), the ISO fit with
// constant waviness over the band; the spectrum is zero outside [n_min, n_max]; the two tracks
// have the same PSD and a frequency-independent coherence (real roads lose coherence at short
// wavelengths: use c as a band average).
//
// Validated against (road/test/iso8608_test.cc): the one-sided periodogram of the generated
// profile (a DFT over one period at the harmonics m/L), averaged over four seeds and both
// tracks and then in 1/3-octave bands over 0.05-2 cycles/m, within 10 % of the class PSD for
// classes A, C and H (observed: 0.008 % in the worst band, the cell-average effect above; at
// exact harmonics the periodogram does not depend on the phases, so it checks the amplitudes,
// not the randomness); the variance equals the analytic band integral to 1e-9 relative
// (observed about 1e-14); the RMS values of iso8608.md (A 3.8 mm ... H 487 mm); the coherence
// construction (identical tracks for c = 1; sample correlation and per-frequency coherency
// c for c = 0, 0.3, 0.5, 0.7, 0.8).

#include <cstdint>
#include <string_view>
#include <vector>

#include "tirewear/road/road_profile.h"

namespace tirewear::road {

/// How the cosine sum is evaluated (file comment): both give the same profile to rounding.
enum class Iso8608Method { kAuto, kDirect, kFft };

/// kAuto's bound on N K (multiply-adds per track) for the direct sum: 1e9 (about 1 s).
inline constexpr double kIso8608DirectWork = 1e9;

/// ISO 8608 road classes, A (very good) to H (very poor).
enum class RoadClass { kA, kB, kC, kD, kE, kF, kG, kH };

/// n0 [cycles/m]: the reference spatial frequency of the ISO 8608 fit.
inline constexpr double kIso8608ReferenceFrequency = 0.1;

/// "A".."H" (or "a".."h"). Throws std::invalid_argument "road class must be one of A-H, got
/// 'K'" for anything else.
RoadClass ParseRoadClass(std::string_view text);
/// 'A'..'H'.
char RoadClassLetter(RoadClass road_class);
/// G_d(n0) [m^3]: the class's geometric mean, 16e-6 * 4^k (k = 0 for A).
double RoadClassPsd(RoadClass road_class);
/// G_d(n) = G_d(n0) (n/n0)^(-w) [m^3] at n [cycles/m] > 0, with the class centre G_d(n0).
double Iso8608Psd(RoadClass road_class, double n, double waviness = 2.0);

struct Iso8608Params {
  RoadClass road_class = RoadClass::kA;
  double length = 1000.0;  ///< L [m], > 0: the period; an integer multiple of step
  double step = 0.05;      ///< dx [m], > 0, < 1/(2 n_max) (Nyquist)
  double n_min = 0.011;    ///< lower band edge [cycles/m], > 0 (ISO 8608: 0.011)
  double n_max = 2.83;     ///< upper band edge [cycles/m], > n_min (ISO 8608: 2.83)
  int num_waves = 0;       ///< K_max, >= 0: 0 = every harmonic m/L in the band
  std::uint64_t seed = 1;  ///< seed of std::mt19937_64 for the phases
  double coherence = 0.0;  ///< c in [0, 1]: 0 independent tracks, 1 identical
  double waviness = 2.0;   ///< w [-] in [0, 5] (ISO 8608: 2)
  Iso8608Method method = Iso8608Method::kAuto;  ///< direct sum or FFT (same profile)

  /// Throws std::invalid_argument "iso8608.<field> must be <range>, got <value>".
  void Validate() const;
  int NumSamples() const;  ///< N = L/dx (after Validate)
  /// sigma^2 = integral_{n_min}^{n_max} G_d(n) dn [m^2]: the variance of every generated track.
  double Variance() const;
};

/// One cosine of the synthesis (see the file comment).
struct Iso8608Wave {
  std::int64_t harmonic = 0;  ///< m_i: n_i = m_i / L
  double frequency = 0.0;     ///< n_i [cycles/m]
  double amplitude = 0.0;     ///< A_i [m]
  double phase_left = 0.0;    ///< phi_i [rad] in [0, 2 pi)
  double phase_right = 0.0;   ///< phi_i + delta_i [rad]
};

/// The K waves, in order of increasing frequency. Validates the parameters.
std::vector<Iso8608Wave> Iso8608Waves(const Iso8608Params& params);

/// The sum of the prime factors of n (with multiplicity): the FFT's work per sample.
std::int64_t Iso8608FftWork(std::int64_t n);

/// Smallest m >= n whose prime factors are 2, 3 and 5 only (a length for a fast FFT).
std::int64_t Iso8608SmoothCount(std::int64_t n);

/// Whether GenerateIso8608 takes the FFT for these parameters and K waves: kAuto does where
/// N K > kIso8608DirectWork and the FFT's work (N Iso8608FftWork(N)) is below N K.
bool Iso8608UsesFft(const Iso8608Params& params, std::size_t num_waves);

/// The sampled two-track profile: N samples per track from x = 0, step L/N, periodic over L;
/// source "ISO 8608 class C (seed 42)". Validates the parameters. Bit-identical for equal
/// parameters.
RoadProfile GenerateIso8608(const Iso8608Params& params);

}  // namespace tirewear::road
