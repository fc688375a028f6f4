// The support graph: objects as nodes, directed edges "from supports to".
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace supportbench {

// How an edge came about (paper Fig. 2): black certain, blue unknown, red uncertain.
enum class EdgeKind { kCertain = 0, kUnknown = 1, kUncertain = 2 };

// "certain", "unknown", "uncertain".
const char* EdgeKindName(EdgeKind kind);
// Parses an edge kind name; throws std::invalid_argument naming the value.
EdgeKind ParseEdgeKind(const std::string& name);

// One directed support edge between node indices: `from` supports `to`.
struct Edge {
  int from = 0;
  int to = 0;
  EdgeKind kind = EdgeKind::kCertain;
  bool operator==(const Edge& o) const {
    return from == o.from && to == o.to && kind == o.kind;
  }
};

// A directed graph over named nodes with at most one edge per ordered pair.
class SupportGraph {
 public:
  SupportGraph() = default;
  explicit SupportGraph(std::vector<std::string> nodes);

  const std::vector<std::string>& nodes() const { return nodes_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  // Index of a node by name, or -1.
  int IndexOf(const std::string& name) const;
  // Appends a node (e.g. a hand) and returns its index; an existing name returns its index.
  int AddNode(const std::string& name);

  // Adds (from, to). If the pair already has an edge, the existing kind is kept unless
  // `kind` is more certain (certain < unknown < uncertain in doubt). Self-loops are ignored.
  void AddEdge(int from, int to, EdgeKind kind);
  void RemoveEdge(int from, int to);
  bool HasEdge(int from, int to) const;
  // Kind of an existing edge; throws std::out_of_range if absent.
  EdgeKind Kind(int from, int to) const;
  int num_edges() const { return static_cast<int>(edges_.size()); }

  // Edges sorted by (from, to) node index.
  std::vector<Edge> Edges() const;
  // Edges sorted by (from name, to name): the order used in files.
  std::vector<Edge> EdgesByName() const;
  // Indices of nodes that `node` supports directly / that support `node` directly.
  std::vector<int> Successors(int node) const;
  std::vector<int> Predecessors(int node) const;

  // Transitive closure: (u, v) for every v reachable from u by a path of >= 1 edge.
  // A node on a cycle reaches itself; those self pairs are left out.
  std::set<std::pair<int, int>> ClosurePairs() const;
  // The closure as a graph whose edges are all certain.
  SupportGraph Closure() const;

  // Strongly connected components: component index per node, in topological order of
  // the condensation (a component only has edges to components with larger index).
  std::vector<int> StronglyConnectedComponents(int* num_components = nullptr) const;

  // Transitive reduction that is correct on cycles: edges inside a strongly connected
  // component stay; an edge between components stays iff its condensation edge is not
  // implied by a longer path of the condensation. Kinds are kept.
  SupportGraph TransitiveReduction() const;

  // Only the edges whose kind is in `kinds`.
  SupportGraph Filtered(const std::set<EdgeKind>& kinds) const;

  // GraphViz DOT, coloured as the paper's Fig. 2: black certain, blue unknown, red uncertain.
  // `title` becomes the graph label.
  std::string ToDot(const std::string& title = "") const;

  bool operator==(const SupportGraph& o) const {
    return nodes_ == o.nodes_ && edges_ == o.edges_;
  }

 private:
  std::vector<std::string> nodes_;
  std::map<std::pair<int, int>, EdgeKind> edges_;
};

}  // namespace supportbench
