#include "robot/execute.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <variant>

#include "core/contacts.h"
#include "core/sea/hand_load.h"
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
  joint_bound_s_ = 1.875 * s_.back() / speed_fraction;
  palm_bound_s_ = 1.875 * palm_length_m / palm_speed_mps;
  duration_s_ = std::max({0.3, joint_bound_s_, palm_bound_s_});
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

void Run::BeginPart(const std::string& part) {
  if (tally_.empty() || tally_.back().part != part) tally_.push_back({part, 0, 0.0});
}

void Run::Track(const Segment& seg, std::vector<MotionPhase>* phases) {
  BeginPart(seg.what);
  const JointPath path(seg.q, robot_->description().velocity, options_.speed_fraction,
                       seg.palm_path_m, seg.palm_speed_mps, sim_.time_s());
  phases->push_back({seg.what, sim_.time_s(), path.end_time_s() - sim_.time_s(),
                     static_cast<int>(seg.q.size()), seg.palm_path_m, path.joint_bound_s(),
                     path.palm_bound_s()});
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
  BeginPart("observe");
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

// Grip parameters: the compliance of the holding hand (an impedance-controlled grip, soft
// fingers: 500 N/m, 2 N per 4 mm) and the grip radius that turns the force limit into a
// torque limit (half the hand's width). A stiffer grip on the position-controlled arm picks
// up the arm's own tracking forces: on vl_shifted, whose board T does not hold, the filtered
// wrist peak while T was raised was 0.21 N at 1000 N/m and 0.36 N at 3000 N/m (1-3 N swings,
// the board dragged 4.8 cm), 0.045 / 0.078 / 0.085 N at 300 / 500 / 600 N/m (robot/README.md).
constexpr double kGripStiffness_N_per_m = 500.0;
constexpr double kGripDampingRatio = 0.7;
// An explicit spring on a body of mass m is stable at time step dt while k dt^2 / m stays
// well below 4; the grip keeps it at or below this.
constexpr double kStableSpringFactor = 0.5;
// The hand has lost S once its grip point has slid this far off S's surface (it starts
// grasp_gap_m off it, the palm closed on S): the fingers no longer reach S.
constexpr double kGripRelease_m = 0.01;

void Run::Grasp(Hand hand, int index, double max_force_N) {
  GraspState g;
  g.hand = hand;
  g.index = index;
  g.link = robot_->LinkIndex(robot_->description().PalmLink(hand));
  const Eigen::Isometry3d X_WP = robot_->PalmPose(hand);
  const Eigen::Isometry3d X_WO = sim_.X_WB(index);
  // Where the hand meets S: the witness point on S of the nearest points of the hand box and S
  // now. The grip ties that point of S (p_OG) to the palm-fixed point where it lies (p_PG), so
  // it starts without error wherever on the palm S touches. A hand farther than
  // kGripRelease_m from S closed on air: it holds nothing (released at the first step).
  const Shape& S_shape = sim_.scene().objects[index].shape;
  const Separation meet = ComputeSeparation(
      Box{Eigen::Vector3d(2 * manipulation::kHandHalfLength_m, 2 * manipulation::kHandHalfWidth_m,
                          manipulation::kHandThickness_m)},
      manipulation::HandBoxPose(X_WP), S_shape, X_WO);
  const Eigen::Vector3d p_WG = meet.p_WB;
  g.p_OG = X_WO.inverse() * p_WG;
  g.p_OG0 = g.p_OG;
  g.p_PG = X_WP.inverse() * p_WG;
  g.meet_distance_m = meet.distance_m;
  g.R_PO = X_WP.linear().transpose() * X_WO.linear();
  // Stiffness and damping, capped so the explicit springs stay stable at the time step. The
  // force acts at the grip point, off S's centre of mass (r: from it to the grip point), so it
  // also turns S: a light S gripped far from its centre moves there as a much lighter body,
  // 1 / m_eff = 1 / m + |r|^2 / I_min at most, and S's turning feels both springs,
  // k r^2 + k_rot against I_min. Both springs are scaled down together until each of these
  // stays within kStableSpringFactor (k dt^2 / mass); the dampings follow from them.
  btRigidBody* body = sim_.body(index);
  const double dt = options_.world.time_step_s;
  const double m = 1.0 / body->getInvMass();
  const btVector3 inv_I = body->getInvInertiaDiagLocal();
  const double I_min = 1.0 / std::max({inv_I.x(), inv_I.y(), inv_I.z()});
  const btVector3 com_W = body->getWorldTransform().getOrigin();
  const double r_m = (p_WG - Eigen::Vector3d(com_W.x(), com_W.y(), com_W.z())).norm();
  const double m_eff = 1.0 / (1.0 / m + r_m * r_m / I_min);
  const double k = kGripStiffness_N_per_m,
               k_rot = kGripStiffness_N_per_m * kGripRadius_m * kGripRadius_m;
  const double a = std::max(k * dt * dt / m_eff, (k * r_m * r_m + k_rot) * dt * dt / I_min);
  const double scale = std::min(1.0, kStableSpringFactor / a);
  g.k_N_per_m = scale * k;
  g.c_Ns_per_m = 2 * kGripDampingRatio * std::sqrt(g.k_N_per_m * m_eff);
  g.k_Nm_per_rad = scale * k_rot;
  g.c_Nms_per_rad = 2 * kGripDampingRatio * std::sqrt(g.k_Nm_per_rad * I_min);
  g.max_force_N = max_force_N;
  g.max_torque_Nm = max_force_N * kGripRadius_m;
  g.p_WH_prev = p_WG;
  g.R_WP_prev = X_WP.linear();
  g.released = meet.distance_m > kGripRelease_m;
  if (g.released) g.released_s = sim_.time_s();
  grasp_ = g;
}

void Run::MarkActionStart() { action_sample_ = sensor_ ? sensor_->samples().size() : 0; }

namespace {

// How far a point (body frame) lies outside a shape's surface (0 inside).
double OutsideDistance_m(const Shape& shape, const Eigen::Vector3d& p_B) {
  if (const Box* b = std::get_if<Box>(&shape)) {
    return (p_B.cwiseAbs() - b->size / 2).cwiseMax(0.0).norm();
  }
  if (const Cylinder* c = std::get_if<Cylinder>(&shape)) {
    const double radial = std::max(0.0, std::hypot(p_B.x(), p_B.y()) - c->radius);
    const double axial = std::max(0.0, std::abs(p_B.z()) - c->height / 2);
    return std::hypot(radial, axial);
  }
  return std::max(0.0, p_B.norm() - std::get<Sphere>(shape).radius);
}

}  // namespace

// The grip's forces for the coming step: spring-damper between the palm centre and S's grip
// point and between their orientations, clipped at the limits (clipping slides the grip:
// slip), applied to S and, opposite, to the palm link. A grip point slid kGripRelease_m off
// S's surface releases the grip.
void Run::ApplyGrasp() {
  GraspState& g = *grasp_;
  if (g.released) return;
  // p_OG is in S's body frame (the scene's frame of the object).
  if (OutsideDistance_m(sim_.scene().objects[g.index].shape, g.p_OG) > kGripRelease_m) {
    g.released = true;
    g.released_s = sim_.time_s();
    return;
  }
  btMultiBody* mb = robot_->multibody();
  btRigidBody* body = sim_.body(g.index);
  const double dt = options_.world.time_step_s;
  const Eigen::Isometry3d X_WP = robot_->PalmPose(g.hand);  // updates the link transforms
  const btTransform X_WL_bt = mb->getLink(g.link).m_cachedWorldTransform;
  const Eigen::Isometry3d X_WO = sim_.X_WB(g.index);
  const Eigen::Vector3d p_WG = X_WO * g.p_OG;
  // Bullet's rigid body frame sits at S's centre of mass.
  const btVector3 com_O = body->getWorldTransform().getOrigin();
  const Eigen::Vector3d r_G = p_WG - Eigen::Vector3d(com_O.x(), com_O.y(), com_O.z());
  const btVector3 v_G_bt = body->getVelocityInLocalPoint(btVector3(r_G.x(), r_G.y(), r_G.z()));
  // The palm-fixed point that holds S's grip point, and its velocity.
  const Eigen::Vector3d p_WH = X_WP * g.p_PG;
  const Eigen::Vector3d v_P = (p_WH - g.p_WH_prev) / dt;
  const Eigen::Vector3d e = p_WH - p_WG;
  Eigen::Vector3d F =
      g.k_N_per_m * e + g.c_Ns_per_m * (v_P - Eigen::Vector3d(v_G_bt.x(), v_G_bt.y(), v_G_bt.z()));
  g.peak_demand_N = std::max(g.peak_demand_N, F.norm());
  if (F.norm() > g.max_force_N) {
    // Slip: the grip point slides towards the palm until the spring alone is at the limit.
    const double e_max = g.max_force_N / g.k_N_per_m;
    if (e.norm() > e_max) {
      const Eigen::Vector3d p_new = p_WH - e.normalized() * e_max;
      g.slip_m += (p_new - p_WG).norm();
      g.p_OG = X_WO.inverse() * p_new;
    }
    F *= g.max_force_N / F.norm();
  }
  // Orientation: S's target R_WP R_PO against its pose.
  const Eigen::AngleAxisd err(X_WP.linear() * g.R_PO * X_WO.linear().transpose());
  const Eigen::Vector3d theta = err.angle() * err.axis();
  const Eigen::AngleAxisd turn(X_WP.linear() * g.R_WP_prev.transpose());
  const Eigen::Vector3d w_P = turn.angle() * turn.axis() / dt;
  const btVector3 w_S_bt = body->getAngularVelocity();
  Eigen::Vector3d tau =
      g.k_Nm_per_rad * theta +
      g.c_Nms_per_rad * (w_P - Eigen::Vector3d(w_S_bt.x(), w_S_bt.y(), w_S_bt.z()));
  g.peak_demand_Nm = std::max(g.peak_demand_Nm, tau.norm());
  if (tau.norm() > g.max_torque_Nm) {
    const double theta_max = g.max_torque_Nm / g.k_Nm_per_rad;
    if (theta.norm() > theta_max) {
      // Slip in rotation: the held orientation turns towards S's until the spring is at the limit.
      const double back = theta.norm() - theta_max;
      const Eigen::Matrix3d R_back(Eigen::AngleAxisd(-back, theta.normalized()));
      g.R_PO = X_WP.linear().transpose() * R_back * X_WP.linear() * g.R_PO;
      g.slip_rad += back;
    }
    tau *= g.max_torque_Nm / tau.norm();
  }
  body->activate(true);
  body->applyForce(btVector3(F.x(), F.y(), F.z()), btVector3(r_G.x(), r_G.y(), r_G.z()));
  body->applyTorque(btVector3(tau.x(), tau.y(), tau.z()));
  // The palm feels the opposite force at the holding point and the opposite torque.
  const Eigen::Vector3d com_L(X_WL_bt.getOrigin().x(), X_WL_bt.getOrigin().y(),
                              X_WL_bt.getOrigin().z());
  const Eigen::Vector3d tau_L = (p_WH - com_L).cross(-F) - tau;
  mb->addLinkForce(g.link, btVector3(-F.x(), -F.y(), -F.z()));
  mb->addLinkTorque(g.link, btVector3(tau_L.x(), tau_L.y(), tau_L.z()));
  g.p_WH_prev = p_WH;
  g.R_WP_prev = X_WP.linear();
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

// One step (StepOnce), counted with its wall time under the current part.
void Run::Step() {
  if (tally_.empty()) BeginPart("");
  const auto t0 = std::chrono::steady_clock::now();
  StepOnce();
  StepTally& part = tally_.back();
  ++part.steps;
  part.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One physics step, the robot's contacts and, with the sensor on, one sensor update and
// filter push.
void Run::StepOnce() {
  if (grasp_) ApplyGrasp();
  sim_.Step();
  RecordRobotContacts();
  if (!sensor_) return;
  if (const auto s = sensor_->Update(sim_.time_s())) {
    const double f_hat = filter_->Push(s->value);
    trace_.push_back({s->t_s, s->force_down_N, f_hat});
    RecordHeld(*s);
    if (filter_->detected() && detection_time_s_ < 0) detection_time_s_ = s->t_s;
  }
}

// The held S with this sensor sample (HeldTraceSample): its centre of mass, its turn since the
// first sample, whether the grip holds it. Nothing without a grip.
void Run::RecordHeld(const WristSample& s) {
  if (!grasp_ || !sim_.body(grasp_->index)) return;
  const btRigidBody* body = sim_.body(grasp_->index);
  const btVector3 com = body->getWorldTransform().getOrigin();
  const Eigen::Matrix3d R_WO = sim_.X_WB(grasp_->index).linear();
  if (held_trace_.empty()) R_WS0_ = R_WO;
  HeldTraceSample h;
  h.t_s = s.t_s;
  h.force_S_N = s.force_S_N;
  h.torque_S_Nm = s.torque_S_Nm;
  h.force_W_N = s.force_W_N;
  h.torque_W_Nm = s.torque_W_Nm;
  h.p_WScm_m = Eigen::Vector3d(com.x(), com.y(), com.z());
  h.S_turn_deg = Eigen::AngleAxisd(R_WS0_.transpose() * R_WO).angle() * 180.0 / kPi;
  h.gripped = !grasp_->released;
  held_trace_.push_back(h);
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
  run.BeginPart("settle");
  run.Hold(options.settle_s);
  for (int k = skip_transit ? 1 : 0; k < plan.move_body; ++k) {
    run.Track(plan.segments[k], &out.phases);
  }
  // What the securing phase did to the heap, before the grip takes hold.
  if (S >= 0) {
    out.securing_end_s = run.sim().time_s();
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      out.securing_displacement_m.push_back(
          run.sim().body(i)
              ? (run.sim().X_WB(i).translation() - scene.objects[i].position_WB).norm()
              : 0.0);
    }
  }
  // The securing palm, closed on S, holds it; then the sensor fills while the acting palm
  // approaches, and the action waits for it.
  if (S >= 0) run.Grasp(H_S, S, options.grasp_friction * options.grasp_force_limit_N);
  const double sensor_on_s = run.sim().time_s();
  if (S >= 0) run.StartSensor(H_S);
  out.action_start_s = run.sim().time_s();
  run.Track(plan.segments[plan.move_body], &out.phases);
  if (S >= 0) {
    const double warmup_s =
        (options.filter.w + options.filter_warmup_extra) / options.sensor.rate_Hz;
    run.BeginPart("sensor warm-up");
    run.Hold(std::max(0.0, sensor_on_s + warmup_s - run.sim().time_s()));
  }
  run.MarkActionStart();
  if (task.action == ActionType::kLift) run.Weld(plan.acting, task.target);
  run.Track(plan.segments[plan.move_body + 1], &out.phases);
  run.Observe(options.observe_s);
  out.executed = true;
  out.secure_how = plan.secure_how;
  return out;
}

namespace {

// Component-wise median of samples[k].*force over k in [begin, end); `values` is scratch.
Eigen::Vector3d MedianForce(const std::vector<WristSample>& samples,
                            Eigen::Vector3d WristSample::*force, std::size_t begin, std::size_t end,
                            std::vector<double>* values) {
  Eigen::Vector3d m;
  for (int a = 0; a < 3; ++a) {
    values->clear();
    for (std::size_t k = begin; k < end; ++k) values->push_back((samples[k].*force)[a]);
    m[a] = Median(*values);
  }
  return m;
}

// The peak over k >= start of measure(dF_k), dF_k being the component-wise median of
// samples[].*force over the last v samples up to k less its median over the w samples before
// `start` (0 when start is 0 or past the end).
template <typename Measure>
double PeakMedianChange(const std::vector<WristSample>& samples, std::size_t start, int v, int w,
                        Eigen::Vector3d WristSample::*force, const Measure& measure) {
  if (start == 0 || start >= samples.size()) return 0.0;
  std::vector<double> values;
  const std::size_t w_u = static_cast<std::size_t>(w), v_u = static_cast<std::size_t>(v);
  const Eigen::Vector3d base =
      MedianForce(samples, force, start > w_u ? start - w_u : 0, start, &values);
  double peak = 0;
  for (std::size_t k = start; k < samples.size(); ++k) {
    const std::size_t begin = k + 1 > v_u ? k + 1 - v_u : 0;
    peak = std::max(peak, measure(MedianForce(samples, force, begin, k + 1, &values) - base));
  }
  return peak;
}

}  // namespace

double PeakLoadChange_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w) {
  return PeakMedianChange(samples, start, v, w, &WristSample::force_S_N,
                          [](const Eigen::Vector3d& dF) { return dF.norm(); });
}

Eigen::Vector3d EndMedianChange(const std::vector<WristSample>& samples, std::size_t start, int v,
                                int w, Eigen::Vector3d WristSample::*field) {
  if (start == 0 || start >= samples.size()) return Eigen::Vector3d::Zero();
  std::vector<double> values;
  const std::size_t w_u = static_cast<std::size_t>(w), v_u = static_cast<std::size_t>(v);
  const std::size_t n = samples.size();
  const std::size_t begin = std::max(start, n > v_u ? n - v_u : 0);
  return MedianForce(samples, field, begin, n, &values) -
         MedianForce(samples, field, start > w_u ? start - w_u : 0, start, &values);
}

WrenchChange EndWrenchChange(const std::vector<WristSample>& samples, std::size_t start, int v,
                             int baseline_samples, double S_weight_N, double grip_radius_m,
                             const Eigen::Vector3d& p_SG_S) {
  WrenchChange out;
  out.force_N =
      EndMedianChange(samples, start, v, baseline_samples, &WristSample::force_S_N).norm();
  // The torque about p_SG_S, sample by sample, then its change that stays.
  std::vector<WristSample> about = samples;
  for (WristSample& s : about) s.torque_S_Nm -= p_SG_S.cross(s.force_S_N);
  out.torque_Nm =
      EndMedianChange(about, start, v, baseline_samples, &WristSample::torque_S_Nm).norm();
  if (S_weight_N > 0) {
    out.fraction = std::max(out.force_N / S_weight_N, out.torque_Nm / (S_weight_N * grip_radius_m));
  }
  return out;
}

namespace {

// ExpectedLoadFraction of the change that stays dF_W (EndMedianChange of force_W_N).
double LoadFractionAlong(const Eigen::Vector3d& dF_W, const Eigen::Vector3d& E_W_N,
                         double S_weight_N, double floor_fraction) {
  const double E_N = E_W_N.norm();
  if (!(E_N > 0) || !(S_weight_N > 0)) return 0.0;
  return -dF_W.dot(E_W_N / E_N) / std::max(E_N, floor_fraction * S_weight_N);
}

}  // namespace

double ExpectedLoadFraction(const std::vector<WristSample>& samples, std::size_t start, int v,
                            int w, const Eigen::Vector3d& E_W_N, double S_weight_N,
                            double floor_fraction) {
  if (!(E_W_N.norm() > 0) || !(S_weight_N > 0)) return 0.0;
  const Eigen::Vector3d dF_W = EndMedianChange(samples, start, v, w, &WristSample::force_W_N);
  return LoadFractionAlong(dF_W, E_W_N, S_weight_N, floor_fraction);
}

double EndLoadChange_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w) {
  return EndMedianChange(samples, start, v, w, &WristSample::force_S_N).norm();
}

