#include "robot/safe_manipulation.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/check.h"
#include "core/contacts.h"
#include "core/ud.h"
#include "robot/collision_model.h"
#include "robot/manipulation_geometry.h"
#include "robot/motion_plan.h"
#include "robot/robot_model.h"

namespace supportbench {
namespace {

using namespace manipulation;  // NOLINT: the shared palm and extent helpers
constexpr double kPi = 3.14159265358979323846;
using Vec2 = Eigen::Vector2d;
using Polygon = Polygon2;

// The object's vertical projection onto the table plane (core/ud.h; gravity is -z_W here).
Polygon Footprint(const Object& o) { return ProjectToGround(o, Eigen::Vector3d(0, 0, -1), 48); }

// Corners and edge samples of the hand's footprint (palm up or palm down, fingers along f).
Polygon HandFootprint(const Vec2& c, const Vec2& f) {
  const Vec2 s(-f.y(), f.x());
  Polygon out;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      out.push_back(c + f * (kHandHalfLength_m * i / 2.0) + s * (kHandHalfWidth_m * j / 2.0));
    }
  }
  return out;
}

// A joint path through waypoints, timed by a minimum-jerk profile along its whole length.
class JointPath {
 public:
  JointPath(std::vector<Eigen::VectorXd> q, const Eigen::VectorXd& velocity_limit,
            double speed_fraction, double palm_length_m, double palm_speed_mps, double t0_s)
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
  double end_time_s() const { return t0_s_ + duration_s_; }

  // Position and velocity at time t_s.
  void At(double t_s, Eigen::VectorXd* q, Eigen::VectorXd* qd) const {
    const double tau = std::clamp((t_s - t0_s_) / duration_s_, 0.0, 1.0);
    const double u = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
    const double du = 30 * tau * tau * (1 - tau) * (1 - tau) / duration_s_;
    const double L = s_.back();
    if (q_.size() < 2 || L <= 0) {
      *q = q_.back();
      *qd = Eigen::VectorXd::Zero(q_.back().size());
      return;
    }
    const double s = u * L;
    size_t i = std::upper_bound(s_.begin(), s_.end(), s) - s_.begin();
    i = std::clamp<size_t>(i, 1, q_.size() - 1);
    const double seg = s_[i] - s_[i - 1];
    const double a = seg > 0 ? (s - s_[i - 1]) / seg : 1.0;
    *q = q_[i - 1] + a * (q_[i] - q_[i - 1]);
    *qd = seg > 0 ? Eigen::VectorXd((q_[i] - q_[i - 1]) / seg * L * du)
                  : Eigen::VectorXd::Zero(q->size());
  }

 private:
  std::vector<Eigen::VectorXd> q_;
  std::vector<double> s_;
  double t0_s_;
  double duration_s_ = 0;
};

// One run: the scene world, the robot in it, the securing sensor and the commanded palm poses.
class Run {
 public:
  Run(const Scene& scene, const ManipulationOptions& options)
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
  ~Run() {
    if (weld_) sim_.world()->removeMultiBodyConstraint(weld_.get());
    weld_.reset();
    robot_.reset();
  }

  SimWorld& sim() { return sim_; }
  RobotModel& robot() { return *robot_; }
  const Kinematics& kin() const { return robot_->kinematics(); }

  // Places the robot at q (before anything moves).
  void Reset(const Eigen::VectorXd& q) {
    robot_->ResetJointPositions(q);
    q_ = q;
  }

