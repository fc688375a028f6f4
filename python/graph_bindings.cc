// supportbench.Graph, extract, check_action, apply_effects and score: the extractor
// (paper §III), the STRIPS action check (§IV-A) and eq. 6 on graphs held by Python.
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/actions.h"
#include "core/extractor.h"
#include "core/metrics.h"
#include "python/bindings.h"
#include "scenes/extraction_io.h"

namespace supportbench::python {
namespace {

// {"from": id, "to": id, "kind": name}, as edges appear in graph files.
py::dict EdgeDict(const SupportGraph& g, const Edge& e) {
  py::dict d;
  d["from"] = g.nodes()[e.from];
  d["to"] = g.nodes()[e.to];
  d["kind"] = EdgeKindName(e.kind);
  return d;
}

py::list EdgeList(const SupportGraph& g, const std::vector<Edge>& edges) {
  py::list out;
  for (const Edge& e : edges) out.append(EdgeDict(g, e));
  return out;
}

// Index of a node by id; ValueError naming the argument, the id and the nodes otherwise.
int NodeIndex(const SupportGraph& g, const std::string& id, const char* what) {
  const int i = g.IndexOf(id);
  if (i >= 0) return i;
  std::string nodes;
  for (const std::string& n : g.nodes()) nodes += (nodes.empty() ? "" : ", ") + n;
  throw std::invalid_argument(std::string(what) + ": no node \"" + id + "\" in the graph (" +
                              nodes + ")");
}

// The strategy parser of the command line; a number too long for a double is a bad name too.
Strategy ParseStrategy(const std::string& name) {
  try {
    return Strategy::Parse(name);
  } catch (const std::out_of_range&) {
    throw std::invalid_argument("unknown strategy \"" + name + "\": number out of range");
  }
}

// A derived graph (closure, reduction, filter): same kind, strategy and static ids, no details.
PyGraph Derived(const PyGraph& g, SupportGraph graph) {
  PyGraph out;
  out.doc = g.doc;
  out.doc.graph = std::move(graph);
  out.static_ids = g.static_ids;
  return out;
}

PyGraph GraphFromJson(const std::string& text, const std::string& source) {
  PyGraph g;
  g.doc = ParseGraph(text, source);
  return g;
}

// The extractor with the command line's option checks; the GIL is released while it runs.
PyGraph Extract(const PyScene& s, const std::string& strategy, double contact_margin_m,
                double rs_min) {
  ExtractorOptions options;
  options.strategy = ParseStrategy(strategy);
  options.contact_margin_m = contact_margin_m;
  options.rs_min = rs_min;
  options.Validate();
  Extraction ex;
  {
    py::gil_scoped_release release;
    ex = ExtractSupport(s.scene, options);
  }
  PyGraph g;
  g.doc.graph = ex.graph;
  g.doc.kind = "hypothesis";
  g.doc.strategy = options.strategy.Name();
  g.static_ids = StaticIds(s.scene);
  g.details_json = ExtractionDetailsJson(s.scene, ex);
  return g;
}

// bench/perf/python_bench.py: the extractor alone, `repeats` times on one scene with the GIL
// released; the median seconds per call (what a Python extract() adds is measured against it).
double ExtractSeconds(const PyScene& s, const std::string& strategy, int repeats) {
  if (repeats < 1) throw std::invalid_argument("repeats must be >= 1");
  ExtractorOptions options;
  options.strategy = ParseStrategy(strategy);
  options.Validate();
  std::vector<double> seconds;
  py::gil_scoped_release release;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const Extraction ex = ExtractSupport(s.scene, options);
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
  return seconds[seconds.size() / 2];
}

// Per node: is it static? From `static_ids` (ids absent from the graph are ignored).
std::vector<bool> StaticMask(const SupportGraph& g, const std::vector<std::string>& static_ids) {
  std::vector<bool> mask(g.num_nodes(), false);
  for (const std::string& id : static_ids) {
    const int i = g.IndexOf(id);
    if (i >= 0) mask[i] = true;
  }
  return mask;
}

py::list NodeNames(const SupportGraph& g, const std::vector<int>& nodes) {
  py::list out;
  for (int i : nodes) out.append(g.nodes()[i]);
  return out;
}

// CheckAction by node ids; `static_ids` overrides the graph's own list when given.
py::dict CheckActionById(const PyGraph& g, const std::string& action, const std::string& target,
                         const std::string& from,
                         const std::optional<std::vector<std::string>>& static_ids) {
  const SupportGraph& graph = g.doc.graph;
  const ActionType type = ParseActionType(action);
  const int t = NodeIndex(graph, target, "check_action: target");
  const int f = NodeIndex(graph, from, "check_action: from");
  const ActionCheck c =
      CheckAction(graph, type, t, f, StaticMask(graph, static_ids.value_or(g.static_ids)));
  py::dict out;
  out["verdict"] = ActionVerdictName(c.verdict);
  out["reasons"] = c.reasons;
  out["violating_edges"] = EdgeList(graph, c.violating_edges);
  out["uncertain_edges"] = EdgeList(graph, c.uncertain_edges);
  out["objects_to_secure"] = NodeNames(graph, c.objects_to_secure);
  out["other_supported"] = NodeNames(graph, c.other_supported);
  return out;
}

PyGraph ApplyEffectsById(const PyGraph& g, const std::string& action, const std::string& target,
                         const std::string& from, const std::string& hand) {
  const SupportGraph& graph = g.doc.graph;
  const ActionType type = ParseActionType(action);
  const int t = NodeIndex(graph, target, "apply_effects: target");
  const int f = NodeIndex(graph, from, "apply_effects: from");
  return Derived(g, ApplyEffects(graph, type, t, f, hand));
}

// Precision, recall and F1 of edge counts, with the counts.
py::dict ScoreDict(const EdgeScore& s) {
  py::dict out;
  out["precision"] = s.precision();
  out["recall"] = s.recall();
  out["f1"] = s.f1();
  out["true_positives"] = s.true_positives;
  out["hypothesis_edges"] = s.hypothesis_edges;
  out["ground_truth_edges"] = s.ground_truth_edges;
  return out;
}

// Eq. 6 by node name.
py::dict Score(const PyGraph& hypothesis, const PyGraph& truth) {
  return ScoreDict(ScoreEdges(NamedEdges(hypothesis.doc.graph), NamedEdges(truth.doc.graph)));
}

// Eq. 6 on counts summed over scenes (micro average); counts must be consistent.
py::dict ScoreCounts(int true_positives, int hypothesis_edges, int ground_truth_edges) {
  if (true_positives < 0 || true_positives > hypothesis_edges ||
      true_positives > ground_truth_edges) {
    throw std::invalid_argument(
        "score counts: need 0 <= true_positives <= hypothesis_edges "
        "and <= ground_truth_edges, got " +
        std::to_string(true_positives) + ", " + std::to_string(hypothesis_edges) + ", " +
        std::to_string(ground_truth_edges));
  }
  EdgeScore s;
  s.true_positives = true_positives;
  s.hypothesis_edges = hypothesis_edges;
  s.ground_truth_edges = ground_truth_edges;
  return ScoreDict(s);
}

// Edge kinds by name ("certain", "unknown", "uncertain").
std::set<EdgeKind> ParseKinds(const std::vector<std::string>& names) {
  std::set<EdgeKind> kinds;
  for (const std::string& n : names) kinds.insert(ParseEdgeKind(n));
  return kinds;
}

py::object OptionalText(const std::string& text) {
  return text.empty() ? py::object(py::none()) : py::object(py::str(text));
}

using GraphClass = py::class_<PyGraph>;

// Graph.from_json, from_dict and from_file: graphs from JSON text, a dict or a file.
void BindGraphConstructors(GraphClass& c) {
  c.def_static(
       "from_json", [](const std::string& text) { return GraphFromJson(text, "<json>"); },
       py::arg("text"), "A graph from supportbench.graph JSON text.")
      .def_static(
          "from_dict",
          [](const py::object& d) {
            if (!py::isinstance<py::dict>(d)) {
              Raise(PyExc_TypeError, "Graph.from_dict: expected a dict, got " + TypeName(d));
            }
            return GraphFromJson(PythonToJsonText(d, "<dict>"), "<dict>");
          },
          py::arg("data"), "A graph from a dict shaped like the graph JSON.")
      .def_static(
          "from_file",
          [](const py::object& path) {
            const std::string p = PathArgument(path, "Graph.from_file");
            return GraphFromJson(ReadExistingFile(p), p);
          },
          py::arg("path"), "A graph from a supportbench.graph file (groundtruth.json, ...).");
}

// Graph's read-only properties: nodes, edges, kind, strategy, gt_mode, static_ids, details,
// num_edges.
void BindGraphProperties(GraphClass& c) {
  c.def_property_readonly("nodes", [](const PyGraph& g) { return g.doc.graph.nodes(); })
      .def_property_readonly(
          "edges",
          [](const PyGraph& g) { return EdgeList(g.doc.graph, g.doc.graph.EdgesByName()); },
          "[{'from', 'to', 'kind'}] sorted by (from, to) name, as in graph files.")
      .def_property_readonly("kind", [](const PyGraph& g) { return g.doc.kind; })
      .def_property_readonly("strategy",
                             [](const PyGraph& g) { return OptionalText(g.doc.strategy); })
      .def_property_readonly("gt_mode",
                             [](const PyGraph& g) { return OptionalText(g.doc.gt_mode); })
      .def_property_readonly(
          "static_ids", [](const PyGraph& g) { return g.static_ids; },
          "Static objects of the scene (never moved by check_action).")
      .def_property_readonly(
          "details",
          [](const PyGraph& g) {
            return g.details_json.empty() ? py::object(py::none()) : JsonLoads(g.details_json);
          },
          "extract: contacts (normal_a_to_b_W, distance_m, p_WPlane, plane_angle_deg, unknown, "
          "acting) and ud_checks (support_ratio, added), as `extract --details` writes them. "
          "groundtruth: R, contact pairs, rest forces and motions. None for graphs read from "
          "files. A fresh copy on each access.")
      .def_property_readonly("num_edges", [](const PyGraph& g) { return g.doc.graph.num_edges(); });
}

// Graph's queries by node name: has_edge, edge_kind, supporters, supported.
void BindGraphQueries(GraphClass& c) {
  c.def(
       "has_edge",
       [](const PyGraph& g, const std::string& from, const std::string& to) {
         const int f = g.doc.graph.IndexOf(from), t = g.doc.graph.IndexOf(to);
         return f >= 0 && t >= 0 && g.doc.graph.HasEdge(f, t);
       },
       py::arg("from_"), py::arg("to"))
      .def(
          "edge_kind",
          [](const PyGraph& g, const std::string& from, const std::string& to) -> py::object {
            const int f = g.doc.graph.IndexOf(from), t = g.doc.graph.IndexOf(to);
            if (f < 0 || t < 0 || !g.doc.graph.HasEdge(f, t)) return py::none();
            return py::str(EdgeKindName(g.doc.graph.Kind(f, t)));
          },
          py::arg("from_"), py::arg("to"), "The edge's kind, or None if there is no edge.")
      .def(
          "supporters",
          [](const PyGraph& g, const std::string& id) {
            const SupportGraph& graph = g.doc.graph;
            return NodeNames(graph, graph.Predecessors(NodeIndex(graph, id, "supporters")));
          },
          py::arg("id"), "Nodes that support `id` directly.")
      .def(
          "supported",
          [](const PyGraph& g, const std::string& id) {
            const SupportGraph& graph = g.doc.graph;
            return NodeNames(graph, graph.Successors(NodeIndex(graph, id, "supported")));
          },
          py::arg("id"), "Nodes that `id` supports directly.");
}

// Graphs derived from a Graph: closure, transitive_reduction, filtered.
void BindGraphDerived(GraphClass& c) {
  c.def(
       "closure", [](const PyGraph& g) { return Derived(g, g.doc.graph.Closure()); },
       "The transitive closure (all edges certain).")
      .def(
          "transitive_reduction",
          [](const PyGraph& g) { return Derived(g, g.doc.graph.TransitiveReduction()); },
          "The transitive reduction, correct on cycles; kinds kept.")
      .def(
          "filtered",
          [](const PyGraph& g, const std::vector<std::string>& kinds) {
            return Derived(g, g.doc.graph.Filtered(ParseKinds(kinds)));
          },
          py::arg("kinds"), "Only the edges of these kinds, e.g. ['certain'].");
}

// Graph as text and values: to_json, to_dict, to_dot, save, equality, repr and pickling.
void BindGraphSerialization(GraphClass& c) {
  c.def(
       "to_json", [](const PyGraph& g) { return GraphToJson(g.doc); },
       "The graph file text, exactly as `supportbench extract` prints it.")
      .def("to_dict", [](const PyGraph& g) { return JsonLoads(GraphToJson(g.doc)); })
      .def(
          "to_dot",
          [](const PyGraph& g, const std::string& title) { return g.doc.graph.ToDot(title); },
          py::arg("title") = "", "GraphViz DOT, coloured as paper Fig. 2.")
      .def(
          "save",
          [](const PyGraph& g, const py::object& path) {
            WriteFileAtomic(PathArgument(path, "Graph.save"), GraphToJson(g.doc));
          },
          py::arg("path"), "Writes the graph file atomically.")
      .def(
          "__eq__",
          [](const PyGraph& a, const PyGraph& b) {
            return GraphToJson(a.doc) == GraphToJson(b.doc);
          },
          py::is_operator())
      .def("__repr__",
           [](const PyGraph& g) {
             const std::string what = g.doc.kind == "hypothesis" ? g.doc.strategy : g.doc.gt_mode;
             return "<supportbench.Graph " + g.doc.kind + " " + what + ": " +
                    std::to_string(g.doc.graph.num_nodes()) + " nodes, " +
                    std::to_string(g.doc.graph.num_edges()) + " edges>";
           })
      .def(py::pickle(
          [](const PyGraph& g) {
            return py::make_tuple(GraphToJson(g.doc), g.static_ids, py::bytes(g.details_json));
          },
          [](const py::tuple& t) {
            if (t.size() != 3) Raise(PyExc_ValueError, "Graph: bad pickle state");
            PyGraph g = GraphFromJson(t[0].cast<std::string>(), "<pickle>");
            g.static_ids = t[1].cast<std::vector<std::string>>();
            g.details_json = t[2].cast<std::string>();
            return g;
          }));
}

// The Graph class: constructors, properties, queries, derived graphs and serialization.
void BindGraphClass(py::module_& m) {
  GraphClass c(m, "Graph",
               "A support graph: `from` supports `to`; edges are certain, unknown or "
               "uncertain (paper Fig. 2). kind is 'hypothesis' (with its strategy) or "
               "'ground_truth' (with its gt_mode).");
  BindGraphConstructors(c);
  BindGraphProperties(c);
  BindGraphQueries(c);
  BindGraphDerived(c);
  BindGraphSerialization(c);
}

}  // namespace

void BindGraph(py::module_& m) {
  BindGraphClass(m);
  const ExtractorOptions defaults;
  m.def("extract", &Extract, py::arg("scene"), py::arg("strategy") = defaults.strategy.Name(),
        py::arg("contact_margin") = defaults.contact_margin_m, py::arg("rs_min") = defaults.rs_min,
        "The support graph of a scene with one strategy (paper §III).");
  m.def("check_action", &CheckActionById, py::arg("graph"), py::arg("action"), py::arg("target"),
        py::arg("from_"), py::arg("static_ids") = py::none(),
        "Whether push/lift(target, from) is allowed, refused or unsafe on this graph.");
  m.def("apply_effects", &ApplyEffectsById, py::arg("graph"), py::arg("action"), py::arg("target"),
        py::arg("from_"), py::arg("hand") = "hand",
        "The graph after the action's STRIPS effects (lift: not SUPP(from, target), "
        "SUPP(hand, target)).");
  m.def("score", &Score, py::arg("hypothesis"), py::arg("truth"),
        "Precision, recall and F1 of eq. 6 by node name, with the edge counts.");
  m.def("_score_counts", &ScoreCounts, py::arg("true_positives"), py::arg("hypothesis_edges"),
        py::arg("ground_truth_edges"));
  m.def("_extract_seconds", &ExtractSeconds, py::arg("scene"), py::arg("strategy"),
        py::arg("repeats"), "Median seconds of the bare C++ extractor (bench/perf).");
  m.def(
      "strategy_name", [](const std::string& name) { return ParseStrategy(name).Name(); },
      py::arg("name"), "The canonical name of a strategy (ValueError if unknown).");
}

}  // namespace supportbench::python