namespace {

// The peak over k >= start of the median of value(sample) over the last v samples up to k,
// less its median over the w samples before `start` (0 when start is 0 or past the end).
template <typename Value>
double PeakMedianRise(const std::vector<WristSample>& samples, std::size_t start, int v, int w,
                      const Value& value) {
  if (start == 0 || start >= samples.size()) return 0.0;
  std::vector<double> values;
  auto median = [&](std::size_t begin, std::size_t end) {
    values.clear();
    for (std::size_t k = begin; k < end; ++k) values.push_back(value(samples[k]));
    return Median(values);
  };
  const std::size_t w_u = static_cast<std::size_t>(w), v_u = static_cast<std::size_t>(v);
  const double base = median(start > w_u ? start - w_u : 0, start);
  double peak = 0;
  for (std::size_t k = start; k < samples.size(); ++k) {
    peak = std::max(peak, median(k + 1 > v_u ? k + 1 - v_u : 0, k + 1) - base);
  }
  return peak;
}

}  // namespace

double PeakLoadRiseDown_N(const std::vector<WristSample>& samples, std::size_t start, int v,
                          int w) {
  return PeakMedianRise(samples, start, v, w, [](const WristSample& s) { return s.force_down_N; });
}

double PeakLoadAlong_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w,
                       const Eigen::Vector3d& u_W) {
  if (u_W.isZero()) return 0.0;
  return PeakMedianRise(samples, start, v, w,
                        [&u_W](const WristSample& s) { return s.force_W_N.dot(u_W); });
}

