#include "sim/ensemble.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "core/check.h"
#include "core/enum_names.h"
#include "core/random.h"
#include "scenes/scene_io.h"
#include "sim/removal_scope.h"
#include "sim/settle.h"

namespace supportbench {

void EnsembleOptions::Validate() const {
  ThrowUnless(members >= 0 && members <= kMaxEnsembleMembers, "ensemble: members",
              "in [0, " + std::to_string(kMaxEnsembleMembers) + "]", members);
  ThrowUnless(friction_scale_lo > 0 && friction_scale_lo <= friction_scale_hi,
              "ensemble: friction_scale_lo", "in (0, friction_scale_hi]", friction_scale_lo);
  ThrowUnless(std::isfinite(friction_scale_hi), "ensemble: friction_scale_hi", "finite",
              friction_scale_hi);
  ThrowUnless(mass_scale_lo > 0 && mass_scale_lo <= mass_scale_hi, "ensemble: mass_scale_lo",
              "in (0, mass_scale_hi]", mass_scale_lo);
  ThrowUnless(std::isfinite(mass_scale_hi), "ensemble: mass_scale_hi", "finite", mass_scale_hi);
  ThrowUnless(com_shift_max_m >= 0 && com_shift_max_m <= 0.1, "ensemble: com_shift_max_m",
              "in [0, 0.1] metres", com_shift_max_m);
  ThrowUnless(solver_iterations_lo >= 1 && solver_iterations_lo <= solver_iterations_hi,
              "ensemble: solver_iterations_lo", "in [1, solver_iterations_hi]",
              solver_iterations_lo);
  ThrowUnless(time_step_lo_s > 0 && time_step_lo_s <= time_step_hi_s && time_step_hi_s <= 0.05,
              "ensemble: time_step_lo_s", "in (0, time_step_hi_s] with time_step_hi_s <= 0.05",
              time_step_lo_s);
  for (std::size_t i = 0; i < other_engines.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (other_engines[i].name == other_engines[j].name) {
        throw std::invalid_argument("ensemble: other_engines: engine '" + other_engines[i].name +
                                    "' given twice");
      }
    }
  }
}

// The names of PerturbationPart, one table both ways (core/enum_names.h).
constexpr EnumNames<PerturbationPart, 5> kPerturbationPartNames{
    "perturbation part",
    {{{PerturbationPart::kFriction, "friction"},
      {PerturbationPart::kMass, "mass"},
      {PerturbationPart::kCom, "center_of_mass"},
      {PerturbationPart::kSolver, "solver"},
      {PerturbationPart::kEngine, "engine"}}}};

const char* PerturbationPartName(PerturbationPart part) {
  return kPerturbationPartNames.Name(part);
}

std::uint64_t EnsembleSeed(const Scene& scene) {
  if (scene.seed) return *scene.seed;
  // FNV-1a over the scene's own text: a hand-built scene replays too.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : SceneToJson(scene)) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

namespace {

// SplitMix64: decorrelates the generator seeds of neighbouring members and scenes.
std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Log-uniform in [lo, hi] (symmetric about 1 for [1/a, a]).
double LogUniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(UniformIn(rng, std::log(lo), std::log(hi)));
}

// The largest centre-of-mass shift that keeps the centre well inside the shape.
double ComShiftLimit_m(const Shape& shape, double max_m) {
  double inner = 0;
  if (const auto* box = std::get_if<Box>(&shape)) {
    inner = 0.5 * box->size.minCoeff();
  } else if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    inner = std::min(cyl->radius, 0.5 * cyl->height);
  } else {
    inner = std::get<Sphere>(shape).radius;
  }
  return std::min(max_m, 0.5 * inner);
}

}  // namespace

