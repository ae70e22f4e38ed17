#include "tirewear/io/tir_writer.h"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string_view>

namespace tirewear::io {
namespace {

struct Key {
  std::string_view name;
  std::string_view comment;
};
struct Section {
  std::string_view name;
  std::vector<Key> keys;
};

// The MF 6.1 layout (TNO MF-Tyre 6.1 key names; Pacejka, Tire and Vehicle Dynamics, 3rd ed.,
// sec. 4.3.2, and Besselink, Schmeitz and Pacejka, Vehicle System Dynamics 48 (2010) for the
// pressure, contact-patch and structural keys). [MDI_HEADER], [UNITS] and the text keys of
// [MODEL] are written apart (WriteTir).
const std::vector<Section>& Layout() {
  static const std::vector<Section> kLayout = {
      {"MODEL",
       {{"FITTYP", "Magic Formula version number"},
        {"LONGVL", "Nominal speed"},
        {"VXLOW", "Lower boundary of slip calculation"},
        {"ROAD_INCREMENT", "Increment in road sampling"},
        {"ROAD_DIRECTION", "Direction of travelled distance"}}},
      {"DIMENSION",
       {{"UNLOADED_RADIUS", "Free tyre radius"},
        {"WIDTH", "Nominal section width of the tyre"},
        {"ASPECT_RATIO", "Nominal aspect ratio"},
        {"RIM_RADIUS", "Nominal rim radius"},
        {"RIM_WIDTH", "Rim width"}}},
      {"OPERATING_CONDITIONS",
       {{"INFLPRES", "Tyre inflation pressure"}, {"NOMPRES", "Nominal tyre inflation pressure"}}},
      {"INERTIA",
       {{"MASS", "Tyre mass"},
        {"IXX", "Tyre diametral moment of inertia"},
        {"IYY", "Tyre polar moment of inertia"},
        {"BELT_MASS", "Belt mass"},
        {"BELT_IXX", "Belt diametral moment of inertia"},
        {"BELT_IYY", "Belt polar moment of inertia"},
        {"GRAVITY", "Gravity acting on belt in Z direction"}}},
      {"VERTICAL",
       {{"FNOMIN", "Nominal wheel load"},
        {"VERTICAL_STIFFNESS", "Tyre vertical stiffness"},
        {"VERTICAL_DAMPING", "Tyre vertical damping"},
        {"BREFF", "Low load stiffness effective rolling radius"},
        {"DREFF", "Peak value of effective rolling radius"},
        {"FREFF", "High load stiffness effective rolling radius"},
        {"Q_RE0", "Ratio of free tyre radius with nominal tyre radius"},
        {"Q_V1", "Tyre radius increase with speed"},
        {"Q_V2", "Vertical stiffness increase with speed"},
        {"Q_FZ2", "Quadratic term in load vs. deflection"},
        {"Q_FCX", "Longitudinal force influence on vertical stiffness"},
        {"Q_FCY", "Lateral force influence on vertical stiffness"},
        {"PFZ1", "Pressure effect on vertical stiffness"},
        {"BOTTOM_OFFST", "Distance to rim when bottoming starts to occur"},
        {"BOTTOM_STIFF", "Vertical stiffness of bottomed tyre"}}},
      {"STRUCTURAL",
       {{"LONGITUDINAL_STIFFNESS", "Tyre overall longitudinal stiffness"},
        {"LATERAL_STIFFNESS", "Tyre overall lateral stiffness"},
        {"PCFX1", "Longitudinal stiffness deflection dependency, linear"},
        {"PCFX2", "Longitudinal stiffness deflection dependency, quadratic"},
        {"PCFX3", "Longitudinal stiffness pressure dependency"},
        {"PCFY1", "Lateral stiffness deflection dependency, linear"},
        {"PCFY2", "Lateral stiffness deflection dependency, quadratic"},
        {"PCFY3", "Lateral stiffness pressure dependency"}}},
      {"CONTACT_PATCH",
       {{"Q_RA1", "Square root term in contact length equation"},
        {"Q_RA2", "Linear term in contact length equation"},
        {"Q_RB1", "Root term in contact width equation"},
        {"Q_RB2", "Linear term in contact width equation"}}},
      {"INFLATION_PRESSURE_RANGE",
       {{"PRESMIN", "Minimum valid tyre inflation pressure"},
        {"PRESMAX", "Maximum valid tyre inflation pressure"}}},
      {"VERTICAL_FORCE_RANGE",
       {{"FZMIN", "Minimum allowed wheel load"}, {"FZMAX", "Maximum allowed wheel load"}}},
      {"LONG_SLIP_RANGE",
       {{"KPUMIN", "Minimum valid wheel slip"}, {"KPUMAX", "Maximum valid wheel slip"}}},
      {"SLIP_ANGLE_RANGE",
       {{"ALPMIN", "Minimum valid slip angle"}, {"ALPMAX", "Maximum valid slip angle"}}},
      {"INCLINATION_ANGLE_RANGE",
       {{"CAMMIN", "Minimum valid camber angle"}, {"CAMMAX", "Maximum valid camber angle"}}},
      {"SCALING_COEFFICIENTS",
       {{"LFZO", "Scale factor of nominal (rated) load"},
        {"LCX", "Scale factor of Fx shape factor"},
        {"LMUX", "Scale factor of Fx peak friction coefficient"},
        {"LEX", "Scale factor of Fx curvature factor"},
        {"LKX", "Scale factor of Fx slip stiffness"},
        {"LHX", "Scale factor of Fx horizontal shift"},
        {"LVX", "Scale factor of Fx vertical shift"},
        {"LCY", "Scale factor of Fy shape factor"},
        {"LMUY", "Scale factor of Fy peak friction coefficient"},
        {"LEY", "Scale factor of Fy curvature factor"},
        {"LKY", "Scale factor of Fy cornering stiffness"},
        {"LHY", "Scale factor of Fy horizontal shift"},
        {"LVY", "Scale factor of Fy vertical shift"},
        {"LTR", "Scale factor of peak of pneumatic trail"},
        {"LRES", "Scale factor for offset of residual torque"},
        {"LXAL", "Scale factor of alpha influence on Fx"},
        {"LYKA", "Scale factor of kappa influence on Fy"},
        {"LVYKA", "Scale factor of kappa induced Fy"},
        {"LS", "Scale factor of moment arm of Fx"},
        {"LKYC", "Scale factor of camber force stiffness"},
        {"LKZC", "Scale factor of camber torque stiffness"},
        {"LMUV", "Scale factor with slip speed decaying friction"},
        {"LVMX", "Scale factor of Mx vertical shift"},
        {"LMX", "Scale factor of overturning couple"},
        {"LMY", "Scale factor of rolling resistance torque"},
        {"LMP", "Scale factor of parking moment"}}},
      {"LONGITUDINAL_COEFFICIENTS",
       {{"PCX1", "Shape factor Cfx for longitudinal force"},
        {"PDX1", "Longitudinal friction Mux at Fznom"},
        {"PDX2", "Variation of friction Mux with load"},
        {"PDX3", "Variation of friction Mux with camber squared"},
        {"PEX1", "Longitudinal curvature Efx at Fznom"},
        {"PEX2", "Variation of curvature Efx with load"},
        {"PEX3", "Variation of curvature Efx with load squared"},
        {"PEX4", "Factor in curvature Efx while driving"},
        {"PKX1", "Longitudinal slip stiffness Kfx/Fz at Fznom"},
        {"PKX2", "Variation of slip stiffness Kfx/Fz with load"},
        {"PKX3", "Exponent in slip stiffness Kfx/Fz with load"},
        {"PHX1", "Horizontal shift Shx at Fznom"},
        {"PHX2", "Variation of shift Shx with load"},
        {"PVX1", "Vertical shift Svx/Fz at Fznom"},
        {"PVX2", "Variation of shift Svx/Fz with load"},
        {"PPX1", "Linear influence of inflation pressure on longitudinal slip stiffness"},
        {"PPX2", "Quadratic influence of inflation pressure on longitudinal slip stiffness"},
        {"PPX3", "Linear influence of inflation pressure on peak longitudinal friction"},
        {"PPX4", "Quadratic influence of inflation pressure on peak longitudinal friction"},
        {"RBX1", "Slope factor for combined slip Fx reduction"},
        {"RBX2", "Variation of slope Fx reduction with kappa"},
        {"RBX3", "Influence of camber on stiffness for Fx combined"},
        {"RCX1", "Shape factor for combined slip Fx reduction"},
        {"REX1", "Curvature factor of combined Fx"},
        {"REX2", "Curvature factor of combined Fx with load"},
        {"RHX1", "Shift factor for combined slip Fx reduction"}}},
      {"OVERTURNING_COEFFICIENTS",
       {{"QSX1", "Vertical shift of overturning moment"},
        {"QSX2", "Camber induced overturning couple"},
        {"QSX3", "Fy induced overturning couple"},
        {"QSX4", "Mixed load lateral force and camber on Mx"},
        {"QSX5", "Load effect on Mx with lateral force and camber"},
        {"QSX6", "B-factor of load with Mx"},
        {"QSX7", "Camber with load on Mx"},
        {"QSX8", "Lateral force with load on Mx"},
        {"QSX9", "B-factor of lateral force with load on Mx"},
        {"QSX10", "Vertical force with camber on Mx"},
        {"QSX11", "B-factor of vertical force with camber on Mx"},
        {"QSX12", "Camber squared induced overturning moment"},
        {"QSX13", "Lateral force induced overturning moment"},
        {"QSX14", "Lateral force induced overturning moment with camber"},
        {"PPMX1", "Influence of inflation pressure on overturning moment"}}},
      {"LATERAL_COEFFICIENTS",
       {{"PCY1", "Shape factor Cfy for lateral forces"},
        {"PDY1", "Lateral friction Muy"},
        {"PDY2", "Variation of friction Muy with load"},
        {"PDY3", "Variation of friction Muy with squared camber"},
        {"PEY1", "Lateral curvature Efy at Fznom"},
        {"PEY2", "Variation of curvature Efy with load"},
        {"PEY3", "Zero order camber dependency of curvature Efy"},
        {"PEY4", "Variation of curvature Efy with camber"},
        {"PEY5", "Variation of curvature Efy with camber squared"},
        {"PKY1", "Maximum value of stiffness Kfy/Fznom"},
        {"PKY2", "Load at which Kfy reaches maximum value"},
        {"PKY3", "Variation of Kfy/Fznom with camber"},
        {"PKY4", "Curvature of stiffness Kfy"},
        {"PKY5", "Peak stiffness variation with camber squared"},
        {"PKY6", "Fy camber stiffness factor"},
        {"PKY7", "Vertical load dependency of camber stiffness"},
        {"PHY1", "Horizontal shift Shy at Fznom"},
        {"PHY2", "Variation of shift Shy with load"},
        {"PVY1", "Vertical shift in Svy/Fz at Fznom"},
        {"PVY2", "Variation of shift Svy/Fz with load"},
        {"PVY3", "Variation of shift Svy/Fz with camber"},
        {"PVY4", "Variation of shift Svy/Fz with camber and load"},
        {"PPY1", "Influence of inflation pressure on cornering stiffness"},
        {"PPY2", "Influence of inflation pressure on dependency of nominal tyre load"},
        {"PPY3", "Linear influence of inflation pressure on lateral peak friction"},
        {"PPY4", "Quadratic influence of inflation pressure on lateral peak friction"},
        {"PPY5", "Influence of inflation pressure on camber stiffness"},
        {"RBY1", "Slope factor for combined Fy reduction"},
        {"RBY2", "Variation of slope Fy reduction with alpha"},
        {"RBY3", "Shift term for alpha in slope Fy reduction"},
        {"RBY4", "Influence of camber on stiffness of Fy combined"},
        {"RCY1", "Shape factor for combined Fy reduction"},
        {"REY1", "Curvature factor of combined Fy"},
        {"REY2", "Curvature factor of combined Fy with load"},
        {"RHY1", "Shift factor for combined Fy reduction"},
        {"RHY2", "Shift factor for combined Fy reduction with load"},
        {"RVY1", "Kappa induced side force Svyk/Muy*Fz at Fznom"},
        {"RVY2", "Variation of Svyk/Muy*Fz with load"},
        {"RVY3", "Variation of Svyk/Muy*Fz with camber"},
        {"RVY4", "Variation of Svyk/Muy*Fz with alpha"},
        {"RVY5", "Variation of Svyk/Muy*Fz with kappa"},
        {"RVY6", "Variation of Svyk/Muy*Fz with atan(kappa)"}}},
      {"ROLLING_COEFFICIENTS",
       {{"QSY1", "Rolling resistance torque coefficient"},
        {"QSY2", "Rolling resistance torque depending on Fx"},
        {"QSY3", "Rolling resistance torque depending on speed"},
        {"QSY4", "Rolling resistance torque depending on speed ^4"},
        {"QSY5", "Rolling resistance torque depending on camber squared"},
        {"QSY6", "Rolling resistance torque depending on load and camber squared"},
        {"QSY7", "Rolling resistance torque coefficient load dependency"},
        {"QSY8", "Rolling resistance torque coefficient pressure dependency"}}},
      {"ALIGNING_COEFFICIENTS",
       {{"QBZ1", "Trail slope factor for trail Bpt at Fznom"},
        {"QBZ2", "Variation of slope Bpt with load"},
        {"QBZ3", "Variation of slope Bpt with load squared"},
        {"QBZ4", "Variation of slope Bpt with camber"},
        {"QBZ5", "Variation of slope Bpt with absolute camber"},
        {"QBZ9", "Factor for scaling factors of slope factor Br of Mzr"},
        {"QBZ10", "Factor for dimensionless cornering stiffness of Br of Mzr"},
        {"QCZ1", "Shape factor Cpt for pneumatic trail"},
        {"QDZ1", "Peak trail Dpt = Dpt*(Fz/Fznom*R0)"},
        {"QDZ2", "Variation of peak Dpt with load"},
        {"QDZ3", "Variation of peak Dpt with camber"},
        {"QDZ4", "Variation of peak Dpt with camber squared"},
        {"QDZ6", "Peak residual torque Dmr = Dmr/(Fz*R0)"},
        {"QDZ7", "Variation of peak factor Dmr with load"},
        {"QDZ8", "Variation of peak factor Dmr with camber"},
        {"QDZ9", "Variation of peak factor Dmr with camber and load"},
        {"QDZ10", "Variation of peak factor Dmr with camber squared"},
        {"QDZ11", "Variation of Dmr with camber squared and load"},
        {"QEZ1", "Trail curvature Ept at Fznom"},
        {"QEZ2", "Variation of curvature Ept with load"},
        {"QEZ3", "Variation of curvature Ept with load squared"},
        {"QEZ4", "Variation of curvature Ept with sign of Alpha-t"},
        {"QEZ5", "Variation of Ept with camber and sign Alpha-t"},
        {"QHZ1", "Trail horizontal shift Sht at Fznom"},
        {"QHZ2", "Variation of shift Sht with load"},
        {"QHZ3", "Variation of shift Sht with camber"},
        {"QHZ4", "Variation of shift Sht with camber and load"},
        {"PPZ1", "Effect of inflation pressure on length of pneumatic trail"},
        {"PPZ2", "Influence of inflation pressure on residual aligning torque"},
        {"SSZ1", "Nominal value of s/R0: effect of Fx on Mz"},
        {"SSZ2", "Variation of distance s/R0 with Fy/Fznom"},
        {"SSZ3", "Variation of distance s/R0 with camber"},
        {"SSZ4", "Variation of distance s/R0 with load and camber"}}},
  };
  return kLayout;
}

std::string Line(std::string_view key, std::string_view value, std::string_view comment) {
  std::string s = fmt::format("{:<24} = {:<20}", key, value);
  if (!comment.empty()) s += fmt::format(" ${}", comment);
  // No trailing blanks (a value without comment is padded otherwise).
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s + "\n";
}

std::string Quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

std::string Number(std::string_view key, double v) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument("WriteTir: " + std::string(key) + " is not finite");
  }
  if (v == 0.0) v = 0.0;  // no "-0"
  return fmt::format("{}", v);
}