double PeakLoadOffPush_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w,
                         const Eigen::Vector3d& d_W) {
  return PeakMedianChange(samples, start, v, w, &WristSample::force_W_N,
                          [&d_W](Eigen::Vector3d dF) {
                            dF -= std::max(0.0, dF.dot(d_W)) * d_W;
                            return dF.norm();
                          });
}

ExpectedHandLoad ExpectHandLoad(const Run& run, const SeenScene& decision, int T, int S) {
  ExpectedHandLoad out;
  const std::optional<Eigen::Vector3d> p_OG = run.grasp_point_O();
  if (S < 0 || T < 0 || !p_OG) return out;
  const Scene& seen = decision.scene;
  const int s = decision.match.SeenOf(S);
  const int t = decision.match.SeenOf(T);
  if (s < 0 || t < 0 || seen.objects[s].is_static) return out;
  const std::vector<Contact> contacts = ComputeContacts(seen, ContactOptions{});
  const Eigen::Vector3d p_WG = seen.objects[s].X_WB() * *p_OG;
  HandLoadOptions nominal;
  const HandLoad load = LeastHandLoad(seen, contacts, s, p_WG, t, nominal);
  HandLoadOptions pessimistic = nominal;
  pessimistic.mu = 0.3;
  const HandLoad low = LeastHandLoad(seen, contacts, s, p_WG, t, pessimistic);
  HandLoadOptions whole = nominal;
  whole.whole_scene = true;
  const HandLoad all = LeastHandLoad(seen, contacts, s, p_WG, t, whole);
  const HandLoad rest = LeastHandLoad(seen, contacts, s, p_WG, -1, whole);
  if (!load.ok || !low.ok || !all.ok || !rest.ok) return out;
  out.whole_force_W_N = all.force_W_N;
  out.whole_force_N = all.force_W_N.norm();
  out.whole_rest_force_N = rest.force_W_N.norm();
  out.valid = true;
  out.force_W_N = load.force_W_N;
  out.force_N = load.force_W_N.norm();
  out.torque_Nm = load.torque_W_Nm.norm();
  out.force_mu_min_N = low.force_W_N.norm();
  return out;
}

