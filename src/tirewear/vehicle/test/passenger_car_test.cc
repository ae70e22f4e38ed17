// vehicle/passenger_car.h on linear tires (F_y = -C_alpha alpha with a constant C_alpha per
// wheel, F_x imposed by the test). Expected values and their sources:
//  - steady-state cornering: the bicycle model's yaw-rate gain r/delta = (u/l)/(1 + K u^2/(g l))
//    and understeer gradient K = W_f/C_f - W_r/C_r [rad], W_f, W_r the axle loads and C_f, C_r
//    the axles' cornering stiffnesses (Gillespie, "Fundamentals of Vehicle Dynamics", 1992,
//    ch. 6, eqs. 6-12 and 6-16; Wong, "Theory of Ground Vehicles", ch. 5). The four-wheel model
//    differs from the bicycle model by terms of second order in the angles and r t/u: a 0.5 %
//    tolerance on the gain at these small angles;
//  - steady lateral load transfer: the moment balance of the whole car about the roll axis and
//    the ground (header comment of passenger_car.h): sum_i Delta_i t_i = m a_y h + m_s g h'
//    phi_ss, and with roll centres at the ground and no unsprung mass Delta_i t_i =
//    (K_phi,i/K_phi)(m a_y h + m g h phi_ss) (Gillespie ch. 8, load transfer by roll stiffness);
//  - steady longitudinal load transfer: Delta F_z,f l = -m a_x h + m_s g h_s theta_ss (moment
//    balance about the rear contact, body pitched by theta_ss), a_x imposed by the test;
//  - the four loads sum to the weight m g cos(theta_g) at every step (vertical equilibrium);
//  - torque split and brake balance as set; the power limit T = P R/u (P = F V at the wheel);
//  - coast-down: m du/dt = -(f_r m g cos(theta) + 1/2 rho C_d A u^2 + m g sin(theta)) has the
//    closed form u(t) = sqrt(F0/k) tan(atan(u0 sqrt(k/F0)) - t sqrt(F0 k)/m) for F0 = f_r m g
//    cos(theta) + m g sin(theta) > 0 and k = rho C_d A/2 (separation of variables).
#include "tirewear/vehicle/passenger_car.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tirewear/common/units.h"

