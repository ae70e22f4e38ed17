#include "tirewear/wear/emissions.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace tirewear::wear {

namespace {

struct VehicleName {
  EmepVehicle kind;
  std::string_view name;
};
constexpr VehicleName kVehicleNames[] = {
    {EmepVehicle::kPassengerCar, "passenger_car"},
    {EmepVehicle::kLightDutyTruck, "light_duty_truck"},
    {EmepVehicle::kTwoWheeler, "two_wheeler"},
    {EmepVehicle::kHeavyDuty, "heavy_duty"},
};

}  // namespace

EmepVehicle ParseEmepVehicle(std::string_view name) {
  for (const VehicleName& v : kVehicleNames) {
    if (v.name == name) return v.kind;
  }
  throw std::invalid_argument(
      fmt::format("expected one of passenger_car, light_duty_truck, two_wheeler, heavy_duty, "
                  "got '{}'",
                  name));
}

std::string_view EmepVehicleName(EmepVehicle v) {
  for (const VehicleName& n : kVehicleNames) {
    if (n.kind == v) return n.name;
  }
  return "passenger_car";
}

double EmepCategoryTsp(EmepVehicle v) {
  switch (v) {
    case EmepVehicle::kLightDutyTruck:
      return kEmepTspLightDutyTruck;
    case EmepVehicle::kTwoWheeler:
      return kEmepTspTwoWheeler;
    case EmepVehicle::kPassengerCar:
    case EmepVehicle::kHeavyDuty:
      break;
  }
  return kEmepTspPassengerCar;
}

double EmepSpeedCorrection(double v) {
  if (!std::isfinite(v) || v < 0) {
    throw std::invalid_argument(
        fmt::format("EMEP speed correction: expected a mean speed >= 0 km/h, got {}", v));
  }
  if (v < 40.0) return 1.39;
  if (v <= 90.0) return -0.00974 * v + 1.78;
  return 0.902;
}

double EmepLoadCorrection(double load_factor) { return 1.41 + 1.38 * load_factor; }

double EmepTspFactor(const EmissionParams& p) {
  if (p.vehicle == EmepVehicle::kHeavyDuty) {
    return 0.5 * p.axles * EmepLoadCorrection(p.load_factor) * p.tsp_factor;
  }
  return p.tsp_factor;
}

double EmepTspEmission(const EmissionParams& p, double mean_speed_kmh) {
  return EmepTspFactor(p) * EmepSpeedCorrection(mean_speed_kmh);
}

ParticleMass ParticlesOfTsp(const EmissionParams& p, double tsp) {
  ParticleMass m;
  m.airborne = tsp;
  m.pm10 = p.pm10_fraction * tsp;
  m.pm2_5 = p.pm2_5_fraction * tsp;
  m.pm1 = p.pm1_fraction * tsp;
  m.pm0_1 = p.pm0_1_fraction * tsp;
  return m;
}

ParticleMass ParticlesOf(const EmissionParams& p, double abraded) {
  return ParticlesOfTsp(p, p.airborne_fraction * abraded);
}

std::string CheckEmissionParams(const EmissionParams& p) {
  const auto fraction = [](std::string_view name, double v) -> std::string {
    if (std::isfinite(v) && v >= 0.0 && v <= 1.0) return "";
    return fmt::format("{}: expected a value in [0, 1], got {}", name, v);
  };
  for (const auto& [name, v] :
       {std::pair<std::string_view, double>{"airborne_fraction", p.airborne_fraction},
        {"pm10_fraction", p.pm10_fraction},
        {"pm2_5_fraction", p.pm2_5_fraction},
        {"pm1_fraction", p.pm1_fraction},
        {"pm0_1_fraction", p.pm0_1_fraction},
        {"load_factor", p.load_factor}}) {
    std::string e = fraction(name, v);
    if (!e.empty()) return e;
  }
  if (!(p.pm0_1_fraction <= p.pm1_fraction && p.pm1_fraction <= p.pm2_5_fraction &&
        p.pm2_5_fraction <= p.pm10_fraction)) {
    return fmt::format(
        "pm10_fraction: expected pm0_1 <= pm1 <= pm2_5 <= pm10 (each size class holds the finer "
        "ones), got {}, {}, {}, {}",
        p.pm0_1_fraction, p.pm1_fraction, p.pm2_5_fraction, p.pm10_fraction);
  }
  if (!(std::isfinite(p.tsp_factor) && p.tsp_factor >= 0.0)) {
    return fmt::format("tsp_factor_mg_per_km: expected a value >= 0, got {}", p.tsp_factor);
  }
  if (p.axles < 1 || p.axles > 20) {
    return fmt::format("axles: expected an integer in [1, 20], got {}", p.axles);
  }
  return "";
}

}  // namespace tirewear::wear