namespace {

// The candidate readings tried on calibration (SensorReading::candidates), raw: forces in N,
// torques in N m, and the expected hand load (ExpectHandLoad). A late baseline takes the
// median over the last second before the action (kSecond samples) instead of filter.w
// samples, when the grip has settled (`late`: EndWrenchChange against it); a long end window
// the last second of the run. dF_W: EndMedianChange of force_W_N over (v, w).
constexpr int kSecond = 33;
std::map<std::string, double> CandidateReadings(const std::vector<WristSample>& samples,
                                                std::size_t start, int v, int w, double S_weight_N,
                                                const ExpectedHandLoad& expected,
                                                const WrenchChange& late,
                                                const Eigen::Vector3d& dF_W) {
  std::map<std::string, double> out;
  out["S_weight_N"] = S_weight_N;
  out["end_force_late_N"] = late.force_N;
  out["end_force_long_N"] =
      EndMedianChange(samples, start, kSecond, w, &WristSample::force_S_N).norm();
  out["end_torque_Nm"] = EndMedianChange(samples, start, v, w, &WristSample::torque_S_Nm).norm();
  out["end_torque_late_Nm"] = late.torque_Nm;
  out["end_force_down_N"] = dF_W.dot(Eigen::Vector3d(0, 0, -1));
  out["expected_valid"] = expected.valid ? 1.0 : 0.0;
  out["expected_force_N"] = expected.force_N;
  out["expected_force_mu_min_N"] = expected.force_mu_min_N;
  out["expected_torque_Nm"] = expected.torque_Nm;
  out["expected_whole_force_N"] = expected.whole_force_N;
  out["expected_whole_rest_force_N"] = expected.whole_rest_force_N;
  // The hand feels S's pull, minus the hand's force on S: the change along it.
  out["end_force_along_expected_N"] =
      expected.force_N > 0 ? -dF_W.dot(expected.force_W_N) / expected.force_N : 0.0;
  out["end_force_along_whole_N"] =
      expected.whole_force_N > 0 ? -dF_W.dot(expected.whole_force_W_N) / expected.whole_force_N
                                 : 0.0;
  return out;
}

}  // namespace