  // Tracks a planned segment with the motors, then holds its end for hold_s.
  void Execute(const Segment& seg, std::vector<MotionPhase>* phases) {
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

  // Holds the current joint goal for `seconds`.
  void Hold(double seconds) {
    robot_->SetJointTargets(q_);
    const double end = sim_.time_s() + seconds;
    while (sim_.time_s() < end - 1e-12) Step();
  }

  // Holds the current joint goal for at most max_s: ends, no earlier than min_observe_s, at
  // the end of a rest_window_s window over which no object moved faster than rest_speed_mps or
  // turned faster than rest_deg_per_s on average (pose change over the window: per-step
  // velocities of resting bodies jitter in Bullet).
  void Observe(double max_s) {
    robot_->SetJointTargets(q_);
    const double t0 = sim_.time_s(), end = t0 + max_s;
    std::vector<Eigen::Isometry3d> window_start = Poses();
    double window_t0 = t0;
    while (sim_.time_s() < end - 1e-12) {
      Step();
      if (sim_.time_s() - window_t0 < options_.rest_window_s - 1e-12) continue;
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

  // Per object: robot parts that touched it so far (bit 0 left hand, 1 right hand, 2 others).
  const std::vector<unsigned>& robot_contacts() const { return robot_contacts_; }
  static unsigned HandBit(Hand hand) { return hand == Hand::kLeft ? 1u : 2u; }

  // Switches the filtered sensor on at the securing hand.
  void StartSensor(Hand hand) {
    sensor_ = std::make_unique<WristSensor>(*robot_, hand, options_.sensor, sim_.time_s());
    filter_ = std::make_unique<MedianDerivativeFilter>(options_.filter);
  }
  const MedianDerivativeFilter* filter() const { return filter_.get(); }
  const std::vector<ForceTraceSample>& trace() const { return trace_; }
  double detection_time_s() const { return detection_time_s_; }

  // Welds object `index` to the palm of `hand` at their current relative pose.
  void Weld(Hand hand, int index) {
    btMultiBody* mb = robot_->multibody();
    const int link = robot_->LinkIndex(robot_->description().PalmLink(hand));
    const btTransform X_WL = mb->getLink(link).m_cachedWorldTransform;
    btRigidBody* body = sim_.body(index);
    const btTransform X_WO = body->getWorldTransform();
    const btVector3 pivot_L = X_WL.inverse() * X_WO.getOrigin();
    const btMatrix3x3 R_LO = X_WL.getBasis().transpose() * X_WO.getBasis();
    weld_ = std::make_unique<btMultiBodyFixedConstraint>(
        mb, link, body, pivot_L, btVector3(0, 0, 0), R_LO, btMatrix3x3::getIdentity());
    weld_->setMaxAppliedImpulse(1000.0);
    sim_.world()->addMultiBodyConstraint(weld_.get());
    welded_ = index;
  }
  int welded() const { return welded_; }

  // Names of everything touching each scene object, from the contact manifolds.
  std::vector<std::set<std::string>> Touches(const Scene& scene) const {
    std::vector<std::set<std::string>> out(scene.objects.size());
    auto name = [&](const btCollisionObject* o) -> std::string {
      const int i = SimWorld::ObjectIndexOf(o);
      if (i >= 0) return scene.objects[i].id;
      for (Hand h : {Hand::kLeft, Hand::kRight}) {
        if (o == robot_->HandCollider(h)) return HandNodeName(h);
      }
      return "robot";
    };
    btDispatcher* dispatcher = sim_.world()->getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      bool touching = false;
      for (int c = 0; c < manifold->getNumContacts(); ++c) {
        touching =
            touching || manifold->getContactPoint(c).getDistance() < options_.touch_distance_m;
      }
      if (!touching) continue;
      const int a = SimWorld::ObjectIndexOf(manifold->getBody0());
      const int b = SimWorld::ObjectIndexOf(manifold->getBody1());
      if (a >= 0) out[a].insert(name(manifold->getBody1()));
      if (b >= 0) out[b].insert(name(manifold->getBody0()));
    }
    return out;
  }

 private:
  // Poses of the dynamic objects (static ones as identity).
  std::vector<Eigen::Isometry3d> Poses() const {
    std::vector<Eigen::Isometry3d> out(sim_.num_objects(), Eigen::Isometry3d::Identity());
    for (int i = 0; i < sim_.num_objects(); ++i) {
      if (sim_.body(i) && sim_.body(i)->getInvMass() > 0) out[i] = sim_.X_WB(i);
    }
    return out;
  }

  // Adds the robot parts touching objects now to robot_contacts_.
  void RecordRobotContacts() {
    btDispatcher* dispatcher = sim_.world()->getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const int a = SimWorld::ObjectIndexOf(manifold->getBody0());
      const int b = SimWorld::ObjectIndexOf(manifold->getBody1());
      if ((a >= 0) == (b >= 0)) continue;  // object-object or robot-robot
      bool touching = false;
      for (int c = 0; c < manifold->getNumContacts(); ++c) {
        touching =
            touching || manifold->getContactPoint(c).getDistance() < options_.touch_distance_m;
      }
      if (!touching) continue;
      const btCollisionObject* part = a >= 0 ? manifold->getBody1() : manifold->getBody0();
      unsigned bit = 4u;
      for (Hand h : {Hand::kLeft, Hand::kRight}) {
        if (part == robot_->HandCollider(h)) bit = HandBit(h);
      }
      robot_contacts_[a >= 0 ? a : b] |= bit;
    }
  }

  // One physics step, the robot's contacts and, with the sensor on, one sensor update and
  // filter push.
  void Step() {
    sim_.Step();
    RecordRobotContacts();
    if (!sensor_) return;
    if (const auto s = sensor_->Update(sim_.time_s())) {
      const double f_hat = filter_->Push(s->value);
      trace_.push_back({s->t_s, s->force_down_N, f_hat});
      if (filter_->detected() && detection_time_s_ < 0) detection_time_s_ = s->t_s;
    }
  }

  ManipulationOptions options_;
  SimWorld sim_;
  std::unique_ptr<RobotModel> robot_;
  Eigen::VectorXd q_;
  std::unique_ptr<WristSensor> sensor_;
  std::unique_ptr<MedianDerivativeFilter> filter_;
  std::vector<ForceTraceSample> trace_;
  double detection_time_s_ = -1;
  std::unique_ptr<btMultiBodyFixedConstraint> weld_;
  int welded_ = -1;
  std::vector<unsigned> robot_contacts_;
};

// Lines of "; "-joined reasons.
std::string Join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

void CheckIndex(const Scene& scene, int index, const char* what) {
  const int n = static_cast<int>(scene.objects.size());
  ThrowUnless(index >= 0 && index < n, std::string("Manipulate: ") + what + " index",
              "within a scene of " + std::to_string(n) + " objects", index);
}

// S's support situation for CalculateSecurePose: its footprint and its supporters' (objects
// other than T whose top is at S's bottom), the centroids of the whole footprint and of the
// covered part, the tip direction u (from the covered part to S's centroid; when balanced,
// away from T) and the uncovered fraction of the footprint.
struct SupportOfS {
  Polygon foot_S;
  std::vector<Polygon> supporters;
  double z_bottom_S = 0;
  Vec2 c_S = Vec2::Zero(), c_cov = Vec2::Zero(), u = Vec2::UnitY();
  double uncovered_fraction = 0;
};

SupportOfS AnalyseSupport(const Scene& scene, int secured, int target, const SecurePoseConfig& c) {
  const Object& S = scene.objects[secured];
  SupportOfS out;
  out.foot_S = Footprint(S);
  out.z_bottom_S = MinZ(S);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == secured || j == target) continue;
    const double top = MaxZ(scene.objects[j]);
    if (std::abs(top - out.z_bottom_S) < c.supporter_band_m) {
      out.supporters.push_back(Footprint(scene.objects[j]));
    }
  }
  // Grid over S's footprint: centroid of the whole and of the covered part.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Vec2& p : out.foot_S) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  Vec2 sum_all = Vec2::Zero(), sum_cov = Vec2::Zero();
  int n_all = 0, n_cov = 0;
  for (double x = x0 + c.grid_step_m / 2; x < x1; x += c.grid_step_m) {
    for (double y = y0 + c.grid_step_m / 2; y < y1; y += c.grid_step_m) {
      const Vec2 p(x, y);
      if (!Inside(out.foot_S, p)) continue;
      sum_all += p, ++n_all;
      bool covered = false;
      for (const Polygon& f : out.supporters) covered = covered || Inside(f, p);
      if (covered) sum_cov += p, ++n_cov;
    }
  }
  out.c_S = n_all ? Vec2(sum_all / n_all) : Vec2(S.position_WB.x(), S.position_WB.y());
  const Vec2 p_T(scene.objects[target].position_WB.x(), scene.objects[target].position_WB.y());
  out.uncovered_fraction = n_all ? 1.0 - static_cast<double>(n_cov) / n_all : 0.0;
  Vec2 u = n_cov ? Vec2(out.c_S - sum_cov / n_cov) : Vec2(out.c_S - p_T);
  if (u.norm() < c.balanced_m) u = out.c_S - p_T;
  if (u.norm() < 1e-6) u = Vec2(0, 1);
  out.u = u.normalized();
  out.c_cov = n_cov ? Vec2(sum_cov / n_cov) : out.c_S;
  return out;
}

