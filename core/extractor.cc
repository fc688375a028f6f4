#include "core/extractor.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <regex>
#include <stdexcept>

#include "core/check.h"
#include "core/format.h"
#include "core/ud.h"

namespace supportbench {

Strategy Strategy::Sea(bool certain_only) {
  Strategy s;
  s.family = StrategyFamily::kSea;
  s.sea_certain_only = certain_only;
  s.alpha_max_deg = 0;
  s.uncertainty_detection = false;
  return s;
}

std::string Strategy::Name() const {
  if (family == StrategyFamily::kSea) return sea_certain_only ? "sea-certain" : "sea";
  char deg[32];
  std::snprintf(deg, sizeof(deg), "%g", alpha_max_deg);
  std::string name = std::string("a") + deg;
  if (alpha_max_deg > 0) name += unknown == UnknownPolicy::kSupport ? "S" : "N";
  if (uncertainty_detection) name += "+UD";
  return name;
}

Strategy Strategy::Parse(const std::string& name) {
  // a<degrees>[N|S][+UD], case-insensitive; the letter is required unless degrees is 0.
  std::string lower = name;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower == "sea") return Sea(false);
  if (lower == "sea-certain") return Sea(true);
  static const std::regex kPattern(R"(^a([0-9]+(\.[0-9]+)?)([ns])?(\+ud)?$)", std::regex::icase);
  std::smatch m;
  if (!std::regex_match(name, m, kPattern)) {
    throw std::invalid_argument("unknown strategy \"" + name +
                                "\" (expected a<degrees><N|S>[+UD], e.g. a0, a10N, a10S+UD, or "
                                "sea, sea-certain)");
  }
  Strategy s;
  s.alpha_max_deg = std::stod(m[1].str());
  if (s.alpha_max_deg > 90) {
    throw std::invalid_argument("strategy \"" + name + "\": alpha_max must be <= 90 degrees");
  }
  const std::string letter = m[3].str();
  if (letter.empty() && s.alpha_max_deg > 0) {
    throw std::invalid_argument("strategy \"" + name +
                                "\": say N (no support) or S (support) for unknown pairs, e.g. a" +
                                m[1].str() + "N");
  }
  s.unknown = (!letter.empty() && std::tolower(letter[0]) == 's') ? UnknownPolicy::kSupport
                                                                  : UnknownPolicy::kNoSupport;
  if (s.alpha_max_deg == 0) s.unknown = UnknownPolicy::kNoSupport;
  s.uncertainty_detection = m[4].matched;
  return s;
}

std::vector<Strategy> PaperStrategies() {
  std::vector<Strategy> out;
  for (bool ud : {false, true}) {
    for (const auto& [deg, policy] :
         {std::pair{0.0, UnknownPolicy::kNoSupport}, std::pair{10.0, UnknownPolicy::kNoSupport},
          std::pair{10.0, UnknownPolicy::kSupport}}) {
      Strategy s;
      s.alpha_max_deg = deg;
      s.unknown = policy;
      s.uncertainty_detection = ud;
      out.push_back(s);
    }
  }
  return out;
}

std::vector<Strategy> DefaultTableStrategies() {
  std::vector<Strategy> out = PaperStrategies();
  out.push_back(Strategy::Sea(false));
  out.push_back(Strategy::Sea(true));
  return out;
}

void ExtractorOptions::Validate() const {
  ThrowUnless(contact_margin_m >= 0 && contact_margin_m <= kMaxContactMargin_m, "contact margin",
              "in [0, " + ExactNumber(kMaxContactMargin_m) + "] m", contact_margin_m);
  ThrowUnless(rs_min >= 0 && rs_min <= 1, "rs-min", "in [0, 1]", rs_min);
  ThrowUnless(polygon_sides >= 8, "polygon sides", ">= 8", polygon_sides);
  ThrowUnless(strategy.alpha_max_deg >= 0 && strategy.alpha_max_deg <= 90, "alpha_max",
              "in [0, 90] degrees", strategy.alpha_max_deg);
  sea.Validate();
}

Extraction ExtractSupport(const Scene& scene, const ExtractorOptions& options) {
  options.Validate();
  return ExtractSupport(scene, options,
                        ComputeContacts(scene, ContactOptions{options.contact_margin_m}));
}

Extraction ExtractSupport(const Scene& scene, const ExtractorOptions& options,
                          std::vector<Contact> contacts) {
  std::optional<SeaAnalysis> unshared;
  return ExtractSupport(scene, options, std::move(contacts), &unshared);
}

