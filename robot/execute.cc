#include "robot/execute.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/manipulation_geometry.h"
#include "robot/median_filter.h"
#include "robot/robot_model.h"
#include "robot/wrist_sensor.h"

namespace supportbench {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

JointPath::JointPath(std::vector<Eigen::VectorXd> q, const Eigen::VectorXd& velocity_limit,
                     double speed_fraction, double palm_length_m, double palm_speed_mps,
                     double t0_s)
    : q_(std::move(q)), t0_s_(t0_s) {
  // Arc length in "seconds at the velocity limit" per segment.
  s_.push_back(0);
  for (size_t i = 1; i < q_.size(); ++i) {
    const double seg = ((q_[i] - q_[i - 1]).cwiseAbs().cwiseQuotient(velocity_limit)).maxCoeff();
    s_.push_back(s_.back() + seg);
  }
  // Minimum jerk peaks at 1.875 times the mean speed.
  duration_s_ =
      std::max({0.3, 1.875 * s_.back() / speed_fraction, 1.875 * palm_length_m / palm_speed_mps});
}

void JointPath::At(double t_s, Eigen::VectorXd* q, Eigen::VectorXd* qd) const {
  const double tau = std::clamp((t_s - t0_s_) / duration_s_, 0.0, 1.0);
  const double u = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  const double du = 30 * tau * tau * (1 - tau) * (1 - tau) / duration_s_;
  const double L = s_.back();
  if (q_.size() < 2 || L <= 0) {
    *q = q_.back();
    *qd = Eigen::VectorXd::Zero(q_.back().size());
    return;
  }
  // The segment holding arc length u * L, interpolated linearly.
  const double s = u * L;
  size_t i = std::upper_bound(s_.begin(), s_.end(), s) - s_.begin();
  i = std::clamp<size_t>(i, 1, q_.size() - 1);
  const double seg = s_[i] - s_[i - 1];
  const double a = seg > 0 ? (s - s_[i - 1]) / seg : 1.0;
  *q = q_[i - 1] + a * (q_[i] - q_[i - 1]);
  *qd = seg > 0 ? Eigen::VectorXd((q_[i] - q_[i - 1]) / seg * L * du)
                : Eigen::VectorXd::Zero(q->size());
}

Run::Run(const Scene& scene, const ManipulationOptions& options)
    : options_(options), sim_(scene, options.world) {
  RobotConfig config;
  config.X_WB = options.X_WB;
  config.step_dt_s = options.world.time_step_s;
  robot_ = std::make_unique<RobotModel>(sim_.world(), config);
  for (int i = 0; i < sim_.num_objects(); ++i) {
    if (sim_.body(i)) sim_.body(i)->setActivationState(DISABLE_DEACTIVATION);
  }
  robot_contacts_.assign(sim_.num_objects(), 0u);
}

Run::~Run() {
  // The weld goes before the robot, the robot before the world.
  if (weld_) sim_.world()->removeMultiBodyConstraint(weld_.get());
  weld_.reset();
  robot_.reset();
}

const Kinematics& Run::kin() const { return robot_->kinematics(); }

void Run::Reset(const Eigen::VectorXd& q) {
  robot_->ResetJointPositions(q);
  q_ = q;
}

void Run::Track(const Segment& seg, std::vector<MotionPhase>* phases) {
  const JointPath path(seg.q, robot_->description().velocity, options_.speed_fraction,
                       seg.palm_path_m, seg.palm_speed_mps, sim_.time_s());
  phases->push_back({seg.what, sim_.time_s(), path.end_time_s() - sim_.time_s(),
                     static_cast<int>(seg.q.size()), seg.palm_path_m});
  Eigen::VectorXd q, qd;
  while (sim_.time_s() < path.end_time_s()) {
    path.At(sim_.time_s() + options_.world.time_step_s, &q, &qd);
    robot_->SetJointTargets(q, qd);
    Step();
  }
  q_ = seg.q.back();
  Hold(options_.hold_s);
}

void Run::Hold(double seconds) {
  robot_->SetJointTargets(q_);
  const double end = sim_.time_s() + seconds;
  while (sim_.time_s() < end - 1e-12) Step();
}

void Run::Observe(double max_s) {
  robot_->SetJointTargets(q_);
  const double t0 = sim_.time_s(), end = t0 + max_s;
  std::vector<Eigen::Isometry3d> window_start = Poses();
  double window_t0 = t0;
  while (sim_.time_s() < end - 1e-12) {
    Step();
    if (sim_.time_s() - window_t0 < options_.rest_window_s - 1e-12) continue;
    // Mean speed and turn rate of every object over the window just ended.
    const std::vector<Eigen::Isometry3d> now = Poses();
    const double dt = sim_.time_s() - window_t0;
    bool rest = true;
    for (std::size_t i = 0; i < now.size(); ++i) {
      const double v = (now[i].translation() - window_start[i].translation()).norm() / dt;
      const double w =
          Eigen::AngleAxisd(window_start[i].linear().transpose() * now[i].linear()).angle() *
          180.0 / kPi / dt;
      rest = rest && v <= options_.rest_speed_mps && w <= options_.rest_deg_per_s;
    }
    if (rest && sim_.time_s() - t0 >= options_.min_observe_s - 1e-12) break;
    window_start = now;
    window_t0 = sim_.time_s();
  }
}

std::vector<std::set<std::string>> Run::Touches(const Scene& scene) const {
  std::vector<std::set<std::string>> out(scene.objects.size());
  for (const SimWorld::ObjectTouch& t : sim_.ObjectTouches(options_.touch_distance_m)) {
    if (t.other_object >= 0) {
      out[t.object].insert(scene.objects[t.other_object].id);
      continue;
    }
    const unsigned bit = PartBit(t.other);
    out[t.object].insert(bit == HandBit(Hand::kLeft)    ? HandNodeName(Hand::kLeft)
                         : bit == HandBit(Hand::kRight) ? HandNodeName(Hand::kRight)
                                                        : std::string("robot"));
  }
  return out;
}

void Run::StartSensor(Hand hand) {
  sensor_ = std::make_unique<WristSensor>(*robot_, hand, options_.sensor, sim_.time_s());
  filter_ = std::make_unique<MedianDerivativeFilter>(options_.filter);
}

void Run::Weld(Hand hand, int index) {
  btMultiBody* mb = robot_->multibody();
  const int link = robot_->LinkIndex(robot_->description().PalmLink(hand));
  const btTransform X_WL = mb->getLink(link).m_cachedWorldTransform;
  btRigidBody* body = sim_.body(index);
  const btTransform X_WO = body->getWorldTransform();
  const btVector3 pivot_L = X_WL.inverse() * X_WO.getOrigin();
  const btMatrix3x3 R_LO = X_WL.getBasis().transpose() * X_WO.getBasis();
  weld_ = std::make_unique<btMultiBodyFixedConstraint>(mb, link, body, pivot_L, btVector3(0, 0, 0),
                                                       R_LO, btMatrix3x3::getIdentity());
  weld_->setMaxAppliedImpulse(1000.0);
  sim_.world()->addMultiBodyConstraint(weld_.get());
  welded_ = index;
}

// Poses of the dynamic objects (static ones as identity).
std::vector<Eigen::Isometry3d> Run::Poses() const {
  std::vector<Eigen::Isometry3d> out(sim_.num_objects(), Eigen::Isometry3d::Identity());
  for (int i = 0; i < sim_.num_objects(); ++i) {
    if (sim_.body(i) && sim_.body(i)->getInvMass() > 0) out[i] = sim_.X_WB(i);
  }
  return out;
}

unsigned Run::PartBit(const btCollisionObject* part) const {
  unsigned bit = 4u;
  for (Hand h : {Hand::kLeft, Hand::kRight}) {
    if (part == robot_->HandCollider(h)) bit = HandBit(h);
  }
  return bit;
}

// Adds the robot parts touching objects now to robot_contacts_.
void Run::RecordRobotContacts() {
  for (const SimWorld::ObjectTouch& t : sim_.ObjectTouches(options_.touch_distance_m)) {
    if (t.other_object < 0) robot_contacts_[t.object] |= PartBit(t.other);
  }
}

// One physics step, the robot's contacts and, with the sensor on, one sensor update and
// filter push.
void Run::Step() {
  sim_.Step();
  RecordRobotContacts();
  if (!sensor_) return;
  if (const auto s = sensor_->Update(sim_.time_s())) {
    const double f_hat = filter_->Push(s->value);
    trace_.push_back({s->t_s, s->force_down_N, f_hat});
    if (filter_->detected() && detection_time_s_ < 0) detection_time_s_ = s->t_s;
  }
}

Execution Execute(Run& run, const Scene& scene, const MotionPlan& plan,
                  const ManipulationTask& task, int S, Hand H_S,
                  const ManipulationOptions& options) {
  Execution out;
  // The first MoveBody segment runs at transit height; skipped when nothing reaches up there.
  double top_m = -std::numeric_limits<double>::infinity();
  for (const Object& o : scene.objects) {
    if (!o.is_static) top_m = std::max(top_m, manipulation::MaxZ(o));
  }
  const bool skip_transit = options.start_above_pile && plan.first_segment_above_pile &&
                            plan.move_body > 1 &&
                            top_m < options.ready_height_m - options.transit_clearance_m;
  run.Reset(skip_transit ? plan.segments[0].q.back() : plan.q_ready);
  run.Hold(options.settle_s);
  for (int k = skip_transit ? 1 : 0; k < plan.move_body; ++k) {
    run.Track(plan.segments[k], &out.phases);
  }
  // The sensor fills while the acting palm approaches; the action waits for it.
  const double sensor_on_s = run.sim().time_s();
  if (S >= 0) run.StartSensor(H_S);
  out.action_start_s = run.sim().time_s();
  run.Track(plan.segments[plan.move_body], &out.phases);
  if (S >= 0) {
    const double warmup_s =
        (options.filter.w + options.filter_warmup_extra) / options.sensor.rate_Hz;
    run.Hold(std::max(0.0, sensor_on_s + warmup_s - run.sim().time_s()));
  }
  if (task.action == ActionType::kLift) run.Weld(plan.acting, task.target);
  run.Track(plan.segments[plan.move_body + 1], &out.phases);
  run.Observe(options.observe_s);
  out.executed = true;
  out.secure_how = plan.secure_how;
  return out;
}

SensorReading ReadSensor(const Run& run, const ManipulationOptions& options) {
  SensorReading out;
  out.F_max_N = options.filter.F_max_units * options.sensor.scale_N_per_unit;
  if (!run.filter()) return out;
  out.peak_filtered_force_units = run.filter()->peak();
  out.peak_filtered_force_N = out.peak_filtered_force_units * options.sensor.scale_N_per_unit;
  out.fall_detected = run.filter()->peak() > options.filter.F_max_units;
  out.detection_time_s = run.detection_time_s();
  out.trace = run.trace();
  return out;
}

}  // namespace supportbench