// Whether the hand (palm up, fingers f, palm at height z) centred at c stays clear of every
// object but S by clearance_m; z_top raises the checked band (vertical descents).
bool HandClearUnder(const Scene& scene, int secured, const Vec2& c, const Vec2& f, double z,
                    double z_top, const SecurePoseConfig& cfg) {
  const Polygon hand_foot = HandFootprint(c, f);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == secured) continue;
    const Object& o = scene.objects[j];
    if (MaxZ(o) + cfg.clearance_m < z - kHandThickness_m || MinZ(o) - cfg.clearance_m > z_top) {
      continue;
    }
    const Polygon foot = Footprint(o);
    for (const Vec2& p : hand_foot) {
      if (Inside(foot, p, cfg.clearance_m)) return false;
    }
  }
  return true;
}

// The palm up under S's overhang with clear approaches, or nothing when there is no room.
std::optional<SecurePose> UnderOverhang(const Scene& scene, int secured, const SupportOfS& a,
                                        Hand hand, double finger_yaw_rad,
                                        const ManipulationOptions& options) {
  const SecurePoseConfig& cfg = options.secure;
  const Vec2& u = a.u;
  // Palm up, fingers at the requested yaw; the hand's half extent along u.
  const Eigen::Vector3d f3 = Yaw(finger_yaw_rad);
  const Vec2 f(f3.x(), f3.y());
  const double h_u = std::abs(f.dot(u)) * kHandHalfLength_m +
                     std::abs(f.x() * u.y() - f.y() * u.x()) * kHandHalfWidth_m;
  double s_far = -1e9, s_edge = -1e9;
  for (const Vec2& p : a.foot_S) s_far = std::max(s_far, (p - a.c_cov).dot(u));
  for (const Polygon& f_sup : a.supporters) {
    for (const Vec2& p : f_sup) {
      if (Inside(a.foot_S, p, cfg.edge_margin_m)) s_edge = std::max(s_edge, (p - a.c_cov).dot(u));
    }
  }
  if (s_edge < -1e8) s_edge = 0;
  const double s_star = std::max(s_far - h_u - cfg.edge_margin_m, s_edge + h_u + cfg.edge_margin_m);
  const Vec2 lateral = (a.c_S - a.c_cov) - (a.c_S - a.c_cov).dot(u) * u;
  const Vec2 p_palm = a.c_cov + lateral + s_star * u;
  const double z_palm = a.z_bottom_S - options.secure_gap_m;
  const bool room = a.uncovered_fraction > cfg.min_uncovered_fraction && s_star <= s_far &&
                    Inside(a.foot_S, p_palm) &&
                    HandClearUnder(scene, secured, p_palm, f, z_palm, z_palm, cfg);
  if (!room) return std::nullopt;

  SecurePose out;
  out.X_WP =
      PalmFrame(Eigen::Vector3d(p_palm.x(), p_palm.y(), z_palm), Eigen::Vector3d::UnitZ(), f3);
  out.how = "under the overhang";
  // Approach directions: from the robot, beyond the overhang, from the securing hand's side.
  const Eigen::Vector3d back_W = -(options.X_WB.linear() * Eigen::Vector3d::UnitX());
  const Eigen::Vector3d side_W =
      options.X_WB.linear() * Eigen::Vector3d::UnitY() * (hand == Hand::kLeft ? 1.0 : -1.0);
  for (const Vec2& v :
       {Vec2(back_W.x(), back_W.y()).normalized(), u, Vec2(side_W.x(), side_W.y()).normalized()}) {
    // Slide out along v until the hand clears S's footprint; the whole path must be clear,
    // and so must the vertical descent at its end.
    bool ok = true;
    double t = 0;
    for (; t < cfg.approach_max_m && ok; t += cfg.approach_step_m) {
      const Vec2 c = p_palm + t * v;
      ok = HandClearUnder(scene, secured, c, f, z_palm, z_palm, cfg);
      bool outside = true;
      for (const Vec2& p : HandFootprint(c, f)) {
        outside = outside && !Inside(a.foot_S, p, cfg.approach_outside_m);
      }
      if (outside) break;
    }
    const Vec2 end = p_palm + t * v;
    if (ok && t < cfg.approach_max_m &&
        HandClearUnder(scene, secured, end, f, z_palm, options.ready_height_m, cfg)) {
      out.approaches_W.emplace_back(end.x(), end.y(), z_palm);
    }
  }
  if (out.approaches_W.empty()) return std::nullopt;
  return out;
}