MemberDraw DrawMember(const Scene& scene, std::uint64_t seed, int index,
                      const EnsembleOptions& options) {
  // World settings first, then the same five draws per object in scene order (static objects
  // draw and discard mass and centre of mass), so a draw depends on nothing but the arguments.
  MemberDraw d;
  d.seed = SplitMix(seed ^ SplitMix(static_cast<std::uint64_t>(index) + 1));
  std::mt19937_64 rng(d.seed);
  d.solver_iterations = UniformInt(rng, options.solver_iterations_lo, options.solver_iterations_hi);
  d.time_step_s = LogUniform(rng, options.time_step_lo_s, options.time_step_hi_s);
  for (const Object& obj : scene.objects) {
    const double friction = LogUniform(rng, options.friction_scale_lo, options.friction_scale_hi);
    const double mass = LogUniform(rng, options.mass_scale_lo, options.mass_scale_hi);
    Eigen::Vector3d dir(StandardNormal(rng), StandardNormal(rng), StandardNormal(rng));
    const double u = Uniform01(rng);
    // Uniform in the ball: direction from three normals, radius by the cube root.
    const double r = ComShiftLimit_m(obj.shape, options.com_shift_max_m) * std::cbrt(u);
    const Eigen::Vector3d shift =
        dir.norm() > 1e-12 ? Eigen::Vector3d(r * dir.normalized()) : Eigen::Vector3d::Zero();
    d.friction_scale.push_back(friction);
    d.mass_scale.push_back(obj.is_static ? 1.0 : mass);
    d.com_shift_B_m.push_back(obj.is_static ? Eigen::Vector3d::Zero() : shift);
  }
  return d;
}

namespace {

void ApplyPart(const MemberDraw& draw, PerturbationPart part, Scene* scene) {
  for (std::size_t i = 0; i < scene->objects.size(); ++i) {
    Object& obj = scene->objects[i];
    switch (part) {
      case PerturbationPart::kFriction:
        obj.friction *= draw.friction_scale.at(i);
        break;
      case PerturbationPart::kMass:
        obj.mass_kg *= draw.mass_scale.at(i);
        break;
      case PerturbationPart::kCom:
        obj.p_BoBcm_B += draw.com_shift_B_m.at(i);
        break;
      case PerturbationPart::kSolver:
      case PerturbationPart::kEngine:
        break;
    }
  }
}

}  // namespace

Scene PerturbedScene(const Scene& scene, const MemberDraw& draw) {
  Scene out = scene;
  for (PerturbationPart p :
       {PerturbationPart::kFriction, PerturbationPart::kMass, PerturbationPart::kCom}) {
    ApplyPart(draw, p, &out);
  }
  return out;
}

Scene PerturbedScene(const Scene& scene, const MemberDraw& draw, PerturbationPart part) {
  Scene out = scene;
  ApplyPart(draw, part, &out);
  return out;
}

GroundTruthOptions PerturbedOptions(const GroundTruthOptions& nominal, const MemberDraw& draw) {
  GroundTruthOptions out = nominal;
  out.world.solver_iterations = draw.solver_iterations;
  out.world.time_step_s = draw.time_step_s;
  out.removals_when_not_at_rest = true;
  return out;
}

bool PairConfidence::contested() const {
  if (voting == 0) return true;
  const double f = fraction();
  return f > kContestedLow && f < kContestedHigh;
}

namespace {

const SupportGraph& MemberGraph(const EnsembleMember& m, GtMode mode) {
  switch (mode) {
    case GtMode::kReduced:
      return m.reduced;
    case GtMode::kClosure:
      return m.closure;
    case GtMode::kDirect:
      break;
  }
  return m.direct;
}

bool Abstains(const EnsembleMember& m, int to) {
  return std::binary_search(m.not_at_rest.begin(), m.not_at_rest.end(), to);
}

}  // namespace

std::vector<PairConfidence> Ensemble::Confidences(const GroundTruth& nominal, GtMode mode) const {
  // The pairs: every edge of the nominal graph and of any member's.
  std::map<std::pair<int, int>, PairConfidence> pairs;
  for (const Edge& e : nominal.Graph(mode).Edges()) {
    PairConfidence& c = pairs[{e.from, e.to}];
    c.from = e.from;
    c.to = e.to;
    c.nominal = true;
  }
  for (const EnsembleMember& m : members) {
    for (const Edge& e : MemberGraph(m, mode).Edges()) {
      PairConfidence& c = pairs[{e.from, e.to}];
      c.from = e.from;
      c.to = e.to;
    }
  }
  // The votes.
  std::vector<PairConfidence> out;
  out.reserve(pairs.size());
  for (auto& [key, c] : pairs) {
    for (const EnsembleMember& m : members) {
      if (Abstains(m, c.to)) continue;
      ++c.voting;
      if (MemberGraph(m, mode).HasEdge(c.from, c.to)) ++c.holds;
    }
    out.push_back(c);
  }
  return out;
}

