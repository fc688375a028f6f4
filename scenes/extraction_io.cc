// The extraction details file: contacts, act relations and UD checks by object id.
#include "scenes/extraction_io.h"

#include <nlohmann/json.hpp>

namespace supportbench {
namespace {

// The sea strategies' evidence: contact regions, LP status, every object's nominal slack,
// the samples, what falls in each nominal removal and how often each edge held.
nlohmann::json SeaJson(const Scene& scene, const SeaAnalysis& sea) {
  const auto id = [&](int i) { return scene.objects[i].id; };
  const auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
  nlohmann::json j;
  j["lp_solver"] = "COIN-OR Clp";
  j["lp_status"] = sea.lp_status;
  j["failed"] = sea.failed;
  j["lp_solves"] = sea.lp_solves;
  j["lp_iterations"] = sea.lp_iterations;
  j["local_settled"] = sea.local_settled;
  j["warnings"] = sea.warnings;
  j["regions"] = nlohmann::json::array();
  for (const ContactRegion& r : sea.regions) {
    nlohmann::json rj = {{"a", id(r.a)},
                         {"b", id(r.b)},
                         {"kind", RegionKindName(r.kind)},
                         {"valid", r.valid},
                         {"area_m2", r.area_m2},
                         {"length_m", r.length_m},
                         {"normal_a_to_b_W", vec(r.normal_W)}};
    rj["vertices_W"] = nlohmann::json::array();
    for (const auto& v : r.vertices_W) rj["vertices_W"].push_back(vec(v));
    if (!r.warning.empty()) rj["warning"] = r.warning;
    j["regions"].push_back(rj);
  }
  j["object_slack"] = nlohmann::json::object();
  for (size_t i = 0; i < scene.objects.size() && i < sea.object_slack.size(); ++i) {
    if (!scene.objects[i].is_static)
      j["object_slack"][id(static_cast<int>(i))] = sea.object_slack[i];
  }
  j["samples"] = nlohmann::json::array();
  for (const SeaSample& s : sea.samples) {
    nlohmann::json sj = {{"name", s.name}, {"mu", s.mu}};
    if (s.shift_com) sj["com_direction_W"] = vec(s.direction_W);
    j["samples"].push_back(sj);
  }
  j["removals"] = nlohmann::json::array();
  for (const SeaRemoval& r : sea.removals) {
    nlohmann::json falls = nlohmann::json::array();
    for (int f : r.falls) falls.push_back(id(f));
    j["removals"].push_back({{"removed", id(r.removed)}, {"falls", falls}});
  }
  j["edges"] = nlohmann::json::array();
  for (const SeaEdgeSamples& e : sea.edges) {
    j["edges"].push_back(
        {{"from", id(e.from)}, {"to", id(e.to)}, {"held", e.held}, {"samples", e.samples}});
  }
  return j;
}

}  // namespace

std::string ExtractionDetailsJson(const Scene& scene, const Extraction& ex) {
  nlohmann::json j;
  j["format"] = "supportbench.extraction_details";
  j["version"] = 1;
  const auto id = [&](int i) { return scene.objects[i].id; };

  // One entry per contact pair, with the act relation of its separating plane.
  j["contacts"] = nlohmann::json::array();
  for (size_t k = 0; k < ex.contacts.size(); ++k) {
    const Contact& c = ex.contacts[k];
    nlohmann::json cj;
    cj["a"] = id(c.a);
    cj["b"] = id(c.b);
    cj["distance_m"] = c.distance_m;
    cj["normal_a_to_b_W"] = {c.normal_W.x(), c.normal_W.y(), c.normal_W.z()};
    cj["p_WPlane"] = {c.p_WPlane.x(), c.p_WPlane.y(), c.p_WPlane.z()};
    // Act relations exist for the geometric strategies only (sea has its own evidence).
    if (k < ex.acts.size()) {
      const ActRelation& act = ex.acts[k];
      cj["plane_angle_deg"] = act.plane_angle_deg;
      cj["unknown"] = act.unknown;
      cj["acting"] = act.acting >= 0 ? nlohmann::json(id(act.acting)) : nlohmann::json();
    }
    j["contacts"].push_back(cj);
  }

  // One entry per UD evaluation of a base edge.
  j["ud_checks"] = nlohmann::json::array();
  for (const UdCheck& u : ex.ud_checks) {
    j["ud_checks"].push_back(
        {{"a", id(u.a)}, {"b", id(u.b)}, {"support_ratio", u.support_ratio}, {"added", u.added}});
  }
  if (ex.sea) j["sea"] = SeaJson(scene, *ex.sea);
  return j.dump(2) + "\n";
}

}  // namespace supportbench
