// `supportbench extract`: the support-relation extractor on one scene file.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/extractor.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/commands.h"

namespace supportbench::cli {
namespace {

struct ExtractArgs {
  std::string scene_path;
  std::string strategy = "a10N+UD";
  double contact_margin_m = 0.01;
  double rs_min = 0.7;
  std::string dot_path;
  std::string details_path;
  bool summary = false;
};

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

// Contacts, act relations and UD ratios, for users who want to see why an edge exists.
std::string DetailsJson(const Scene& scene, const Extraction& ex) {
  nlohmann::json j;
  j["format"] = "supportbench.extraction_details";
  j["version"] = 1;
  const auto id = [&](int i) { return scene.objects[i].id; };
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
  j["ud_checks"] = nlohmann::json::array();
  for (const UdCheck& u : ex.ud_checks) {
    j["ud_checks"].push_back(
        {{"a", id(u.a)}, {"b", id(u.b)}, {"support_ratio", u.support_ratio}, {"added", u.added}});
  }
  if (ex.sea) j["sea"] = SeaJson(scene, *ex.sea);
  return j.dump(2) + "\n";
}

}  // namespace

std::function<int()> ExtractSetup(CLI::App& sub, const HeavyLayers& layers) {
  auto args = std::make_shared<ExtractArgs>();
  sub.add_option("scene", args->scene_path, "Scene file (supportbench.scene JSON)")->required();
  sub.add_option("--strategy", args->strategy,
                 "a<deg><N|S>[+UD]: a0 a10N a10S a0+UD a10N+UD a10S+UD, or sea, sea-certain "
                 "(static equilibrium analysis); case-insensitive")
      ->capture_default_str();
  sub.add_option("--contact-margin", args->contact_margin_m, "Contact margin delta_c in metres")
      ->capture_default_str();
  sub.add_option("--rs-min", args->rs_min, "UD threshold r_s,min on the support area ratio")
      ->capture_default_str();
  sub.add_option("--dot", args->dot_path, "Also write the graph as GraphViz DOT to this file");
  sub.add_option("--details", args->details_path,
                 "Also write contacts, plane angles and UD ratios as JSON to this file (sea: also "
                 "contact regions, LP status, object slacks, removals)");
  sub.add_flag("--summary", args->summary, "Print one summary line instead of the graph JSON");
  return [args]() {
    ExtractorOptions options;
    options.strategy = Strategy::Parse(args->strategy);
    options.contact_margin_m = args->contact_margin_m;
    options.rs_min = args->rs_min;
    options.Validate();
    const Scene scene = ReadSceneFile(args->scene_path);
    const Extraction ex = ExtractSupport(scene, options);

    // Optional files first, so stdout is only written once everything succeeded.
    GraphDocument doc;
    doc.graph = ex.graph;
    doc.kind = "hypothesis";
    doc.strategy = options.strategy.Name();
    if (!args->dot_path.empty()) {
      WriteFileAtomic(args->dot_path, ex.graph.ToDot(scene.name + " " + doc.strategy));
    }
    if (!args->details_path.empty()) WriteFileAtomic(args->details_path, DetailsJson(scene, ex));
    if (ex.failed) {
      throw std::runtime_error(args->scene_path + ": strategy " + doc.strategy +
                               " failed: " + ex.failure);
    }

    if (args->summary) {
      int counts[3] = {0, 0, 0};
      for (const Edge& e : ex.graph.Edges()) ++counts[static_cast<int>(e.kind)];
      std::cout << fmt::format(
          "{:<12} {:>3} objects {:>4} contacts  {}: {} edges ({} certain, "
          "{} unknown, {} uncertain)\n",
          scene.name, scene.objects.size(), ex.contacts.size(), doc.strategy, ex.graph.num_edges(),
          counts[0], counts[1], counts[2]);
    } else {
      std::cout << GraphToJson(doc);
    }
    return 0;
  };
}

}  // namespace supportbench::cli
