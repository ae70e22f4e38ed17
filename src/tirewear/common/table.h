#pragma once
// One-dimensional interpolation tables: piecewise linear or monotone cubic (PCHIP,
// Fritsch & Carlson, SIAM J. Numer. Anal. 17(2), 1980; the Fritsch-Butland harmonic-mean
// slopes as in Moler, "Numerical Computing with MATLAB", section 3.4). PCHIP never overshoots
// the data: between two samples the interpolant stays within their range, and it is monotone
// wherever the data are. Outside [x_front, x_back] the end values are held (no extrapolation).
//
// Validated against: hand-computed values (common/test/table_test.cc).

#include <string>
#include <vector>

namespace tirewear::common {

enum class Interpolation { kLinear, kPchip };

class Table1D {
 public:
  /// Builds a table. Throws std::invalid_argument naming `name` when x and y differ in size,
  /// hold fewer than two samples, contain a non-finite value, or x is not strictly increasing.
  Table1D(std::vector<double> x, std::vector<double> y,
          Interpolation method = Interpolation::kLinear, std::string name = "table");

  /// Interpolated value at x (end values held outside the range).
  double operator()(double x) const;
  /// dy/dx of the interpolant at x (0 outside the range).
  double Derivative(double x) const;
  /// How far x lies outside [x_front, x_back], where operator() holds an end value: x - x_back
  /// above the range (> 0), x - x_front below it (< 0), 0 inside or at an end. Runs report
  /// these as the warning table_held_at_end (docs/warnings.md).
  double OutsideBy(double x) const {
    if (x > x_.back()) return x - x_.back();
    if (x < x_.front()) return x - x_.front();
    return 0.0;
  }

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  Interpolation method() const { return method_; }
  const std::string& name() const { return name_; }

 private:
  std::size_t Segment(double x) const;  // i with x_[i] <= x < x_[i+1]

  std::vector<double> x_;      ///< abscissae (n), strictly increasing
  std::vector<double> y_;      ///< ordinates (n)
  std::vector<double> slope_;  ///< PCHIP node derivatives (n); empty when linear
  Interpolation method_;
  std::string name_;
};

}  // namespace tirewear::common