// The palm beside S on the tip side, facing S, fingers horizontal.
SecurePose Beside(const Object& S, const Vec2& u, double finger_yaw_rad,
                  const ManipulationOptions& options) {
  const Eigen::Vector3d u3(u.x(), u.y(), 0);
  const double reach = Extent(S, u3) + options.secure_gap_m;
  const double z = std::max(S.position_WB.z(), kHandHalfWidth_m + options.secure.beside_floor_m);
  const Eigen::Vector3d p = Eigen::Vector3d(S.position_WB.x(), S.position_WB.y(), z) + reach * u3;
  SecurePose out;
  out.X_WP = PalmFrame(p, -u3, Fingers(-u3, finger_yaw_rad));
  out.approaches_W = {p + options.secure.beside_approach_m * u3};
  out.how = "beside";
  return out;
}

}  // namespace

const char* ManipulationModeName(ManipulationMode mode) {
  switch (mode) {
    case ManipulationMode::kAuto:
      return "auto";
    case ManipulationMode::kSafe:
      return "safe";
    case ManipulationMode::kNaive:
      return "naive";
  }
  return "auto";
}

ManipulationMode ParseManipulationMode(const std::string& name) {
  if (name == "auto") return ManipulationMode::kAuto;
  if (name == "safe") return ManipulationMode::kSafe;
  if (name == "naive") return ManipulationMode::kNaive;
  throw std::invalid_argument("unknown mode \"" + name + "\" (expected auto, safe or naive)");
}

std::string HandNodeName(Hand hand) { return std::string("hand_") + HandName(hand); }

void ManipulationOptions::Validate() const {
  const std::pair<const char*, double> positive[] = {
      {"ManipulationOptions: lift_height_m", lift_height_m},
      {"ManipulationOptions: lift_prepose_m", lift_prepose_m},
      {"ManipulationOptions: push_distance_m", push_distance_m},
      {"ManipulationOptions: push_prepose_m", push_prepose_m},
      {"ManipulationOptions: secure_gap_m", secure_gap_m},
      {"ManipulationOptions: ready_height_m", ready_height_m},
      {"ManipulationOptions: transit_clearance_m", transit_clearance_m},
      {"ManipulationOptions: palm_speed_mps", palm_speed_mps},
      {"ManipulationOptions: action_palm_speed_mps", action_palm_speed_mps},
      {"ManipulationOptions: approach_palm_speed_mps", approach_palm_speed_mps},
      {"ManipulationOptions: waypoint_spacing_m", waypoint_spacing_m},
      {"ManipulationOptions: moved_m", moved_m},
      {"ManipulationOptions: moved_deg", moved_deg},
      {"ManipulationOptions: touch_distance_m", touch_distance_m},
      {"ManipulationOptions: push_floor_m", push_floor_m},
      {"ManipulationOptions: approach_clearance_m", approach_clearance_m},
      {"ManipulationOptions: rest_window_s", rest_window_s},
      {"ManipulationOptions: rest_speed_mps", rest_speed_mps},
      {"ManipulationOptions: rest_deg_per_s", rest_deg_per_s}};
  for (const auto& [field, v] : positive) {
    ThrowUnless(v > 0 && std::isfinite(v), field, "finite and > 0", v);
  }
  ThrowUnless(std::isfinite(push_below_com_m), "ManipulationOptions: push_below_com_m", "finite",
              push_below_com_m);
  ThrowUnless(speed_fraction > 0 && speed_fraction <= 1, "ManipulationOptions: speed_fraction",
              "in (0, 1]", speed_fraction);
  const std::pair<const char*, double> non_negative[] = {
      {"ManipulationOptions: settle_s", settle_s},
      {"ManipulationOptions: hold_s", hold_s},
      {"ManipulationOptions: observe_s", observe_s},
      {"ManipulationOptions: min_observe_s", min_observe_s}};
  for (const auto& [field, v] : non_negative) ThrowUnless(v >= 0, field, ">= 0", v);
  ThrowUnless(filter_warmup_extra >= 0, "ManipulationOptions: filter_warmup_extra", ">= 0",
              filter_warmup_extra);
  ThrowUnless(waypoint_ik_restarts >= 0, "ManipulationOptions: waypoint_ik_restarts", ">= 0",
              waypoint_ik_restarts);
  secure.Validate();
  sensor.Validate();
  filter.Validate();
  ik.Validate();
  planner.Validate();
}

