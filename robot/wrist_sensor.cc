#include "robot/wrist_sensor.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/check.h"

namespace supportbench {

void WristSensorConfig::Validate() const {
  ThrowUnless(rate_Hz > 0, "WristSensorConfig: rate_Hz", "> 0", rate_Hz);
  ThrowUnless(noise_sigma_N >= 0, "WristSensorConfig: noise_sigma_N", ">= 0", noise_sigma_N);
  ThrowUnless(noise_sigma_Nm >= 0, "WristSensorConfig: noise_sigma_Nm", ">= 0", noise_sigma_Nm);
  ThrowUnless(drift_N_per_s >= 0, "WristSensorConfig: drift_N_per_s", ">= 0", drift_N_per_s);
  ThrowUnless(scale_N_per_unit > 0, "WristSensorConfig: scale_N_per_unit", "> 0", scale_N_per_unit);
  ThrowUnless(gravity_W.norm() > 0, "WristSensorConfig: |gravity_W|", "> 0", gravity_W.norm());
}

WristSensor::WristSensor(const RobotModel& robot, Hand hand, const WristSensorConfig& config,
                         double t_start_s)
    : robot_(&robot),
      hand_(hand),
      config_(config),
      rng_(config.seed),
      torque_rng_(config.seed ^ 0x9e3779b97f4a7c15ull),
      t_start_s_(t_start_s) {
  config_.Validate();
  // The drift runs in a seeded direction of the sensor frame.
  Eigen::Vector3d d(StandardNormal(rng_), StandardNormal(rng_), StandardNormal(rng_));
  drift_direction_S_ = d.norm() > 0 ? d.normalized() : Eigen::Vector3d::UnitZ();
  t_next_s_ = t_start_s_ + 1.0 / config_.rate_Hz;
}

std::optional<WristSample> WristSensor::Update(double t_s) {
  // Accumulate the joint feedback of this step (the sensor's own anti-aliasing mean).
  sum_force_S_N_ += robot_->SensorForce_S(hand_);
  sum_torque_S_Nm_ += robot_->SensorTorque_S(hand_);
  ++sum_count_;
  if (t_s + 1e-12 < t_next_s_) return std::nullopt;

  // One sample: period mean plus drift and noise, then the component along gravity.
  WristSample s;
  s.t_s = t_s;
  s.true_force_S_N = sum_force_S_N_ / sum_count_;
  const Eigen::Vector3d noise(StandardNormal(rng_), StandardNormal(rng_), StandardNormal(rng_));
  s.force_S_N = s.true_force_S_N + config_.noise_sigma_N * noise +
                config_.drift_N_per_s * (t_s - t_start_s_) * drift_direction_S_;
  const Eigen::Matrix3d R_WS = robot_->SensorPose(hand_).linear();
  s.force_W_N = R_WS * s.force_S_N;
  s.force_down_N = s.force_W_N.dot(config_.gravity_W.normalized());
  s.value = s.force_down_N / config_.scale_N_per_unit;
  const Eigen::Vector3d torque_noise(StandardNormal(torque_rng_), StandardNormal(torque_rng_),
                                     StandardNormal(torque_rng_));
  s.torque_S_Nm = sum_torque_S_Nm_ / sum_count_ + config_.noise_sigma_Nm * torque_noise;
  s.torque_W_Nm = R_WS * s.torque_S_Nm;
  samples_.push_back(s);

  sum_force_S_N_.setZero();
  sum_torque_S_Nm_.setZero();
  sum_count_ = 0;
  while (t_next_s_ <= t_s + 1e-12) t_next_s_ += 1.0 / config_.rate_Hz;
  return s;
}

}  // namespace supportbench
