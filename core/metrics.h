// Precision and recall of support hypotheses against ground truth (paper eq. 6).
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/graph.h"

namespace supportbench {

using NamedEdge = std::pair<std::string, std::string>;  // (from id, to id)
using IndexEdge = std::pair<int, int>;                  // (from index, to index)

struct EdgeScore {
  int true_positives = 0;
  int hypothesis_edges = 0;    // |E_HYP|
  int ground_truth_edges = 0;  // |E_GT|
  // Eq. 6; an empty denominator scores 1 (nothing claimed / nothing to find).
  double precision() const;
  double recall() const;
  double f1() const;
};

// Edge sets by node name, so graphs over different node lists compare (graph files, drawings).
std::set<NamedEdge> NamedEdges(const SupportGraph& graph);
EdgeScore ScoreEdges(const std::set<NamedEdge>& hypothesis, const std::set<NamedEdge>& truth);

// Edge sets by node index, for graphs whose indices mean the same objects.
std::set<IndexEdge> IndexEdges(const SupportGraph& graph);
EdgeScore ScoreEdges(const std::set<IndexEdge>& hypothesis, const std::set<IndexEdge>& truth);

}  // namespace supportbench