void SecurePoseConfig::Validate() const {
  const std::pair<const char*, double> fields[] = {
      {"supporter_band_m", supporter_band_m},
      {"grid_step_m", grid_step_m},
      {"balanced_m", balanced_m},
      {"edge_margin_m", edge_margin_m},
      {"clearance_m", clearance_m},
      {"approach_step_m", approach_step_m},
      {"approach_max_m", approach_max_m},
      {"approach_outside_m", approach_outside_m},
      {"beside_floor_m", beside_floor_m},
      {"beside_approach_m", beside_approach_m},
      {"min_uncovered_fraction", min_uncovered_fraction}};
  for (const auto& [name, v] : fields) {
    ThrowUnless(v > 0 && std::isfinite(v), std::string("SecurePoseConfig: ") + name,
                "finite and > 0", v);
  }
}

std::pair<Hand, Hand> ChooseHands(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WT) {
  // Right of the base is -y in the base frame (the robot faces +x_B).
  const Eigen::Vector3d p_BT = X_WB.inverse() * p_WT;
  return p_BT.y() <= 0 ? std::make_pair(Hand::kRight, Hand::kLeft)
                       : std::make_pair(Hand::kLeft, Hand::kRight);
}

Eigen::Vector3d HorizontalDirection(const Eigen::Vector3d& direction_W) {
  const Eigen::Vector3d d(direction_W.x(), direction_W.y(), 0);
  if (!(d.norm() > 1e-6 * std::max(1.0, direction_W.norm())) || !direction_W.allFinite()) {
    throw std::invalid_argument("push direction " + Str(direction_W) + " has no horizontal part");
  }
  return d.normalized();
}

SecurePose CalculateSecurePose(const Scene& scene, int secured, int target, Hand hand,
                               double finger_yaw_rad, const ManipulationOptions& options) {
  const SupportOfS a = AnalyseSupport(scene, secured, target, options.secure);
  if (auto under = UnderOverhang(scene, secured, a, hand, finger_yaw_rad, options)) {
    return *under;
  }
  return Beside(scene.objects[secured], a.u, finger_yaw_rad, options);
}

Eigen::Isometry3d CalculateTargetPose(const Scene& scene, const ManipulationTask& task,
                                      Hand /*hand*/, double finger_yaw_rad,
                                      const ManipulationOptions& options) {
  const Object& T = scene.objects[task.target];
  if (task.action == ActionType::kLift) {
    // Palm down on T's top, at T's horizontal centre.
    const Eigen::Vector3d p(T.position_WB.x(), T.position_WB.y(),
                            MaxZ(T) + options.grasp_clearance_m);
    return PalmFrame(p, -Eigen::Vector3d::UnitZ(), Yaw(finger_yaw_rad));
  }
  // Push: palm facing d against T's face opposite d, fingers horizontal (turned by the yaw),
  // below T's centre of mass unless that would bring the hand's lower edge down to what T
  // rests on.
  const Eigen::Vector3d d = HorizontalDirection(task.direction_W);
  Eigen::Vector3d p = T.position_WB - (Extent(T, -d) + options.push_clearance_m) * d;
  const double half_height = std::abs(std::cos(finger_yaw_rad)) * kHandHalfWidth_m +
                             std::abs(std::sin(finger_yaw_rad)) * kHandHalfLength_m;
  const double z_com = (T.X_WB() * T.p_BoBcm_B).z();
  p.z() = std::max(MinZ(T) + half_height + options.push_floor_m, z_com - options.push_below_com_m);
  return PalmFrame(p, d, Fingers(d, finger_yaw_rad));
}

Eigen::Isometry3d CalculatePrepose(const ManipulationTask& task, const Eigen::Isometry3d& X_WP_T,
                                   const ManipulationOptions& options) {
  Eigen::Isometry3d X = X_WP_T;
  if (task.action == ActionType::kLift) {
    X.translation().z() += options.lift_prepose_m;
  } else {
    X.translation() -= options.push_prepose_m * HorizontalDirection(task.direction_W);
  }
  return X;
}