namespace {

// The unit gravity direction of the scene; throws std::invalid_argument unless gravity_W is
// finite and non-zero.
Eigen::Vector3d GravityDirection(const Scene& scene) {
  const double g_norm = scene.gravity_W.norm();
  if (!(g_norm > 0) || !std::isfinite(g_norm)) {
    throw std::invalid_argument("gravity must be finite and non-zero");
  }
  return scene.gravity_W / g_norm;
}

// Act relations of every contact, with their support edges in out->graph: with the normal n
// pointing from a to b, a lies above the separating plane iff n points along gravity
// (g_hat_W). Planes within alpha_max of vertical are unknown: no edge (N), or support both
// ways labelled unknown (S). Static objects are never supported.
void AddActRelations(const Scene& scene, const Eigen::Vector3d& g_hat_W, const Strategy& strategy,
                     Extraction* out) {
  const auto add = [&](int from, int to, EdgeKind kind) {
    if (!scene.objects[to].is_static) out->graph.AddEdge(from, to, kind);
  };
  for (size_t k = 0; k < out->contacts.size(); ++k) {
    const Contact& c = out->contacts[k];
    const double along_g = c.normal_W.dot(g_hat_W);
    ActRelation act;
    act.contact = static_cast<int>(k);
    act.plane_angle_deg = std::asin(std::min(1.0, std::abs(along_g))) * 180.0 / M_PI;
    act.unknown = act.plane_angle_deg < strategy.alpha_max_deg;
    if (act.unknown) {
      if (strategy.unknown == UnknownPolicy::kSupport) {
        add(c.a, c.b, EdgeKind::kUnknown);
        add(c.b, c.a, EdgeKind::kUnknown);
      }
    } else if (along_g != 0) {
      act.acting = along_g > 0 ? c.a : c.b;
      act.reacting = along_g > 0 ? c.b : c.a;
      // SUPP(B, A) <=> ACT(A, B): the reacting object supports the acting one (eq. 2).
      add(act.reacting, act.acting, EdgeKind::kCertain);
    }
    out->acts.push_back(act);
  }
}

// Uncertainty detection: for each edge (B supports A) of the graph so far with A dynamic,
// if the supporters of A other than B cover less than rs_min of A's ground projection, B may
// hold A from above: an uncertain edge (A supports B) is added unless it exists. Every check
// is recorded in out->ud_checks.
void AddUncertainEdges(const Scene& scene, const ExtractorOptions& options, Extraction* out) {
  const SupportGraph base = out->graph;
  const int n = base.num_nodes();
  std::vector<Polygon2> projection(n);
  std::vector<char> projected(n, 0);
  auto project = [&](int i) -> const Polygon2& {
    if (!projected[i]) {
      projection[i] = ProjectToGround(scene.objects[i], scene.gravity_W, options.polygon_sides);
      projected[i] = 1;
    }
    return projection[i];
  };
  for (int a = 0; a < n; ++a) {
    if (scene.objects[a].is_static) continue;
    const std::vector<int> supported = base.Successors(a);
    if (supported.empty()) continue;
    // P_A ∩ P_C for every supporter C of A, computed once for all edges out of A.
    const std::vector<int> supporters = base.Predecessors(a);
    std::vector<Polygon2> others;
    for (int c : supporters) others.push_back(project(c));
    const std::vector<Polygon2> pieces = IntersectWith(project(a), others);
    for (int b : supported) {
      std::vector<const Polygon2*> used;
      for (size_t k = 0; k < supporters.size(); ++k) {
        if (supporters[k] != b) used.push_back(&pieces[k]);
      }
      UdCheck check;
      check.a = a;
      check.b = b;
      check.support_ratio = HullAreaRatio(project(a), used);
      check.added = check.support_ratio < options.rs_min && !base.HasEdge(b, a);
      if (check.added) out->graph.AddEdge(b, a, EdgeKind::kUncertain);
      out->ud_checks.push_back(check);
    }
  }
}

}  // namespace

Extraction ExtractSupport(const Scene& scene, const ExtractorOptions& options,
                          std::vector<Contact> contacts, std::optional<SeaAnalysis>* sea_cache) {
  options.Validate();
  const Eigen::Vector3d g_hat_W = GravityDirection(scene);
  std::vector<std::string> ids;
  for (const Object& o : scene.objects) ids.push_back(o.id);

  Extraction out;
  out.graph = SupportGraph(ids);
  out.contacts = std::move(contacts);
  // Static equilibrium analysis instead of the geometric rules.
  if (options.strategy.family == StrategyFamily::kSea) {
    if (!sea_cache->has_value()) *sea_cache = AnalyzeEquilibrium(scene, out.contacts, options.sea);
    out.sea = **sea_cache;
    out.graph = SeaGraph(scene, *out.sea, options.strategy.sea_certain_only);
    out.failed = out.sea->failed;
    if (out.failed) out.failure = out.sea->lp_status;
    return out;
  }
  AddActRelations(scene, g_hat_W, options.strategy, &out);
  if (options.strategy.uncertainty_detection) AddUncertainEdges(scene, options, &out);
  return out;
}

}  // namespace supportbench