namespace {

// The flips of every member against the nominal R, sorted by (from, to, member).
std::vector<EnsembleFlip> FindFlips(const GroundTruth& nominal,
                                    const std::vector<EnsembleMember>& members) {
  std::vector<EnsembleFlip> flips;
  const int n = static_cast<int>(nominal.ids.size());
  for (int x = 0; x < n; ++x) {
    for (int y = 0; y < n; ++y) {
      if (x == y) continue;
      const bool nominal_edge = nominal.removal.HasEdge(x, y);
      for (int k = 0; k < static_cast<int>(members.size()); ++k) {
        if (Abstains(members[k], y)) continue;
        if (members[k].closure.HasEdge(x, y) != nominal_edge) {
          EnsembleFlip f;
          f.member = k;
          f.from = x;
          f.to = y;
          f.nominal_edge = nominal_edge;
          flips.push_back(f);
        }
      }
    }
  }
  return flips;
}

// The world a member starts from: its perturbed scene settled under its own options (a heap
// at rest in nominal physics need not be at rest with another centre of mass: a lying
// cylinder rolls until its centre is low), and the objects that moved past the ground
// truth's thresholds on the way (their configuration is another one: they abstain).
struct SettledWorld {
  Scene scene;
  std::vector<int> moved;  // ascending scene indices
};

// How far a shape turned as the space it fills sees it: a sphere not at all, a cylinder by
// the angle between its axes (a turn about its own axis leaves it as it was), a box fully. A
// shifted centre of mass rolls spheres and lying cylinders into another orientation; that is
// the same configuration for every support relation.
double ShapeTurn_rad(const Shape& shape, const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  if (std::holds_alternative<Sphere>(shape)) return 0;
  if (std::holds_alternative<Cylinder>(shape)) {
    const double c = (a * Eigen::Vector3d::UnitZ()).dot(b * Eigen::Vector3d::UnitZ());
    return std::acos(std::clamp(c, -1.0, 1.0));
  }
  return a.angularDistance(b);
}

SettledWorld SettleMember(const Scene& nominal, const Scene& perturbed,
                          const GroundTruthOptions& options) {
  SettleOptions settle;
  settle.gt = options;
  settle.max_s = options.t_gt_s;
  settle.min_s = std::min(settle.min_s, settle.max_s);
  const SettleResult r = SettleOnce(perturbed, settle);
  SettledWorld out;
  out.scene = r.scene;
  const bool exploded = r.status == SettleStatus::kExploded;
  for (std::size_t i = 0; i < nominal.objects.size(); ++i) {
    const Object& a = nominal.objects[i];
    if (a.is_static) continue;
    const Object& b = out.scene.objects[i];
    const double d_mm = 1e3 * (b.position_WB - a.position_WB).norm();
    const double turn_deg = ShapeTurn_rad(a.shape, a.orientation_WB, b.orientation_WB) * 180 / M_PI;
    if (exploded || !(d_mm <= options.move_mm) || !(turn_deg <= options.move_deg)) {
      out.moved.push_back(static_cast<int>(i));
    }
  }
  if (exploded) out.scene = perturbed;  // nothing to start from; every verdict abstains
  return out;
}

// The world a member starts from: settled in Bullet (SettleMember); another engine starts
// from the perturbed poses as they are (its rest check says what moves).
SettledWorld StartWorld(const Scene& nominal, const Scene& perturbed,
                        const GroundTruthOptions& options) {
  if (options.engine.is_bullet()) return SettleMember(nominal, perturbed, options);
  return SettledWorld{perturbed, {}};
}

// One member: settled, then its removal ground truth on the settled poses.
EnsembleMember RunMember(const Scene& scene, const MemberDraw& draw,
                         const GroundTruthOptions& gt_options) {
  EnsembleMember m;
  m.draw = draw;
  m.engine = gt_options.engine.name;
  const GroundTruthOptions options = PerturbedOptions(gt_options, draw);
  const SettledWorld world = StartWorld(scene, PerturbedScene(scene, draw), options);
  const GroundTruth gt = ComputeGroundTruth(world.scene, options);
  std::set_union(world.moved.begin(), world.moved.end(), gt.not_at_rest.begin(),
                 gt.not_at_rest.end(), std::back_inserter(m.not_at_rest));
  m.direct = gt.direct;
  m.reduced = gt.reduced;
  m.closure = gt.closure;
  return m;
}

// Another engine's nominal run as a member: the identity draw, the scene's own poses, and
// the objects that move in that engine's rest check abstained on.
EnsembleMember RunEngineMember(const Scene& scene, const RemovalEngine& engine,
                               const GroundTruthOptions& gt_options) {
  EnsembleMember m;
  m.engine = engine.name;
  m.perturbed = false;
  const std::size_t n = scene.objects.size();
  m.draw.friction_scale.assign(n, 1.0);
  m.draw.mass_scale.assign(n, 1.0);
  m.draw.com_shift_B_m.assign(n, Eigen::Vector3d::Zero());
  m.draw.solver_iterations = gt_options.world.solver_iterations;
  m.draw.time_step_s = gt_options.world.time_step_s;
  GroundTruthOptions options = gt_options;
  options.engine = engine;
  options.removals_when_not_at_rest = true;
  options.local_removals = options.local_removals && engine.local_removals;
  const GroundTruth gt = ComputeGroundTruth(scene, options);
  m.not_at_rest = gt.not_at_rest;
  m.direct = gt.direct;
  m.reduced = gt.reduced;
  m.closure = gt.closure;
  return m;
}

constexpr PerturbationPart kParts[] = {PerturbationPart::kFriction, PerturbationPart::kMass,
                                       PerturbationPart::kCom, PerturbationPart::kSolver};

// One part of a member's draw alone, settled as a member is (RunMember).
struct PartWorld {
  int member = 0;
  PerturbationPart part = PerturbationPart::kFriction;
  GroundTruthOptions options;
  SettledWorld world;
  std::unique_ptr<RemovalScope> scope;  // of the settled poses; null without bounded removals
};

// Re-runs each (member, removed object) of the flips in the four one-part worlds and records
// in every flip the parts whose run gives the member's verdict (a target that moved while
// its one-part world settled gives no verdict there).
void AttributeFlips(const Scene& scene, const GroundTruthOptions& gt_options,
                    const std::vector<EnsembleMember>& members, std::vector<EnsembleFlip>* flips) {
  // The one-part worlds of the members with flips, settled in parallel.
  std::map<std::pair<int, PerturbationPart>, std::size_t> world_of;
  std::vector<PartWorld> worlds;
  std::set<std::pair<int, int>> removals;  // (member, removed)
  for (const EnsembleFlip& f : *flips) {
    if (!members[f.member].perturbed) continue;  // another engine: attributed by the caller
    removals.insert({f.member, f.from});
    for (PerturbationPart p : kParts) {
      if (world_of.emplace(std::pair{f.member, p}, worlds.size()).second) {
        worlds.emplace_back();
        worlds.back().member = f.member;
        worlds.back().part = p;
      }
    }
  }
  tbb::task_arena arena(gt_options.threads > 0 ? gt_options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, worlds.size(), [&](std::size_t w) {
      PartWorld& pw = worlds[w];
      const MemberDraw& draw = members[pw.member].draw;
      pw.options = gt_options;
      if (pw.part == PerturbationPart::kSolver) pw.options = PerturbedOptions(gt_options, draw);
      // Only a shifted centre of mass moves the heap's equilibrium (friction, mass and solver
      // leave a heap at rest in nominal physics at rest, or make it slide, which the removal
      // run sees): the other one-part worlds start from the nominal poses.
      if (pw.part == PerturbationPart::kCom) {
        pw.world = StartWorld(scene, PerturbedScene(scene, draw, pw.part), pw.options);
      } else {
        pw.world.scene = PerturbedScene(scene, draw, pw.part);
      }
      if (gt_options.bounded_removals) {
        const Scene& s = pw.world.scene;
        pw.scope = std::make_unique<RemovalScope>(
            s, ComputeContacts(s, ContactOptions{gt_options.contact_margin_m}), gt_options.t_gt_s,
            gt_options.contact_margin_m);
      }
    });
  });
  // Then the removals in them.
  struct Task {
    std::size_t world = 0;
    int removed = 0;
    RunResult run;
  };
  std::vector<Task> tasks;
  for (const auto& [member, removed] : removals) {
    for (PerturbationPart p : kParts) tasks.push_back({world_of.at({member, p}), removed, {}});
  }
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, tasks.size(), [&](std::size_t t) {
      Task& task = tasks[t];
      const PartWorld& pw = worlds[task.world];
      std::vector<bool> include(scene.objects.size(), true);
      include[task.removed] = false;
      if (pw.scope) include = pw.scope->IncludeMask(task.removed);
      task.run = SimulateRun(pw.world.scene, task.removed, include, pw.options,
                             /*allow_early_end=*/true);
    });
  });
  std::map<std::pair<std::size_t, int>, const RunResult*> run_of;
  for (const Task& t : tasks) run_of[{t.world, t.removed}] = &t.run;
  for (EnsembleFlip& f : *flips) {
    if (!members[f.member].perturbed) continue;
    for (PerturbationPart p : kParts) {
      const std::size_t w = world_of.at({f.member, p});
      const std::vector<int>& moved = worlds[w].world.moved;
      if (std::binary_search(moved.begin(), moved.end(), f.to)) continue;
      if (run_of.at({w, f.from})->MotionOf(f.to).moved != f.nominal_edge) f.flipped_by.push_back(p);
    }
    f.attributed = true;
  }
}

}  // namespace