int DefaultFrom(const SupportGraph& graph, int target) {
  int any = -1;
  for (int p : graph.Predecessors(target)) {
    if (graph.nodes()[p].rfind("hand_", 0) == 0) continue;
    if (graph.Kind(p, target) == EdgeKind::kCertain) return p;
    if (any < 0) any = p;
  }
  return any;
}

namespace {

// What Decide settles: whether anything moves, and the object Algorithm 1 secures (-1: none).
struct Decision {
  bool act = true;
  int secured = -1;
};

// Decide: the action check on `graph` and the mode give refusal, one hand or Algorithm 1.
// Fills r->check, why, safe_strategy, secured_object and not_secured.
Decision Decide(const Scene& scene, const SupportGraph& graph, const ManipulationTask& task,
                ManipulationMode mode, ManipulationResult* r) {
  std::vector<bool> is_static;
  for (const Object& o : scene.objects) is_static.push_back(o.is_static);
  r->check = CheckAction(graph, task.action, task.target, task.from, is_static);
  const std::string verdict = ActionVerdictName(r->check.verdict);
  Decision d;
  if (mode == ManipulationMode::kAuto && r->check.verdict == ActionVerdict::kRefused) {
    r->why = "action check: refused: " + Join(r->check.reasons);
    d.act = false;
    return d;
  }
  const bool safe =
      mode == ManipulationMode::kSafe ||
      (mode == ManipulationMode::kAuto && r->check.verdict == ActionVerdict::kUnsafe &&
       !r->check.objects_to_secure.empty());
  if (!safe) {
    r->why =
        mode == ManipulationMode::kNaive
            ? "mode naive: one hand (action check: " + verdict + ")"
            : "action check: " + verdict + ": " +
                  (r->check.reasons.empty() ? std::string("preconditions hold on certain edges")
                                            : Join(r->check.reasons)) +
                  "; one hand";
    return d;
  }
  d.secured = task.secure >= 0 ? task.secure : r->check.objects_to_secure.front();
  CheckIndex(scene, d.secured, "secured object");
  for (int o : r->check.objects_to_secure) {
    if (o != d.secured) r->not_secured.push_back(o);
  }
  r->safe_strategy = true;
  r->secured_object = d.secured;
  r->why = mode == ManipulationMode::kSafe
               ? "mode safe: Algorithm 1 forced, securing " + scene.objects[d.secured].id
               : "action check: unsafe: " + Join(r->check.reasons) + "; Algorithm 1 secures " +
                     scene.objects[d.secured].id;
  if (!r->not_secured.empty()) {
    std::string others;
    for (int o : r->not_secured) others += (others.empty() ? "" : ", ") + scene.objects[o].id;
    r->why += " (also at risk, not secured: " + others + ")";
  }
  if (scene.objects[d.secured].is_static) {
    r->feasible = false;
    r->why += "; infeasible: secured object " + scene.objects[d.secured].id + " is static";
    d.act = false;
  }
  return d;
}

// Execute: MoveBody, CreateFilteredForceTorqueSensor(H_S) filled before the action starts,
// ExecuteAction(a, p_T) (approach, weld when lifting, raise or push), then observation.
void Execute(Run& run, const Scene& scene, const MotionPlan& plan, const ManipulationTask& task,
             int S, Hand H_T, Hand H_S, const ManipulationOptions& options, ManipulationResult* r) {
  // The first MoveBody segment runs at transit height; skipped when nothing reaches up there.
  double top_m = -std::numeric_limits<double>::infinity();
  for (const Object& o : scene.objects) {
    if (!o.is_static) top_m = std::max(top_m, MaxZ(o));
  }
  const bool skip_transit = options.start_above_pile && plan.first_segment_above_pile &&
                            plan.move_body > 1 &&
                            top_m < options.ready_height_m - options.transit_clearance_m;
  run.Reset(skip_transit ? plan.segments[0].q.back() : plan.q_ready);
  run.Hold(options.settle_s);
  for (int k = skip_transit ? 1 : 0; k < plan.move_body; ++k) {
    run.Execute(plan.segments[k], &r->phases);
  }
  const double sensor_on_s = run.sim().time_s();
  if (S >= 0) run.StartSensor(H_S);
  r->action_start_s = run.sim().time_s();
  run.Execute(plan.segments[plan.move_body], &r->phases);
  if (S >= 0) {
    const double warmup_s =
        (options.filter.w + options.filter_warmup_extra) / options.sensor.rate_Hz;
    run.Hold(std::max(0.0, sensor_on_s + warmup_s - run.sim().time_s()));
  }
  if (task.action == ActionType::kLift) run.Weld(H_T, task.target);
  run.Execute(plan.segments[plan.move_body + 1], &r->phases);
  run.Observe(options.observe_s);
  r->executed = true;
  r->secure_how = plan.secure_how;
}

// UpdateGraphs (Algorithm 1): a detected fall adds (H_S, S) to G_new, none drops (T, S) from
// G_corr; G_new with the action's effects is the graph after the action.
void UpdateGraphs(const ManipulationTask& task, int S, Hand H_T, Hand H_S, ManipulationResult* r) {
  if (r->executed && S >= 0) {
    if (r->fall_detected) {
      const int h = r->graph_new.AddNode(HandNodeName(H_S));
      r->graph_new.AddEdge(h, S, EdgeKind::kCertain);
    } else {
      r->graph_corrected.RemoveEdge(task.target, S);
    }
  }
  r->graph_after_action = r->executed ? ApplyEffects(r->graph_new, task.action, task.target,
                                                     task.from, HandNodeName(H_T))
                                      : r->graph_new;
}

// The securing hand's filter: peak (filter units and newtons), detection and trace.
void ReadSensor(const Run& run, const ManipulationOptions& options, ManipulationResult* r) {
  r->F_max_N = options.filter.F_max_units * options.sensor.scale_N_per_unit;
  if (!run.filter()) return;
  r->peak_filtered_force_units = run.filter()->peak();
  r->peak_filtered_force_N = r->peak_filtered_force_units * options.sensor.scale_N_per_unit;
  r->fall_detected = run.filter()->peak() > options.filter.F_max_units;
  r->detection_time_s = run.detection_time_s();
  r->trace = run.trace();
}

// An object's motion from its scene pose to X_end: displacement, rotation, drop along
// gravity, and whether it moved or fell by the options' thresholds.
void MeasureMotion(const Object& obj, const Eigen::Isometry3d& X_end, const Eigen::Vector3d& g_hat,
                   const ManipulationOptions& options, ObjectOutcome* o) {
  o->displacement_m = (X_end.translation() - obj.position_WB).norm();
  o->rotation_deg =
      Eigen::AngleAxisd(obj.orientation_WB.toRotationMatrix().transpose() * X_end.linear())
          .angle() *
      180.0 / kPi;
  o->moved = o->displacement_m > options.moved_m || o->rotation_deg > options.moved_deg;
  o->drop_m = (X_end.translation() - obj.position_WB).dot(g_hat);
  o->fell = o->drop_m > options.moved_m || o->rotation_deg > options.moved_deg;
}

// AssessOutcome: per object its motion from the scene pose, whether it fell, what touches it
// now and whether the robot touched it unexpectedly; the action's own success.
void AssessOutcome(Run& run, const Scene& scene, const ManipulationTask& task, Hand H_T,
                   std::optional<Hand> H_S, const ManipulationOptions& options,
                   ManipulationResult* r) {
  const std::vector<std::set<std::string>> touches = run.Touches(scene);
  const Eigen::Vector3d g_hat = scene.gravity_W.normalized();
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    ObjectOutcome& o = r->objects[i];
    const Object& obj = scene.objects[i];
    if (!run.sim().body(i)) continue;
    MeasureMotion(obj, run.sim().X_WB(i), g_hat, options, &o);
    unsigned expected = 0;
    if (i == task.target) expected |= Run::HandBit(H_T);
    if (H_S && i == r->secured_object) expected |= Run::HandBit(*H_S);
    o.robot_contact = (run.robot_contacts()[i] & ~expected) != 0 && !obj.is_static;
    std::set<std::string> t = touches[i];
    if (run.welded() == i) t.insert(HandNodeName(H_T));
    o.touches.assign(t.begin(), t.end());
  }
  if (r->executed) {
    const Eigen::Vector3d delta =
        run.sim().X_WB(task.target).translation() - scene.objects[task.target].position_WB;
    r->action_succeeded = task.action == ActionType::kLift
                              ? delta.z() >= options.success_fraction * options.lift_height_m
                              : delta.dot(HorizontalDirection(task.direction_W)) >=
                                    options.success_fraction * options.push_distance_m;
  }
  r->simulated_s = run.sim().time_s();
}

