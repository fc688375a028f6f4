// Precision and recall of support hypotheses against ground truth (paper eq. 6).
#include "core/metrics.h"

#include <algorithm>
#include <iterator>
#include <vector>

namespace supportbench {

// Eq. 6: |E_GT ∩ E_HYP| / |E_HYP|; nothing claimed scores 1.
double EdgeScore::precision() const {
  if (hypothesis_edges == 0) return 1.0;
  return static_cast<double>(true_positives) / hypothesis_edges;
}

// Eq. 6: |E_GT ∩ E_HYP| / |E_GT|; nothing to find scores 1.
double EdgeScore::recall() const {
  if (ground_truth_edges == 0) return 1.0;
  return static_cast<double>(true_positives) / ground_truth_edges;
}

// Harmonic mean of precision and recall; 0 when both are 0.
double EdgeScore::f1() const {
  const double p = precision(), r = recall();
  if (p + r == 0) return 0.0;
  return 2 * p * r / (p + r);
}

// Every edge, whatever its kind, as a (from name, to name) pair.
std::set<NamedEdge> NamedEdges(const SupportGraph& graph) {
  std::set<NamedEdge> out;
  for (const Edge& e : graph.Edges()) out.emplace(graph.nodes()[e.from], graph.nodes()[e.to]);
  return out;
}

// Every edge, whatever its kind, as a (from index, to index) pair.
std::set<IndexEdge> IndexEdges(const SupportGraph& graph) {
  std::set<IndexEdge> out;
  for (const Edge& e : graph.Edges()) out.emplace(e.from, e.to);
  return out;
}

// Counts the edges of both sets and those they share.
template <typename E>
static EdgeScore CountShared(const std::set<E>& hypothesis, const std::set<E>& truth) {
  EdgeScore score;
  score.hypothesis_edges = static_cast<int>(hypothesis.size());
  score.ground_truth_edges = static_cast<int>(truth.size());
  std::vector<E> common;
  std::set_intersection(hypothesis.begin(), hypothesis.end(), truth.begin(), truth.end(),
                        std::back_inserter(common));
  score.true_positives = static_cast<int>(common.size());
  return score;
}

EdgeScore ScoreEdges(const std::set<NamedEdge>& hypothesis, const std::set<NamedEdge>& truth) {
  return CountShared(hypothesis, truth);
}

EdgeScore ScoreEdges(const std::set<IndexEdge>& hypothesis, const std::set<IndexEdge>& truth) {
  return CountShared(hypothesis, truth);
}

}  // namespace supportbench
