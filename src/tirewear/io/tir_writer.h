#pragma once
// Writer of Magic Formula 6.1 tyre property files (.tir), the inverse of io/tir_file.h.
//
// Layout: the sections and key order of the TNO MF-Tyre 6.1 property file as the MFeval sample
// file and the ADAMS/CarMaker/MF-Tyre tools exchange it ([MDI_HEADER], [UNITS], [MODEL],
// [DIMENSION], [OPERATING_CONDITIONS], [INERTIA], [VERTICAL], [STRUCTURAL], [CONTACT_PATCH],
// the range sections, [SCALING_COEFFICIENTS], [LONGITUDINAL_COEFFICIENTS],
// [OVERTURNING_COEFFICIENTS], [LATERAL_COEFFICIENTS], [ROLLING_COEFFICIENTS],
// [ALIGNING_COEFFICIENTS]); `KEY = value $comment` lines; the values in SI ([UNITS] meter,
// newton, radians, kg, second). A key is written where the parameters give it (Has), and the
// scaling factors always (1 where not given); a key left out reads back as the same default
// (TirParameters::Get), and a section with no key is left out. Numbers are written in the shortest
// form that reads back to the same double (fmt's default), so ParseTir(WriteTir(p)) gives p's
// values exactly. Turn slip ([TURNSLIP_COEFFICIENTS]) is not written: a file without it has
// no turn-slip terms (use mode xx1).

#include <string>
#include <vector>

#include "tirewear/tire/tir_parameters.h"

namespace tirewear::io {

/// The .tir text of `p` (its values in SI, as ParseTir stores them). `header` lines are written
/// first as `$` comments (provenance, fit errors). FITTYP is written as p.fittyp (61 where 0).
/// Throws std::invalid_argument for a numeric key the layout does not hold (it would be lost)
/// and for a non-finite value.
std::string WriteTir(const tire::TirParameters& p, const std::vector<std::string>& header);

}  // namespace tirewear::io
