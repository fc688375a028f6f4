#include "core/graph.h"

#include <algorithm>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "core/check.h"
#include "core/enum_names.h"

namespace supportbench {

// The names of EdgeKind, one table both ways (core/enum_names.h).
constexpr EnumNames<EdgeKind, 3> kEdgeKindNames{"edge kind",
                                                {{{EdgeKind::kCertain, "certain"},
                                                  {EdgeKind::kUnknown, "unknown"},
                                                  {EdgeKind::kUncertain, "uncertain"}}}};

const char* EdgeKindName(EdgeKind kind) { return kEdgeKindNames.Name(kind); }

EdgeKind ParseEdgeKind(const std::string& name) { return kEdgeKindNames.Parse(name); }

SupportGraph::SupportGraph(std::vector<std::string> nodes) : nodes_(std::move(nodes)) {}

int SupportGraph::IndexOf(const std::string& name) const {
  for (size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int SupportGraph::AddNode(const std::string& name) {
  const int existing = IndexOf(name);
  if (existing >= 0) return existing;
  nodes_.push_back(name);
  return num_nodes() - 1;
}

void SupportGraph::AddEdge(int from, int to, EdgeKind kind) {
  if (from < 0 || to < 0 || from >= num_nodes() || to >= num_nodes()) {
    throw std::out_of_range("edge (" + std::to_string(from) + ", " + std::to_string(to) +
                            ") outside a graph of " + std::to_string(num_nodes()) + " nodes");
  }
  if (from == to) return;
  auto [it, inserted] = edges_.emplace(std::make_pair(from, to), kind);
  // Keep the more certain label when the same pair is derived twice.
  if (!inserted && static_cast<int>(kind) < static_cast<int>(it->second)) it->second = kind;
}

void SupportGraph::RemoveEdge(int from, int to) { edges_.erase({from, to}); }

bool SupportGraph::HasEdge(int from, int to) const { return edges_.count({from, to}) > 0; }

EdgeKind SupportGraph::Kind(int from, int to) const { return edges_.at({from, to}); }

std::vector<Edge> SupportGraph::Edges() const {
  std::vector<Edge> out;
  out.reserve(edges_.size());
  for (const auto& [key, kind] : edges_) out.push_back({key.first, key.second, kind});
  return out;
}

std::vector<Edge> SupportGraph::EdgesByName() const {
  std::vector<Edge> out = Edges();
  std::sort(out.begin(), out.end(), [&](const Edge& a, const Edge& b) {
    if (nodes_[a.from] != nodes_[b.from]) return nodes_[a.from] < nodes_[b.from];
    return nodes_[a.to] < nodes_[b.to];
  });
  // Node names are unique, so the order is strict: writers rely on it for stable bytes.
  SUPPORTBENCH_ASSERT(std::adjacent_find(out.begin(), out.end(), [&](const Edge& a, const Edge& b) {
                        return nodes_[a.from] == nodes_[b.from] && nodes_[a.to] == nodes_[b.to];
                      }) == out.end());
  return out;
}

std::vector<int> SupportGraph::Successors(int node) const {
  std::vector<int> out;
  for (auto it = edges_.lower_bound({node, -1}); it != edges_.end() && it->first.first == node;
       ++it) {
    out.push_back(it->first.second);
  }
  return out;
}

std::vector<int> SupportGraph::Predecessors(int node) const {
  std::vector<int> out;
  for (const auto& [key, kind] : edges_) {
    if (key.second == node) out.push_back(key.first);
  }
  return out;
}

std::set<std::pair<int, int>> SupportGraph::ClosurePairs() const {
  // Breadth-first search from every node over the adjacency lists.
  std::vector<std::vector<int>> adj(nodes_.size());
  for (const auto& [key, kind] : edges_) adj[key.first].push_back(key.second);
  std::set<std::pair<int, int>> out;
  std::vector<char> seen(nodes_.size());
  std::vector<int> stack;
  for (int u = 0; u < num_nodes(); ++u) {
    std::fill(seen.begin(), seen.end(), 0);
    stack.assign(adj[u].begin(), adj[u].end());
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      if (seen[v]) continue;
      seen[v] = 1;
      if (v != u) out.insert({u, v});
      for (int w : adj[v]) {
        if (!seen[w]) stack.push_back(w);
      }
    }
  }
  return out;
}

SupportGraph SupportGraph::Closure() const {
  SupportGraph out(nodes_);
  for (const auto& [u, v] : ClosurePairs()) out.AddEdge(u, v, EdgeKind::kCertain);
  return out;
}

std::vector<int> SupportGraph::StronglyConnectedComponents(int* num_components) const {
  // Tarjan's algorithm, iterative; components come out in reverse topological order.
  const int n = num_nodes();
  std::vector<std::vector<int>> adj(n);
  for (const auto& [key, kind] : edges_) adj[key.first].push_back(key.second);
  std::vector<int> index(n, -1), low(n, 0), comp(n, -1), stack;
  std::vector<char> on_stack(n, 0);
  int next_index = 0, count = 0;
  struct Frame {
    int node;
    size_t child;
  };
  for (int root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    std::vector<Frame> call{{root, 0}};
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = 1;
    while (!call.empty()) {
      Frame& f = call.back();
      if (f.child < adj[f.node].size()) {
        const int w = adj[f.node][f.child++];
        if (index[w] < 0) {
          index[w] = low[w] = next_index++;
          stack.push_back(w);
          on_stack[w] = 1;
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[f.node] = std::min(low[f.node], index[w]);
        }
        continue;
      }
      // All children done: close the component if this node is its root.
      const int v = f.node;
      if (low[v] == index[v]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          comp[w] = count;
        } while (w != v);
        ++count;
      }
      call.pop_back();
      if (!call.empty()) low[call.back().node] = std::min(low[call.back().node], low[v]);
    }
  }
  // Reverse so that edges go from lower to higher component index.
  for (int& c : comp) c = count - 1 - c;
  if (num_components) *num_components = count;
  return comp;
}

SupportGraph SupportGraph::TransitiveReduction() const {
  int k = 0;
  const std::vector<int> comp = StronglyConnectedComponents(&k);
  // Condensation DAG edges.
  std::vector<std::set<int>> dag(k);
  for (const auto& [key, kind] : edges_) {
    const int a = comp[key.first], b = comp[key.second];
    if (a != b) dag[a].insert(b);
  }
  // reach[c]: components reachable from c by >= 1 edge, built in reverse topological order.
  std::vector<std::vector<char>> reach(k, std::vector<char>(k, 0));
  for (int c = k - 1; c >= 0; --c) {
    for (int d : dag[c]) {
      reach[c][d] = 1;
      for (int e = 0; e < k; ++e) reach[c][e] |= reach[d][e];
    }
  }
  // A condensation edge (a, b) is redundant if some other successor c of a reaches b.
  auto redundant = [&](int a, int b) {
    for (int c : dag[a]) {
      if (c != b && reach[c][b]) return true;
    }
    return false;
  };
  SupportGraph out(nodes_);
  for (const auto& [key, kind] : edges_) {
    const int a = comp[key.first], b = comp[key.second];
    if (a == b || !redundant(a, b)) out.AddEdge(key.first, key.second, kind);
  }
  return out;
}

SupportGraph SupportGraph::Filtered(const std::set<EdgeKind>& kinds) const {
  SupportGraph out(nodes_);
  for (const auto& [key, kind] : edges_) {
    if (kinds.count(kind)) out.AddEdge(key.first, key.second, kind);
  }
  return out;
}

namespace {
std::string DotQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}
}  // namespace

std::string SupportGraph::ToDot(const std::string& title) const {
  std::ostringstream os;
  os << "digraph support {\n";
  if (!title.empty()) os << "  label=" << DotQuote(title) << ";\n  labelloc=t;\n";
  os << "  rankdir=BT;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n";
  for (const std::string& n : nodes_) os << "  " << DotQuote(n) << ";\n";
  for (const Edge& e : EdgesByName()) {
    const char* color = e.kind == EdgeKind::kCertain   ? "black"
                        : e.kind == EdgeKind::kUnknown ? "blue"
                                                       : "red";
    // Certain edges are the rule: only the others carry their kind as a label.
    os << "  " << DotQuote(nodes_[e.from]) << " -> " << DotQuote(nodes_[e.to])
       << " [color=" << color;
    if (e.kind != EdgeKind::kCertain) {
      os << ", label=" << DotQuote(EdgeKindName(e.kind)) << ", fontcolor=" << color;
    }
    os << "];\n";
  }
  os << "}\n";
  return os.str();
}

}  // namespace supportbench
