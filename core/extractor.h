// The support-relation extractor (paper §III): act relations from separating planes,
// strategies for near-vertical planes, and uncertainty detection (UD).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/contacts.h"
#include "core/geometry.h"
#include "core/graph.h"
#include "core/sea.h"

namespace supportbench {

// What a strategy does with pairs whose separating plane is within alpha_max of vertical.
enum class UnknownPolicy { kNoSupport /* "N" */, kSupport /* "S" */ };

// Where a strategy's edges come from: the paper's geometric extractor, or static
// equilibrium analysis (core/sea.h).
enum class StrategyFamily { kGeometric, kSea };

// One extraction strategy: a<degrees><N|S>[+UD] (a0 means alpha_max = 0), or "sea" (every
// SEA edge, certain and uncertain) and "sea-certain" (certain SEA edges only).
struct Strategy {
  StrategyFamily family = StrategyFamily::kGeometric;
  bool sea_certain_only = false;  // sea-certain
  double alpha_max_deg = 10;      // the paper's α_max (§III-B), in degrees
  UnknownPolicy unknown = UnknownPolicy::kNoSupport;
  bool uncertainty_detection = true;

  // Canonical name: "a0", "a10N", "a10S+UD", "a7.5N+UD", "sea", "sea-certain". a0 carries
  // no N/S letter.
  std::string Name() const;
  static Strategy Sea(bool certain_only);
  // Parses a name, case-insensitive ("A10n+ud" works). Throws std::invalid_argument.
  static Strategy Parse(const std::string& name);
  bool operator==(const Strategy& o) const {
    if (family != o.family) return false;
    if (family == StrategyFamily::kSea) return sea_certain_only == o.sea_certain_only;
    return alpha_max_deg == o.alpha_max_deg && unknown == o.unknown &&
           uncertainty_detection == o.uncertainty_detection;
  }
};

// The paper's six: a0 a10N a10S a0+UD a10N+UD a10S+UD.
std::vector<Strategy> PaperStrategies();
// The comparison table's default rows: the paper's six, then sea and sea-certain.
std::vector<Strategy> DefaultTableStrategies();

struct ExtractorOptions {
  Strategy strategy;               // default a10N+UD, the paper's recommendation
  double contact_margin_m = 0.01;  // delta_c
  double rs_min = 0.7;             // r_s,min
  int polygon_sides = 64;          // segments per circle in ground projections
  SeaOptions sea;                  // used by the sea strategies only
  // Throws std::invalid_argument naming the bad field and value.
  void Validate() const;
};

// The act relation of one contact pair.
struct ActRelation {
  int contact = 0;             // index into Extraction::contacts
  int acting = -1;             // object above the plane (exerts force), -1 if unknown/none
  int reacting = -1;           // object below the plane
  double plane_angle_deg = 0;  // asin(|n . g_hat|): 0 vertical plane, 90 horizontal
  bool unknown = false;        // plane angle below alpha_max
};

// One UD evaluation for a base edge (a supports b): is a itself well supported?
struct UdCheck {
  int a = 0;
  int b = 0;
  double support_ratio = 0;  // r_s of a without b
  bool added = false;        // (b, a) added as uncertain
};

struct Extraction {
  SupportGraph graph;
  std::vector<Contact> contacts;
  std::vector<ActRelation> acts;
  std::vector<UdCheck> ud_checks;
  std::optional<SeaAnalysis> sea;  // the sea strategies' regions, LP status and slacks
  // True when the strategy could not produce a graph (an LP solver failure); the graph is
  // then empty and `failure` says why. Scoring counts it as a failed scene.
  bool failed = false;
  std::string failure;
};

// Runs the extractor on a scene. Static objects are never supported and never get UD.
Extraction ExtractSupport(const Scene& scene, const ExtractorOptions& options);

// Same, reusing contacts already computed with options.contact_margin_m (for running
// several strategies on one scene).
Extraction ExtractSupport(const Scene& scene, const ExtractorOptions& options,
                          std::vector<Contact> contacts);

// Same, for several strategies on one scene with the same contacts and options.sea: the
// static equilibrium analysis, which `sea` and `sea-certain` share (they differ only in the
// edges they keep), runs once. `sea_cache` starts empty; the first sea strategy fills it and
// the next reuses it.
Extraction ExtractSupport(const Scene& scene, const ExtractorOptions& options,
                          std::vector<Contact> contacts, std::optional<SeaAnalysis>* sea_cache);

}  // namespace supportbench