// Input checks of Manipulate; throws std::invalid_argument naming the value.
void CheckInput(const Scene& scene, const SupportGraph& graph, const ManipulationTask& task,
                ManipulationMode mode, const ManipulationOptions& options) {
  options.Validate();
  CheckIndex(scene, task.target, "target");
  CheckIndex(scene, task.from, "from");
  if (scene.objects[task.target].is_static) {
    throw std::invalid_argument("Manipulate: target " + scene.objects[task.target].id +
                                " is static and cannot be moved");
  }
  if (task.secure >= 0) CheckIndex(scene, task.secure, "secured object");
  if (graph.num_nodes() < static_cast<int>(scene.objects.size())) {
    throw std::invalid_argument("Manipulate: graph has " + std::to_string(graph.num_nodes()) +
                                " nodes for a scene of " + std::to_string(scene.objects.size()) +
                                " objects");
  }
  if (task.action == ActionType::kPush) HorizontalDirection(task.direction_W);
  if (mode == ManipulationMode::kSafe && task.secure < 0) {
    std::vector<bool> is_static;
    for (const Object& o : scene.objects) is_static.push_back(o.is_static);
    if (CheckAction(graph, task.action, task.target, task.from, is_static)
            .objects_to_secure.empty()) {
      throw std::invalid_argument(
          "Manipulate: mode safe, but the action check names no object "
          "to secure for target " +
          scene.objects[task.target].id + " and none was given");
    }
  }
}

}  // namespace