std::string Rule(std::string_view name) {
  const std::string dashes(std::size_t{70} - std::min<std::size_t>(name.size(), 60), '-');
  return "$" + dashes + std::string(name) + "\n";
}

}  // namespace

std::string WriteTir(const tire::TirParameters& p, const std::vector<std::string>& header) {
  std::set<std::string, std::less<>> known = {"FILE_VERSION"};
  for (const Section& s : Layout()) {
    for (const Key& k : s.keys) known.emplace(k.name);
  }
  for (const auto& [key, value] : p.values) {
    (void)value;
    if (known.count(key) == 0) {
      throw std::invalid_argument("WriteTir: key " + key +
                                  " is not in the MF 6.1 layout and would be lost");
    }
  }
  std::string o;
  for (const std::string& h : header) o += "$" + (h.empty() ? std::string() : " " + h) + "\n";
  o += Rule("MDI_header");
  o += "[MDI_HEADER]\n";
  o += Line("FILE_TYPE", Quoted("tir"), "");
  o += Line("FILE_VERSION", "3", "");
  o += Line("FILE_FORMAT", Quoted("ASCII"), "");
  o += Rule("Units");
  o += "[UNITS]\n";
  o += Line("LENGTH", Quoted("meter"), "");
  o += Line("FORCE", Quoted("newton"), "");
  o += Line("ANGLE", Quoted("radians"), "");
  o += Line("MASS", Quoted("kg"), "");
  o += Line("TIME", Quoted("second"), "");
  for (const Section& s : Layout()) {
    // A key the parameters do not give is left out (a reader then applies the same default),
    // except the scaling factors, always written (1 where not given).
    const bool scaling = s.name == "SCALING_COEFFICIENTS";
    bool any = s.name == "MODEL" || scaling;
    for (const Key& k : s.keys) any = any || p.Has(k.name);
    if (!any) continue;
    std::string title(s.name);
    o += Rule(title);
    o += "[" + title + "]\n";
    if (s.name == "MODEL") {
      const auto side = p.strings.find("TYRESIDE");
      o += Line("FITTYP", Number("FITTYP", p.fittyp != 0 ? p.fittyp : 61),
                "Magic Formula version number");
      o += Line("TYRESIDE", Quoted(side != p.strings.end() ? side->second : "LEFT"), "");
      o += Line("PROPERTY_FILE_FORMAT", Quoted("USER"), "");
    }
    for (const Key& k : s.keys) {
      if (k.name == "FITTYP" || !(scaling || p.Has(k.name))) continue;
      o += Line(k.name, Number(k.name, p.Get(k.name)), k.comment);
    }
  }
  return o;
}

}  // namespace tirewear::io
