// A simulated wrist force-torque sensor: the force the hand exerts on the sensor (from the
// multibody joint feedback, RobotModel::SensorForce_S), averaged over each sample period and
// reported at rate_Hz with seeded Gaussian noise and a slow linear drift, in the sensor frame S.
//
// The filter input is the force along gravity (down positive) in newtons divided by
// scale_N_per_unit; see robot/README.md for the calibration of scale and F_max.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "core/random.h"  // StandardNormal: the sensor noise
#include "robot/robot_model.h"

namespace supportbench {

struct WristSensorConfig {
  double rate_Hz = 33.0;        // sample rate
  double noise_sigma_N = 0.05;  // white noise per axis, N
  // White noise of the torque channel per axis, N m (a 6-axis wrist F/T sensor; its own
  // seeded stream, so the force channel reads the same with or without it).
  double noise_sigma_Nm = 0.0025;
  double drift_N_per_s = 0.005;            // drift speed (a fixed, seeded direction in S), N/s
  double scale_N_per_unit = 1.5;           // filter units: force along gravity (N) / scale
  Eigen::Vector3d gravity_W{0, 0, -9.81};  // defines "down"
  std::uint64_t seed = 1;
  // Throws std::invalid_argument naming the offending value.
  void Validate() const;
};

struct WristSample {
  double t_s = 0;                                            // time of the sample
  Eigen::Vector3d force_S_N = Eigen::Vector3d::Zero();       // measured (noise and drift), in S
  Eigen::Vector3d true_force_S_N = Eigen::Vector3d::Zero();  // period mean without noise
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();       // force_S_N in the world frame
  double force_down_N = 0;  // measured force along gravity (the hand's load is positive)
  double value = 0;         // force_down_N / scale_N_per_unit: the filter input f(k)
  // Measured torque (noise, no drift) the hand exerts on the sensor about its origin, in S.
  Eigen::Vector3d torque_S_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();  // torque_S_Nm in the world frame
};

class WristSensor {
 public:
  // Reads `robot`'s sensor at `hand`; the robot must outlive the sensor. `t_start_s` is the
  // simulation time at which the sensor is switched on (drift is zero then).
  WristSensor(const RobotModel& robot, Hand hand, const WristSensorConfig& config = {},
              double t_start_s = 0);

  // Call after every physics step with the simulation time after it. Accumulates the joint
  // feedback and returns a sample when a sample period has elapsed.
  std::optional<WristSample> Update(double t_s);

  const std::vector<WristSample>& samples() const { return samples_; }
  const WristSensorConfig& config() const { return config_; }
  Hand hand() const { return hand_; }

 private:
  const RobotModel* robot_;
  Hand hand_;
  WristSensorConfig config_;
  std::mt19937_64 rng_;
  std::mt19937_64 torque_rng_;
  Eigen::Vector3d drift_direction_S_;
  double t_start_s_;
  double t_next_s_;
  Eigen::Vector3d sum_force_S_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_torque_S_Nm_ = Eigen::Vector3d::Zero();
  int sum_count_ = 0;
  std::vector<WristSample> samples_;
};

}  // namespace supportbench
