#pragma once
// Tread rubber: Shore A hardness against temperature and the Gent modulus
// (docs/model_reference.md, tread rubber).
//
//   H(T)  from a table (T, Shore A), PCHIP by default (monotone, no overshoot)
//   E[MPa] = 0.0981 (56 + 7.62336 S) / (0.137505 (254 - 2.54 S))   (Gent, Rubber Chem.
//            Technol. 31, 1958; valid for 0 < S < 100)
//   G = E / 3 (incompressible rubber)
// Temperatures are in K.
//
// Validated against: hand-computed Gent values and table values (tire/test/rubber_test.cc).

#include <vector>

#include "tirewear/common/table.h"

namespace tirewear::tire {

/// Young's modulus [Pa] from Shore A hardness S in (0, 100) (Gent). Throws
/// std::invalid_argument outside (0, 100).
double GentYoungsModulus(double shore_a);

struct RubberParams {
  std::vector<double> hardness_temperature;  ///< table abscissa T [K], strictly increasing
  std::vector<double> hardness_shore_a;      ///< table ordinate H [Shore A], in (0, 100)
  common::Interpolation interpolation = common::Interpolation::kPchip;
  void Validate() const;  ///< throws std::invalid_argument naming the field
};

class Rubber {
 public:
  explicit Rubber(const RubberParams& params);     ///< validates
  double Hardness(double temperature) const;       ///< H [Shore A] at T [K]
  double YoungsModulus(double temperature) const;  ///< E [Pa] at T [K]
  double ShearModulus(double temperature) const;   ///< G = E/3 [Pa] at T [K]
  /// The hardness table H(T) (its range tells where the end values are held).
  const common::Table1D& hardness_table() const { return hardness_; }

 private:
  common::Table1D hardness_;
};

}  // namespace tirewear::tire