Ensemble ComputeEnsemble(const Scene& scene, const GroundTruth& nominal,
                         const GroundTruthOptions& gt_options, const EnsembleOptions& options) {
  options.Validate();
  Ensemble ens;
  ens.options = options;
  if (options.members == 0) return ens;
  if (!nominal.at_rest()) {
    throw std::invalid_argument("ensemble: the nominal ground truth is not at rest");
  }
  for (const RemovalEngine& e : options.other_engines) {
    if (e.name == gt_options.engine.name) {
      throw std::invalid_argument("ensemble: other_engines: '" + e.name +
                                  "' is the nominal engine");
    }
  }
  ens.seed = EnsembleSeed(scene);
  const int perturbed = options.members;
  const int total = perturbed + static_cast<int>(options.other_engines.size());
  ens.members.resize(total);

  // The members in parallel, each its own removal ground truth; each writes its own slot: the
  // K perturbed ones, then one per other engine.
  tbb::task_arena arena(gt_options.threads > 0 ? gt_options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(0, total, [&](int k) {
      ens.members[k] =
          k < perturbed ? RunMember(scene, DrawMember(scene, ens.seed, k, options), gt_options)
                        : RunEngineMember(scene, options.other_engines[k - perturbed], gt_options);
    });
  });

  // The flips against the nominal R and, if asked, what each one takes (another engine's
  // flips: the engine).
  ens.flips = FindFlips(nominal, ens.members);
  for (EnsembleFlip& f : ens.flips) {
    if (ens.members[f.member].perturbed) continue;
    f.flipped_by = {PerturbationPart::kEngine};
    f.attributed = true;
  }
  if (options.attribute_flips && !ens.flips.empty()) {
    AttributeFlips(scene, gt_options, ens.members, &ens.flips);
  }
  return ens;
}