std::vector<double> UnaidedMotionTimes(const Scene& scene, double duration_s,
                                       const ManipulationOptions& options,
                                       double check_interval_s) {
  options.Validate();
  ThrowUnless(duration_s >= 0 && std::isfinite(duration_s), "UnaidedMotionTimes: duration_s",
              "finite and >= 0", duration_s);
  ThrowUnless(check_interval_s > 0 && std::isfinite(check_interval_s),
              "UnaidedMotionTimes: check_interval_s", "finite and > 0", check_interval_s);
  // The task runs' world without the robot (at its ready pose it touches nothing; only its
  // hands collide), every body kept awake as in Run.
  SimWorld sim(scene, options.world);
  for (int i = 0; i < sim.num_objects(); ++i) {
    if (sim.body(i)) sim.body(i)->setActivationState(DISABLE_DEACTIVATION);
  }
  const Eigen::Vector3d g_hat = scene.gravity_W.normalized();
  const int n = static_cast<int>(scene.objects.size());
  std::vector<double> out(n, std::numeric_limits<double>::infinity());
  double next_check_s = 0;
  while (sim.time_s() < duration_s - 1e-12) {
    sim.Step();
    if (sim.time_s() < next_check_s - 1e-12 && sim.time_s() < duration_s - 1e-12) continue;
    next_check_s = sim.time_s() + check_interval_s;
    for (int i = 0; i < n; ++i) {
      if (!sim.body(i) || scene.objects[i].is_static || std::isfinite(out[i])) continue;
      ObjectOutcome o;
      MeasureMotion(scene.objects[i], sim.X_WB(i), g_hat, options, &o);
      if (o.moved) out[i] = sim.time_s();
    }
  }
  return out;
}

bool ActingPathClear(const Scene& scene, const ManipulationTask& task,
                     const ManipulationOptions& options, const std::vector<int>& rides_on_T) {
  CheckIndex(scene, task.target, "target");
  if (task.action == ActionType::kPush &&
      PushSweepObstacle(scene, task, rides_on_T, options) >= 0) {
    return false;
  }
  return !ActingCandidates(scene, task, options).empty();
}

namespace {

// Objects that move with T: everything T supports, directly or through others, in `graph`
// (hands and static objects excepted).
std::vector<int> RidesOn(const Scene& scene, const SupportGraph& graph, int target) {
  std::vector<int> out;
  const SupportGraph closure = graph.Closure();
  for (int j : closure.Successors(target)) {
    if (j < static_cast<int>(scene.objects.size()) && !scene.objects[j].is_static) out.push_back(j);
  }
  return out;
}

// Plan (PlanManipulation with the whole-body collision model of this scene) and Execute; a
// task without a plan is infeasible, named by its stage.
void PlanAndExecute(Run& run, const Scene& scene, const SupportGraph& graph,
                    const ManipulationTask& task, int S, const ManipulationOptions& options,
                    ManipulationResult* r) {
  RobotCollisionModel collision(run.kin());
  collision.SetObstacles(scene);
  const PlanStageResult planned = PlanManipulation(run.kin(), collision, scene, task, S,
                                                   RidesOn(scene, graph, task.target), options);
  r->planning_s = planned.planning_s;
  r->candidates_tried = planned.candidates_tried;
  r->plan_attempts = planned.attempts;
  if (!planned.plan) {
    r->feasible = false;
    r->unreachable_stage = PlanFailureName(planned.failure);
    r->why += "; infeasible: unreachable: " + r->unreachable_stage + ": " + planned.why;
    return;
  }
  const MotionPlan& plan = *planned.plan;
  r->acting = plan.acting;
  const Hand H_S = plan.acting == Hand::kLeft ? Hand::kRight : Hand::kLeft;
  if (S >= 0) r->securing = H_S;
  r->acting_candidate = plan.acting_candidate;
  Execute(run, scene, plan, task, S, plan.acting, H_S, options, r);
}

}  // namespace

ManipulationResult Manipulate(const Scene& scene, const SupportGraph& graph,
                              const ManipulationTask& task, ManipulationMode mode,
                              const ManipulationOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  CheckInput(scene, graph, task, mode, options);
  ManipulationResult r;
  r.graph_estimated = r.graph_new = r.graph_corrected = graph;
  r.objects.resize(scene.objects.size());
  r.F_max_N = options.filter.F_max_units * options.sensor.scale_N_per_unit;
  const Decision d = Decide(scene, graph, task, mode, &r);
  // The side heuristic's hands until the plan picks the arm that reaches.
  const auto hands = ChooseHands(options.X_WB, scene.objects[task.target].position_WB);
  r.acting = hands.first;
  if (d.secured >= 0) r.securing = hands.second;
  if (d.act) {
    Run run(scene, options);
    PlanAndExecute(run, scene, graph, task, d.secured, options, &r);
    ReadSensor(run, options, &r);
    AssessOutcome(run, scene, task, r.acting, r.securing, options, &r);
  }
  const Hand H_S = r.acting == Hand::kLeft ? Hand::kRight : Hand::kLeft;
  UpdateGraphs(task, d.secured, r.acting, H_S, &r);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace supportbench
