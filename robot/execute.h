// The Execute stage of a manipulation (robot/safe_manipulation.h runs Decide -> Plan ->
// Execute -> Assess): the simulated run. The robot (robot_model.h, every link colliding) joins
// a SimWorld built from the scene; its joint motors track minimum-jerk joint paths through the
// Plan stage's segments (robot/motion_plan.h). MoveBody, the securing hand's friction-limited
// grasp of S, its filtered sensor switched on before the action, ExecuteAction (approach, weld when
// lifting, raise or push), then observation until the heap is at rest.
//
// Frames: W world. Units SI; filter values in filter units (newtons / scale_N_per_unit).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "robot/motion_plan.h"
#include "robot/safe_manipulation.h"
#include "robot/wrist_sensor.h"
#include "sim/world.h"

class btMultiBodyFixedConstraint;

namespace supportbench {

class RobotModel;              // robot/robot_model.h
class WristSensor;             // robot/wrist_sensor.h
class MedianDerivativeFilter;  // robot/median_filter.h

// A joint path through waypoints, timed by a minimum-jerk profile along its whole length:
// arc length in seconds at the velocity limit, scaled so that neither the joints exceed
// speed_fraction of their limits nor the palm palm_speed_mps at the profile's peak (1.875
// times its mean); at least 0.3 s.
class JointPath {
 public:
  // @pre q is not empty, every entry and velocity_limit of one size, limits > 0.
  JointPath(std::vector<Eigen::VectorXd> q, const Eigen::VectorXd& velocity_limit,
            double speed_fraction, double palm_length_m, double palm_speed_mps, double t0_s);
  double end_time_s() const { return t0_s_ + duration_s_; }
  // The durations the joint limits (at speed_fraction) and the palm cap alone ask for.
  double joint_bound_s() const { return joint_bound_s_; }
  double palm_bound_s() const { return palm_bound_s_; }
  // Position and velocity at time t_s (held at the ends outside [t0, end]).
  void At(double t_s, Eigen::VectorXd* q, Eigen::VectorXd* qd) const;

 private:
  std::vector<Eigen::VectorXd> q_;
  std::vector<double> s_;  // arc length at each waypoint
  double t0_s_;
  double duration_s_ = 0;
  double joint_bound_s_ = 0, palm_bound_s_ = 0;
};

// One run: the scene world, the robot in it, the securing hand's sensor and filter, the weld
// of a lifted target, and which robot parts touched each object so far. Every step records
// the robot's contacts (closer than touch_distance_m) and, with the sensor on, one sensor
// update and filter push. Every body is kept awake.
class Run {
 public:
  Run(const Scene& scene, const ManipulationOptions& options);
  ~Run();
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  SimWorld& sim() { return sim_; }
  const SimWorld& sim() const { return sim_; }
  RobotModel& robot() { return *robot_; }
  const Kinematics& kin() const;

  // Places the robot at q (before anything moves).
  void Reset(const Eigen::VectorXd& q);
  // Names the part of the run the next steps belong to in step_tally() (Track and Observe
  // name their own: the segment's name, "observe").
  void BeginPart(const std::string& part);
  // The steps taken so far by part, in order, with their wall time (StepTally).
  const std::vector<StepTally>& step_tally() const { return tally_; }
  // Tracks a planned segment with the motors, then holds its end for hold_s; appends the
  // phase it ran.
  void Track(const Segment& seg, std::vector<MotionPhase>* phases);
  // Holds the current joint goal for `seconds`.
  void Hold(double seconds);
  // Holds the current joint goal for at most max_s: ends, no earlier than min_observe_s, at
  // the end of a rest_window_s window over which no object moved faster than rest_speed_mps
  // or turned faster than rest_deg_per_s on average (pose change over the window: per-step
  // velocities of resting bodies jitter in Bullet).
  void Observe(double max_s);

  // Per object: robot parts that touched it so far (HandBit of each hand, 4 for other links).
  const std::vector<unsigned>& robot_contacts() const { return robot_contacts_; }
  static unsigned HandBit(Hand hand) { return hand == Hand::kLeft ? 1u : 2u; }
  // Names of everything touching each scene object now: scene ids, "hand_left",
  // "hand_right", or "robot" for any other link.
  std::vector<std::set<std::string>> Touches(const Scene& scene) const;