namespace {

// The members' votes on one pair by engine: {"bullet": {"fraction", "holds", "members"}}.
nlohmann::json EngineVotes(const Ensemble& ens, GtMode mode, const PairConfidence& c) {
  std::map<std::string, std::pair<int, int>> votes;  // engine -> (holds, voting)
  for (const EnsembleMember& m : ens.members) {
    auto& v = votes[m.engine];
    if (Abstains(m, c.to)) continue;
    ++v.second;
    if (MemberGraph(m, mode).HasEdge(c.from, c.to)) ++v.first;
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [engine, v] : votes) {
    out[engine] = {{"fraction", v.second > 0 ? static_cast<double>(v.first) / v.second : 0.0},
                   {"holds", v.first},
                   {"members", v.second}};
  }
  return out;
}

nlohmann::json EnsembleSummary(const Ensemble& ens) {
  std::map<std::string, int> engines;
  for (const EnsembleMember& m : ens.members) ++engines[m.engine];
  return {{"members", ens.members.size()},
          {"engines", engines},
          {"seed", ens.seed},
          {"contested_fraction", {kContestedLow, kContestedHigh}},
          {"robust_min_fraction", kRobustMin}};
}

}  // namespace

std::string GroundTruthGraphJson(const GroundTruth& gt, GtMode mode, const Ensemble& ensemble) {
  std::string text = GroundTruthGraphJson(gt, mode);
  if (ensemble.empty()) return text;
  // Sorted by (from name, to name), as the edges are.
  std::vector<PairConfidence> pairs = ensemble.Confidences(gt, mode);
  std::sort(pairs.begin(), pairs.end(), [&](const PairConfidence& a, const PairConfidence& b) {
    return std::tie(gt.ids[a.from], gt.ids[a.to]) < std::tie(gt.ids[b.from], gt.ids[b.to]);
  });
  nlohmann::json confidence = nlohmann::json::array();
  int contested = 0;
  for (const PairConfidence& c : pairs) {
    contested += c.contested() ? 1 : 0;
    confidence.push_back({{"from", gt.ids[c.from]},
                          {"to", gt.ids[c.to]},
                          {"nominal", c.nominal},
                          {"fraction", c.fraction()},
                          {"members", c.voting},
                          {"contested", c.contested()},
                          {"engines", EngineVotes(ensemble, mode, c)}});
  }
  nlohmann::json doc = nlohmann::json::parse(text);
  doc["ensemble"] = EnsembleSummary(ensemble);
  doc["ensemble"]["pairs"] = pairs.size();
  doc["ensemble"]["contested_pairs"] = contested;
  doc["confidence"] = std::move(confidence);
  return doc.dump(2) + "\n";
}

