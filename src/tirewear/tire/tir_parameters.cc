#include "tirewear/tire/tir_parameters.h"

#include <array>

namespace tirewear::tire {

double TirDefault(std::string_view key) {
  // The scaling factors of MF 5.2 / 6.1 / 6.2 ([SCALING_COEFFICIENTS]); all 1 by default
  // (Pacejka, Tire and Vehicle Dynamics, 3rd ed., sec. 4.3.2). LMUV (speed decay of
  // friction) is the exception: its default 0 switches the decay off.
  static constexpr std::array<std::string_view, 36> kScaling = {
      "LFZO", "LCX",   "LMUX", "LEX",  "LKX",  "LHX",  "LVX",  "LCY",   "LMUY",
      "LEY",  "LKY",   "LKYC", "LKZC", "LHY",  "LVY",  "LTR",  "LRES",  "LXAL",
      "LYKA", "LVYKA", "LS",   "LMX",  "LVMX", "LMY",  "LMP",  "LSGKP", "LSGAL",
      "LGAX", "LGAY",  "LGAZ", "LGYR", "LCZ",  "LKYG", "LKZG", "LSGKA", "LSGAA"};
  for (std::string_view s : kScaling) {
    if (s == key) return 1.0;
  }
  return 0.0;
}

double TirParameters::Get(std::string_view key) const {
  const auto it = values.find(key);
  return it != values.end() ? it->second : TirDefault(key);
}

}  // namespace tirewear::tire