  // Switches the filtered sensor on at the securing hand.
  void StartSensor(Hand hand);
  const MedianDerivativeFilter* filter() const { return filter_.get(); }
  const std::vector<ForceTraceSample>& trace() const { return trace_; }
  // Every sensor sample with the held S's pose and grip (diagnosis; empty without a grip).
  const std::vector<HeldTraceSample>& held_trace() const { return held_trace_; }
  double detection_time_s() const { return detection_time_s_; }

  // Welds object `index` to the palm of `hand` at their current relative pose.
  void Weld(Hand hand, int index);
  int welded() const { return welded_; }
  // The securing grasp: from now on object `index` is held at its current pose relative to
  // the palm of `hand` by a compliant, friction-limited grip (soft fingers): a spring-damper
  // force at the point where the hand box meets S (nearest points now, wherever on the palm)
  // and a torsional one, equal and opposite on S and on the palm, never more than max_force_N
  // (and max_force_N times the grip radius of torque). Beyond it S slips: the grip point
  // slides so the force stays at the limit. Never a rigid weld. A hand box farther than
  // kGripRelease_m from S holds nothing; once the grip point has slid more than that off S's
  // surface, the hand has lost S and the grip acts no more (released() says so).
  void Grasp(Hand hand, int index, double max_force_N);
  int grasped() const { return grasp_ && !grasp_->released ? grasp_->index : -1; }
  bool released() const { return grasp_ && grasp_->released; }
  // Total slip of the grip so far (m of the grip point on S, rad).
  double grasp_slip_m() const { return grasp_ ? grasp_->slip_m : 0.0; }
  double grasp_slip_rad() const { return grasp_ ? grasp_->slip_rad : 0.0; }
  // How far the hand box was from S when the grip closed (m; negative: pressed into S).
  double grasp_meet_distance_m() const { return grasp_ ? grasp_->meet_distance_m : 0.0; }
  // Where the grip first held S, in S's frame O (the hand box's nearest point on S when the
  // grip closed); nullopt without a grasp.
  std::optional<Eigen::Vector3d> grasp_point_O() const {
    return grasp_ ? std::optional<Eigen::Vector3d>(grasp_->p_OG0) : std::nullopt;
  }
  // The palm-fixed point that holds S's grip point, in the palm frame P (where the hand box met
  // S when the grip closed); nullopt without a grasp.
  std::optional<Eigen::Vector3d> grasp_point_P() const {
    return grasp_ ? std::optional<Eigen::Vector3d>(grasp_->p_PG) : std::nullopt;
  }
  // The largest force and torque the grip's springs asked for so far (before the limits clip
  // them: above max_force_N the grip slipped), and when the grip let go (simulated s, -1: it
  // holds or there is none).
  double grasp_peak_demand_N() const { return grasp_ ? grasp_->peak_demand_N : 0.0; }
  double grasp_peak_demand_Nm() const { return grasp_ ? grasp_->peak_demand_Nm : 0.0; }
  double grasp_released_s() const { return grasp_ ? grasp_->released_s : -1.0; }
  // Marks the start of the raise or push: the sensor samples before it are the baseline of
  // the load-change signal (ReadSensor).
  void MarkActionStart();
  std::size_t action_sample() const { return action_sample_; }
  const WristSensor* sensor() const { return sensor_.get(); }

 private:
  std::vector<Eigen::Isometry3d> Poses() const;
  // The robot part a body is: its HandBit, or 4 for any other link.
  unsigned PartBit(const btCollisionObject* part) const;
  void RecordRobotContacts();
  void Step();
  // Step's work: the grip's forces, one physics step, contacts, the sensor.
  void StepOnce();