namespace {

nlohmann::json MemberJson(const GroundTruth& gt, const EnsembleMember& m, int index) {
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < gt.ids.size(); ++i) {
    const Eigen::Vector3d mm = 1e3 * m.draw.com_shift_B_m[i];
    objects.push_back({{"id", gt.ids[i]},
                       {"friction_scale", m.draw.friction_scale[i]},
                       {"mass_scale", m.draw.mass_scale[i]},
                       {"com_shift_mm_B", {mm.x(), mm.y(), mm.z()}}});
  }
  nlohmann::json not_at_rest = nlohmann::json::array();
  for (int i : m.not_at_rest) not_at_rest.push_back(gt.ids[i]);
  nlohmann::json out = {{"index", index},
                        {"engine", m.engine},
                        {"seed", m.draw.seed},
                        {"solver_iterations", m.draw.solver_iterations},
                        {"time_step_s", m.draw.time_step_s},
                        {"not_at_rest", not_at_rest},
                        {"R_edges", m.closure.num_edges()},
                        {"direct_edges", m.direct.num_edges()},
                        {"objects", objects}};
  // Another engine's nominal run (absent for perturbed members: their bytes are kept).
  if (!m.perturbed) out["perturbed"] = false;
  return out;
}

}  // namespace

std::string GroundTruthDetailsJson(const GroundTruth& gt, const GroundTruthOptions& options,
                                   const Ensemble& ensemble) {
  std::string text = GroundTruthDetailsJson(gt, options);
  if (ensemble.empty()) return text;
  const EnsembleOptions& o = ensemble.options;
  nlohmann::json e = EnsembleSummary(ensemble);
  e["ranges"] = {{"friction_scale", {o.friction_scale_lo, o.friction_scale_hi}},
                 {"mass_scale", {o.mass_scale_lo, o.mass_scale_hi}},
                 {"com_shift_max_mm", 1e3 * o.com_shift_max_m},
                 {"solver_iterations", {o.solver_iterations_lo, o.solver_iterations_hi}},
                 {"time_step_s", {o.time_step_lo_s, o.time_step_hi_s}}};
  nlohmann::json members = nlohmann::json::array();
  for (std::size_t k = 0; k < ensemble.members.size(); ++k) {
    members.push_back(MemberJson(gt, ensemble.members[k], static_cast<int>(k)));
  }
  e["member_runs"] = std::move(members);
  // flipped_by: the parts that alone give the member's verdict; [] = only together.
  nlohmann::json flips = nlohmann::json::array();
  for (const EnsembleFlip& f : ensemble.flips) {
    nlohmann::json parts = nlohmann::json::array();
    for (PerturbationPart p : f.flipped_by) parts.push_back(PerturbationPartName(p));
    nlohmann::json item = {{"from", gt.ids[f.from]},
                           {"to", gt.ids[f.to]},
                           {"member", f.member},
                           {"nominal_edge", f.nominal_edge},
                           {"member_edge", !f.nominal_edge}};
    if (f.attributed) item["flipped_by"] = parts;
    flips.push_back(std::move(item));
  }
  e["R_flips"] = std::move(flips);
  nlohmann::json doc = nlohmann::json::parse(text);
  doc["ensemble"] = std::move(e);
  return doc.dump(2) + "\n";
}

}  // namespace supportbench