namespace {

// Where the securing hand holds S, in its wrist sensor's frame (m): the grip's palm-fixed
// point (Run::grasp_point_P) through the hand's fixed transform from sensor to palm (the hand
// hangs rigidly from the sensor, so any joint values give it); zero without a grip (the
// torque is then taken about the sensor origin).
Eigen::Vector3d GripPoint_S(const Run& run) {
  const std::optional<Eigen::Vector3d> p_PG = run.grasp_point_P();
  if (!p_PG || !run.sensor()) return Eigen::Vector3d::Zero();
  const Hand hand = run.sensor()->hand();
  const RobotDescription& d = run.kin().description();
  const Eigen::VectorXd q = d.MidRange();
  const Eigen::Isometry3d X_SP =
      run.kin().LinkPose(d.SensorLink(hand), q).inverse() * run.kin().PalmPose(hand, q);
  return X_SP * *p_PG;
}

}  // namespace

SensorReading ReadSensor(const Run& run, const ManipulationOptions& options, double S_weight_N,
                         const LoadDirections& directions, const ExpectedHandLoad& expected) {
  SensorReading out;
  out.F_max_N = options.filter.F_max_units * options.sensor.scale_N_per_unit;
  if (!run.filter()) return out;
  out.peak_filtered_force_units = run.filter()->peak();
  out.peak_filtered_force_N = out.peak_filtered_force_units * options.sensor.scale_N_per_unit;
  out.detection_time_s = run.detection_time_s();
  out.trace = run.trace();
  out.held_trace = run.held_trace();
  out.action_sample = run.action_sample();
  out.expected_force_W_N = expected.force_W_N;
  out.expected_whole_force_W_N = expected.whole_force_W_N;
  // The load-change signal against S's weight.
  out.S_weight_N = S_weight_N;
  out.peak_load_change_N = PeakLoadChange_N(run.sensor()->samples(), run.action_sample(),
                                            options.filter.v, options.filter.w);
  out.peak_load_fraction = S_weight_N > 0 ? out.peak_load_change_N / S_weight_N : 0.0;
  out.peak_load_down_N = PeakLoadRiseDown_N(run.sensor()->samples(), run.action_sample(),
                                            options.filter.v, options.filter.w);
  out.peak_load_down_fraction = S_weight_N > 0 ? out.peak_load_down_N / S_weight_N : 0.0;
  out.peak_load_support_N =
      PeakLoadAlong_N(run.sensor()->samples(), run.action_sample(), options.filter.v,
                      options.filter.w, directions.support_W);
  out.peak_load_support_fraction = S_weight_N > 0 ? out.peak_load_support_N / S_weight_N : 0.0;
  out.peak_load_off_push_N =
      PeakLoadOffPush_N(run.sensor()->samples(), run.action_sample(), options.filter.v,
                        options.filter.w, directions.push_W);
  out.peak_load_off_push_fraction = S_weight_N > 0 ? out.peak_load_off_push_N / S_weight_N : 0.0;
  out.end_load_change_N = EndLoadChange_N(run.sensor()->samples(), run.action_sample(),
                                          options.filter.v, options.filter.w);
  out.end_load_fraction = S_weight_N > 0 ? out.end_load_change_N / S_weight_N : 0.0;
  // The medians the detection signal and the candidates share, each computed once.
  const int baseline_samples = std::max(
      1, static_cast<int>(std::lround(options.detection_baseline_s * options.sensor.rate_Hz)));
  const WrenchChange wrench =
      EndWrenchChange(run.sensor()->samples(), run.action_sample(), options.filter.v,
                      baseline_samples, S_weight_N, kGripRadius_m);
  const WrenchChange late =
      baseline_samples == kSecond
          ? wrench
          : EndWrenchChange(run.sensor()->samples(), run.action_sample(), options.filter.v, kSecond,
                            S_weight_N, kGripRadius_m);
  const Eigen::Vector3d dF_W =
      EndMedianChange(run.sensor()->samples(), run.action_sample(), options.filter.v,
                      options.filter.w, &WristSample::force_W_N);
  out.candidates = CandidateReadings(run.sensor()->samples(), run.action_sample(), options.filter.v,
                                     options.filter.w, S_weight_N, expected, late, dF_W);
  // The torque about the grip point (EndWrenchChange with the grip point), late baseline.
  const WrenchChange at_grip =
      EndWrenchChange(run.sensor()->samples(), run.action_sample(), options.filter.v, kSecond,
                      S_weight_N, kGripRadius_m, GripPoint_S(run));
  out.candidates["end_torque_grip_late_Nm"] = at_grip.torque_Nm;
  out.end_force_change_late_N = wrench.force_N;
  out.end_torque_change_late_Nm = wrench.torque_Nm;
  out.end_wrench_fraction = wrench.fraction;
  out.end_expected_fraction = LoadFractionAlong(dF_W, expected.whole_force_W_N, S_weight_N,
                                                options.expected_load_floor_fraction);
  out.detection_fraction = std::max(out.end_wrench_fraction, out.end_expected_fraction);
  out.fall_detected = out.detection_fraction > options.load_fraction_threshold;
  return out;
}

}  // namespace supportbench
