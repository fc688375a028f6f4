// The extraction details file: contacts, act relations and UD checks by object id.
#include "scenes/extraction_io.h"

#include <nlohmann/json.hpp>

namespace supportbench {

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
  return j.dump(2) + "\n";
}

}  // namespace supportbench