  ManipulationOptions options_;
  SimWorld sim_;
  std::unique_ptr<RobotModel> robot_;
  Eigen::VectorXd q_;
  std::unique_ptr<WristSensor> sensor_;
  std::unique_ptr<MedianDerivativeFilter> filter_;
  std::vector<ForceTraceSample> trace_;
  std::vector<HeldTraceSample> held_trace_;
  Eigen::Matrix3d R_WS0_ = Eigen::Matrix3d::Identity();  // S's orientation at the first sample
  void RecordHeld(const WristSample& s);
  double detection_time_s_ = -1;
  std::unique_ptr<btMultiBodyFixedConstraint> weld_;
  int welded_ = -1;
  // The grip: S's grip point (where the hand box met S at the grasp) in S's frame O and
  // where the palm holds it, S's orientation against the palm, the palm link, stiffnesses (limited
  // by S's mass and inertia so the explicit spring is stable at the time step), dampings, limits,
  // and the slip so far.
  struct GraspState {
    Hand hand = Hand::kLeft;
    int index = -1;
    int link = -1;
    Eigen::Vector3d p_OG = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_OG0 = Eigen::Vector3d::Zero();  // p_OG when the grip closed
    Eigen::Vector3d p_PG = Eigen::Vector3d::Zero();   // where the palm holds it (palm frame)
    double meet_distance_m = 0;                       // hand box to S when the grip closed
    Eigen::Matrix3d R_PO = Eigen::Matrix3d::Identity();
    double k_N_per_m = 0, c_Ns_per_m = 0, k_Nm_per_rad = 0, c_Nms_per_rad = 0;
    double max_force_N = 0, max_torque_Nm = 0;
    Eigen::Vector3d p_WH_prev = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R_WP_prev = Eigen::Matrix3d::Identity();
    double slip_m = 0, slip_rad = 0;
    double peak_demand_N = 0, peak_demand_Nm = 0;
    bool released = false;
    double released_s = -1;
  };
  void ApplyGrasp();
  std::optional<GraspState> grasp_;
  std::size_t action_sample_ = 0;
  std::vector<unsigned> robot_contacts_;
  std::vector<StepTally> tally_;
};

// What the Execute stage ran: its motion phases, when ExecuteAction started (simulated s) and
// how the securing pose was chosen. With a securing hand, also the cost of the securing phase
// (MoveBody up to the closed grasp, before the grip holds and the acting hand approaches):
// every object's displacement from its scene pose at its end (m, scene order) and when it
// ended (simulated s).
struct Execution {
  bool executed = false;
  std::vector<MotionPhase> phases;
  double action_start_s = 0;
  std::string secure_how;
  std::vector<double> securing_displacement_m;
  double securing_end_s = 0;
};

// Execute: MoveBody (its first transit skipped when options.start_above_pile allows; with
// S >= 0 it ends with the securing palm closed on S, which Run::Grasp then holds with the
// grasp force limit), CreateFilteredForceTorqueSensor(H_S) when S >= 0, filled for filter.w +
// filter_warmup_extra samples before the action starts, ExecuteAction(a, p_T) with the acting
// hand plan.acting (approach, weld when lifting, raise or push), then observation.
Execution Execute(Run& run, const Scene& scene, const MotionPlan& plan,
                  const ManipulationTask& task, int S, Hand H_S,
                  const ManipulationOptions& options);

// World directions the directional load signals read along (unit, or zero: that signal reads 0
// or, for push_W, the plain change).
// - support_W: where S pulls the hand once T's support is gone: the hand then supplies the
//   force T gave S, so it is pulled the other way, from S toward T (minus the normal of the
//   separating plane from T to S, in the decision source's scene).
// - push_W: the push direction of a push (zero for a lift). T driven into the held S or into
//   the securing hand loads the hand along the push, whatever S's support.
struct LoadDirections {
  Eigen::Vector3d support_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d push_W = Eigen::Vector3d::Zero();
};
// The load a held S puts on the securing hand if T was its support: the least hand wrench at
// the grip point that holds S in equilibrium with T's contacts gone and S's other contacts
// free (core/sea/hand_load.h LeastHandLoad), in the scene the decision source sees (S and T
// matched by id; the grip point where the grip closed, in S's frame), at the scenes' friction
// mu 0.5 and at a pessimistic 0.3. valid = false without a grip, without S or T in `seen`, or
// when the LP fails.
struct ExpectedHandLoad {
  bool valid = false;
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();  // the hand's force on S, mu 0.5
  double force_N = 0;                                   // |force_W_N|
  double torque_Nm = 0;                                 // |torque about the grip point|
  double force_mu_min_N = 0;                            // |force| at mu 0.3
  // The whole scene balanced (HandLoadOptions::whole_scene), with T gone and at rest.
  Eigen::Vector3d whole_force_W_N = Eigen::Vector3d::Zero();
  double whole_force_N = 0, whole_rest_force_N = 0;
};
ExpectedHandLoad ExpectHandLoad(const Run& run, const SeenScene& decision, int T, int S);

SensorReading ReadSensor(const Run& run, const ManipulationOptions& options, double S_weight_N,
                         const LoadDirections& directions = {},
                         const ExpectedHandLoad& expected = {});

// The detection signal's wrench change that stays: the force and torque changes (norms, N and
// N m, sensor frame) of the median of the last v samples against the median of the
// baseline_samples before `start`, at the last sample (0 when there is no sample before or
// after `start`), and their larger fraction: force / S_weight_N or torque / (S_weight_N x
// grip_radius_m) (0 when S_weight_N is 0). The torque is taken about p_SG_S (sensor frame, m;
// each sample's torque_S_Nm - p_SG_S x force_S_N): about the grip point, where the hand holds
// S, it is the moment S's load puts on the grip, whose own limit is its force limit times
// grip_radius_m; about the sensor origin (p_SG_S zero) it also holds the force's lever from
// the grip to the sensor (9-15 cm along the hand), which reads any force change two to three
// times over. A held S whose support is gone loads the grip through its force and through its
// torque (S turns about the hand); a baseline over the last second before the action leaves
// out the grip's settling after it closed.
struct WrenchChange {
  double force_N = 0;
  double torque_Nm = 0;
  double fraction = 0;
};
WrenchChange EndWrenchChange(const std::vector<WristSample>& samples, std::size_t start, int v,
                             int baseline_samples, double S_weight_N, double grip_radius_m,
                             const Eigen::Vector3d& p_SG_S = Eigen::Vector3d::Zero());

// The detection signal's model part: the change that stays at the end (world frame, the
// median of the last v samples' force_W_N against that of the w samples before `start`)
// along the pull a held S exerts when T was its support, -E / |E| for the expected hand
// force E on S (ExpectHandLoad's whole-scene force), over max(|E|, floor_fraction x
// S_weight_N); 0 when E is zero (the scene model expects no load) or S_weight_N is 0.
double ExpectedLoadFraction(const std::vector<WristSample>& samples, std::size_t start, int v,
                            int w, const Eigen::Vector3d& E_W_N, double S_weight_N,
                            double floor_fraction);

// The securing grip's radius (m): its torque limit is its force limit times this (Run::Grasp),
// and the detection signal's torque scale.
inline constexpr double kGripRadius_m = 0.045;

// The change that stays, as a vector: the component-wise median of the last v samples'
// `field` less its median over the w samples before `start`, at the last sample; zero when
// there is no sample before or after `start`.
Eigen::Vector3d EndMedianChange(const std::vector<WristSample>& samples, std::size_t start, int v,
                                int w, Eigen::Vector3d WristSample::*field);

// The peak load change after sample `start` (see SensorReading): baseline the component-wise
// median of the w samples before it, each later sample's the median of the last v; 0 when
// there is no sample before or after `start`.
double PeakLoadChange_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w);

// The same along gravity: the largest (signed) rise of the median of the last v samples'
// force_down_N over the median of the w samples before `start`; 0 when there is no sample
// before or after `start` (and never below 0: no rise).
double PeakLoadRiseDown_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w);

// The change that stays: |median of the last v samples - median of the w samples before
// `start'| (component-wise, sensor frame, N) at the last sample; 0 as PeakLoadChange_N. A
// support gone for good leaves S's load in the grip; a knock or a drag passes.
double EndLoadChange_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w);

// Along a world direction u_W (unit): the largest rise of the median of the last v samples'
// force_W_N . u_W over the median of the w samples before `start`; 0 when there is no sample
// before or after `start` (never below 0).
double PeakLoadAlong_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w,
                       const Eigen::Vector3d& u_W);

// The change without the push's share: dF(k), the component-wise median of the last v samples'
// force_W_N less that of the w samples before `start`, loses its component along the unit push
// direction d_W where that is positive; the peak of what is left, in N (0 as above). With
// d_W zero it is the plain change (PeakLoadChange_N, in the world frame).
double PeakLoadOffPush_N(const std::vector<WristSample>& samples, std::size_t start, int v, int w,
                         const Eigen::Vector3d& d_W);

}  // namespace supportbench