namespace tirewear::vehicle {
namespace {

constexpr double kG = common::kGravity;

/// The default car without aerodynamic drag (the cornering and transfer cases hold u by a
/// test-side force; drag would only move that force).
CarParams NoDrag() {
  CarParams p;
  p.drag_area = 0.0;
  p.front_camber = p.rear_camber = 0.0;
  return p;
}

struct Linear {
  double front = 60e3;  // C_alpha per front wheel [N/rad]
  double rear = 55e3;   // per rear wheel
  double C(int i) const { return i < 2 ? front : rear; }
};

/// One step on linear tires. fx: wheel-frame F_x per wheel [N]. Returns the loads at the
/// step start.
std::array<double, kCarWheels> Step(const PassengerCar& car, const Linear& tires, double dt,
                                    const CarInputs& in, const std::array<double, kCarWheels>& fx,
                                    CarState* s, CarStep* out = nullptr) {
  std::array<WheelKinematics, kCarWheels> kin{};
  car.Kinematics(*s, in, &kin);
  std::array<WheelForce, kCarWheels> f{};
  std::array<double, kCarWheels> loads{};
  for (int i = 0; i < kCarWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    f[k].fy = -tires.C(i) * kin[k].slip_angle;
    f[k].fx = fx[k];
    f[k].cornering_stiffness = tires.C(i);
    loads[k] = kin[k].load;
  }
  const CarStep st = car.Advance(dt, in, f, s);
  if (out != nullptr) *out = st;
  return loads;
}

/// Drives a steady turn at speed u0 and steer delta on linear tires: the rear wheels' F_x
/// holds u at u0 (they add F_X = -m v r - front F_x terms + m k (u0 - u)). Runs 10 s.
CarState SteadyTurn(const PassengerCar& car, const Linear& tires, double u0, double delta,
                    std::array<double, kCarWheels>* loads) {
  CarState s;
  s.u = u0;
  const double dt = 0.005, m = car.params().mass;
  const CarInputs in{delta, 0.0};
  for (int n = 0; n < 2000; ++n) {
    std::array<WheelKinematics, kCarWheels> kin{};
    car.Kinematics(s, in, &kin);
    // Along-body-x part of the front side forces: -F_y sin(heading).
    double front_x = 0.0;
    for (int i = 0; i < 2; ++i) {
      const auto k = static_cast<std::size_t>(i);
      front_x += tires.C(i) * kin[k].slip_angle * std::sin(kin[k].heading);
    }
    const double need = -m * s.v * s.r + m * 5.0 * (u0 - s.u) - front_x;
    *loads = Step(car, tires, dt, in, {0.0, 0.0, 0.5 * need, 0.5 * need}, &s);
  }
  return s;
}

TEST(PassengerCarUnit, SteadyCorneringMatchesTheBicycleModelYawGainAndUndersteerGradient) {
  const PassengerCar car(NoDrag());
  const CarParams& p = car.params();
  const Linear tires;
  const double l = p.wheelbase;
  const std::array<double, kCarWheels> w0 = car.StaticLoads();
  const double wf = w0[0] + w0[1], wr = w0[2] + w0[3];
  const double k_us = wf / (2 * tires.front) - wr / (2 * tires.rear);  // [rad] (Gillespie 6-16)
  ASSERT_GT(k_us, 0.0);  // an understeering car, as C-segment cars are
  const double u = 20.0;
  for (double ay : {1.0, 2.0, 3.0}) {
    // The steer the bicycle model needs for a_y at u: delta = (l + K u^2/g) a_y/u^2.
    const double delta = (l + k_us * u * u / kG) * ay / (u * u);
    std::array<double, kCarWheels> loads{};
    const CarState s = SteadyTurn(car, tires, u, delta, &loads);
    const double gain = (u / l) / (1.0 + k_us * u * u / (kG * l));
    EXPECT_NEAR(s.r / delta, gain, 5e-3 * gain) << "a_y = " << ay;
    // Understeer gradient from the measured turn: K = (delta - l r/u) g / a_y.
    const double k_meas = (delta - l * s.r / s.u) * kG / (s.u * s.r);
    EXPECT_NEAR(k_meas, k_us, 0.02 * k_us) << "a_y = " << ay;
    EXPECT_NEAR(s.ay, ay, 0.01 * ay);
    RecordProperty("gain_error_pct_ay" + std::to_string(static_cast<int>(ay)),
                   std::to_string(100.0 * (s.r / delta / gain - 1.0)));
    RecordProperty("k_error_pct_ay" + std::to_string(static_cast<int>(ay)),
                   std::to_string(100.0 * (k_meas / k_us - 1.0)));
  }
}

TEST(PassengerCarUnit, SteadyLateralLoadTransferMatchesTheMomentBalance) {
  const Linear tires;
  const double u = 20.0, delta = 0.03;  // a_y ~ 3.5 m/s^2
  {
    // Roll centres at the ground, no unsprung mass: per axle by roll-stiffness share.
    CarParams p = NoDrag();
    p.front_roll_center_height = p.rear_roll_center_height = 0.0;
    p.front_unsprung_mass = p.rear_unsprung_mass = 0.0;
    const PassengerCar car(p);
    std::array<double, kCarWheels> loads{};
    const CarState s = SteadyTurn(car, tires, u, delta, &loads);
    const double ay = s.ay, m = p.mass, h = p.cg_height;
    const double kf = p.front_roll_stiffness, kr = p.rear_roll_stiffness;
    EXPECT_NEAR(s.roll, m * ay * h / (kf + kr - m * kG * h), 1e-9 + 1e-4 * std::abs(s.roll));
    const double moment = m * ay * h + m * kG * h * s.roll;
    const double df = 0.5 * (loads[1] - loads[0]) * p.front_track;
    const double dr = 0.5 * (loads[3] - loads[2]) * p.rear_track;
    EXPECT_NEAR(df, kf / (kf + kr) * moment, 1e-3 * moment);
    RecordProperty("lateral_transfer_error_pct_front",
                   std::to_string(100.0 * (df / (kf / (kf + kr) * moment) - 1.0)));
    EXPECT_NEAR(dr, kr / (kf + kr) * moment, 1e-3 * moment);
    EXPECT_NEAR(loads[0] + loads[1] + loads[2] + loads[3], m * kG, 1e-9 * m * kG);
  }
  {
    // The defaults: roll centres and unsprung masses. Total over both axles.
    const PassengerCar car(NoDrag());
    const CarParams& p = car.params();
    std::array<double, kCarWheels> loads{};
    const CarState s = SteadyTurn(car, tires, u, delta, &loads);
    const double ms = p.sprung_mass();
    const double hs = (p.mass * p.cg_height - p.unsprung_mass() * p.unsprung_cg_height) / ms;
    const double l = p.wheelbase;
    const double hra =
        p.front_roll_center_height * p.b() / l + p.rear_roll_center_height * p.cg_to_front / l;
    const double moment = p.mass * s.ay * p.cg_height + ms * kG * (hs - hra) * s.roll;
    const double total =
        0.5 * (loads[1] - loads[0]) * p.front_track + 0.5 * (loads[3] - loads[2]) * p.rear_track;
    EXPECT_NEAR(total, moment, 1e-3 * moment);
    EXPECT_NEAR(s.roll, car.SteadyRoll(s.ay), 1e-4 * std::abs(s.roll));
    EXPECT_NEAR(loads[0] + loads[1] + loads[2] + loads[3], p.mass * kG, 1e-9 * p.mass * kG);
  }
}

TEST(PassengerCarUnit, SteadyBrakingTransfersLoadToTheFrontAxle) {
  for (double grade : {0.0, 0.08}) {
    const PassengerCar car(NoDrag());
    const CarParams& p = car.params();
    const Linear tires;
    CarState s;
    s.u = 35.0;
    const double m = p.mass, ax = -2.0;  // imposed deceleration [m/s^2]
    const double theta_g = std::atan(grade);
    const double fx_total = m * ax + m * kG * std::sin(theta_g);  // m a_x = F_X - m g sin
    std::array<double, kCarWheels> loads{};
    CarStep st;
    for (int n = 0; n < 1600; ++n) {  // 8 s: the pitch mode (zeta ~ 0.3, 9 rad/s) has settled
      loads = Step(car, tires, 0.005, {0.0, grade},
                   {0.25 * fx_total, 0.25 * fx_total, 0.25 * fx_total, 0.25 * fx_total}, &s, &st);
    }
    EXPECT_NEAR(st.ax, ax, 1e-9);
    const double fx = ax + kG * std::sin(theta_g);  // specific force
    const double ms = p.sprung_mass();
    const double hs = (m * p.cg_height - p.unsprung_mass() * p.unsprung_cg_height) / ms;
    const double l = p.wheelbase, weight = m * kG * std::cos(theta_g);
    EXPECT_NEAR(s.pitch, -ms * fx * hs / (p.pitch_stiffness - ms * kG * hs), 1e-6);
    const double front = weight * p.b() / l - m * fx * p.cg_height / l + ms * kG * hs * s.pitch / l;
    EXPECT_NEAR(loads[0] + loads[1], front, 1e-6 * weight) << "grade " << grade;
    EXPECT_NEAR(loads[0] + loads[1] + loads[2] + loads[3], weight, 1e-9 * weight);
    EXPECT_NEAR(loads[0], loads[1], 1e-9 * weight);  // straight: no lateral transfer
  }
}

TEST(PassengerCarUnit, StaticLoadsSplitByTheCgAndSumToTheWeightOnAGrade) {
  const PassengerCar car{CarParams{}};
  const CarParams& p = car.params();
  const std::array<double, kCarWheels> w = car.StaticLoads(0.0);
  const double weight = p.mass * kG;
  EXPECT_NEAR(w[0], 0.5 * weight * p.b() / p.wheelbase, 1e-9 * weight);
  EXPECT_NEAR(w[2], 0.5 * weight * p.cg_to_front / p.wheelbase, 1e-9 * weight);
  EXPECT_NEAR(w[0] / (w[0] + w[2]), 0.60, 1e-12);  // the 60/40 split of the defaults
  for (double grade : {-0.12, 0.05, 0.2}) {
    const std::array<double, kCarWheels> g = car.StaticLoads(grade);
    const double wg = weight * std::cos(std::atan(grade));
    EXPECT_NEAR(g[0] + g[1] + g[2] + g[3], wg, 1e-9 * wg);
    // Uphill moves load to the rear (the weight's component along the road acts at h).
    if (grade > 0) {
      EXPECT_LT(g[0], w[0]);
    }
  }
}

TEST(PassengerCarUnit, TorqueSplitAndBrakeBalanceAreAsSet) {
  CarParams p;
  p.brake_front_share = 0.7;
  const double radius = 0.3, u = 10.0;
  {
    const PassengerCar car(p);  // front-wheel drive
    bool limited = true;
    const auto t = car.SplitTorque(1000.0, u, radius, &limited);
    EXPECT_FALSE(limited);
    EXPECT_DOUBLE_EQ(t[kFrontLeft].drive, 500.0);
    EXPECT_DOUBLE_EQ(t[kFrontRight].drive, 500.0);
    EXPECT_DOUBLE_EQ(t[kRearLeft].drive, 0.0);
    EXPECT_DOUBLE_EQ(t[kRearRight].drive, 0.0);
    const auto b = car.SplitTorque(-2000.0, u, radius, &limited);
    EXPECT_FALSE(limited);
    EXPECT_DOUBLE_EQ(b[kFrontLeft].brake, 700.0);
    EXPECT_DOUBLE_EQ(b[kFrontRight].brake, 700.0);
    EXPECT_DOUBLE_EQ(b[kRearLeft].brake, 300.0);
    EXPECT_DOUBLE_EQ(b[kRearRight].brake, 300.0);
    for (const auto& w : b) EXPECT_EQ(w.drive, 0.0);
  }
  {
    p.drive = DriveLayout::kRear;
    const PassengerCar car(p);
    const auto t = car.SplitTorque(1000.0, u, radius, nullptr);
    EXPECT_DOUBLE_EQ(t[kFrontLeft].drive, 0.0);
    EXPECT_DOUBLE_EQ(t[kRearRight].drive, 500.0);
  }
  {
    p.drive = DriveLayout::kAll;
    p.front_drive_share = 0.4;
    const PassengerCar car(p);
    const auto t = car.SplitTorque(1000.0, u, radius, nullptr);
    EXPECT_DOUBLE_EQ(t[kFrontLeft].drive, 200.0);
    EXPECT_DOUBLE_EQ(t[kFrontRight].drive, 200.0);
    EXPECT_DOUBLE_EQ(t[kRearLeft].drive, 300.0);
    EXPECT_DOUBLE_EQ(t[kRearRight].drive, 300.0);
    // Power limit: at 40 m/s the wheels can take P R / u = 92 kW x 0.3 m / 40 m/s = 690 N m.
    bool limited = false;
    const auto hi = car.SplitTorque(5000.0, 40.0, radius, &limited);
    EXPECT_TRUE(limited);
    double sum = 0.0;
    for (const auto& w : hi) sum += w.drive;
    EXPECT_NEAR(sum, p.max_drive_power * radius / 40.0, 1e-9);
    // Torque limit at low speed; brake limit.
    car.SplitTorque(1e5, 1.0, radius, &limited);
    EXPECT_TRUE(limited);
    const auto bl = car.SplitTorque(-1e5, 1.0, radius, &limited);
    EXPECT_TRUE(limited);
    double bsum = 0.0;
    for (const auto& w : bl) bsum += w.brake;
    EXPECT_NEAR(bsum, p.max_brake_torque, 1e-9);
  }
}

TEST(PassengerCarUnit, CoastDownMatchesTheRoadLoadEquation) {
  for (double grade : {0.0, 0.02}) {
    CarParams p;
    const PassengerCar car(p);
    const Linear tires;
    const double fr = 0.010, m = p.mass, k = 0.5 * p.air_density * p.drag_area;
    const double theta = std::atan(grade);
    const double f0 = fr * m * kG * std::cos(theta) + m * kG * std::sin(theta);
    const double u0 = 30.0, dt = 0.01, t_end = 30.0;
    CarState s;
    s.u = u0;
    const int steps = static_cast<int>(std::lround(t_end / dt));
    for (int n = 0; n < steps; ++n) {
      std::array<WheelKinematics, kCarWheels> kin{};
      car.Kinematics(s, {0.0, grade}, &kin);
      std::array<double, kCarWheels> fx{};
      for (int i = 0; i < kCarWheels; ++i) {
        const auto q = static_cast<std::size_t>(i);
        fx[q] = -fr * kin[q].load;  // rolling resistance F_rr = f_r F_z
      }
      Step(car, tires, dt, {0.0, grade}, fx, &s);
    }
    const double expect = std::sqrt(f0 / k) * std::tan(std::atan(u0 * std::sqrt(k / f0)) -
                                                       t_end * std::sqrt(f0 * k) / m);
    // First-order (linearly implicit Euler) error at dt = 0.01 s: well under 0.1 %.
    EXPECT_NEAR(s.u, expect, 1e-3 * expect) << "grade " << grade;
  }
}

TEST(PassengerCarUnit, StandsStillWithoutForcesAndNeverRollsBackwards) {
  const PassengerCar car{CarParams{}};
  const Linear tires;
  CarState s;
  // A brake force larger than what is needed to stop must not push the car backwards.
  for (int n = 0; n < 100; ++n) Step(car, tires, 0.02, {0.0, 0.0}, {-500, -500, -500, -500}, &s);
  EXPECT_EQ(s.u, 0.0);
  EXPECT_EQ(s.v, 0.0);
  EXPECT_EQ(s.r, 0.0);
  EXPECT_TRUE(std::isfinite(s.pitch));
}

TEST(PassengerCarUnit, ParametersOutOfRangeAreRefusedNamingTheField) {
  auto refused = [](auto change, const char* field) {
    CarParams p;
    change(p);
    try {
      PassengerCar car(p);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused([](CarParams& p) { p.mass = 0.0; }, "mass");
  refused([](CarParams& p) { p.cg_to_front = p.wheelbase; }, "cg_to_front");
  refused([](CarParams& p) { p.front_track = std::nan(""); }, "front_track");
  refused([](CarParams& p) { p.brake_front_share = 1.5; }, "brake_front_share");
  refused([](CarParams& p) { p.front_roll_center_height = 0.6; }, "front_roll_center_height");
  refused([](CarParams& p) { p.pitch_stiffness = 1000.0; }, "pitch_stiffness");
  refused([](CarParams& p) { p.front_unsprung_mass = 2000.0; }, "unsprung_mass");
  refused([](CarParams& p) { p.max_drive_power = -1.0; }, "max_drive_power");
}

}  // namespace
}  // namespace tirewear::vehicle
