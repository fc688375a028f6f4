"""extract, Graph, check_action, apply_effects and score (python/graph_bindings.cc), checked
against the command line on the bundled paper scenes."""

import json
import pickle

import pytest

import supportbench as sb
from conftest import cli_error, run_cli

PAPER = ["a0", "a10N", "a10S", "a0+UD", "a10N+UD", "a10S+UD"]
# Every strategy on the scenes where they differ (3b: UD, 3c: near-vertical planes), the
# default on the others: one command-line run each keeps the test quick.
CASES = [("fig3b", s) for s in PAPER] + [("fig3c", s) for s in PAPER] + [
    (n, "a10N+UD") for n in ("fig3a", "fig4", "vl_counterweight", "vp_shifted")
]


@pytest.mark.parametrize("name, strategy", CASES)
def test_graphs_and_details_equal_the_command_line(bundled, tmp_path, name, strategy):
    path = bundled / f"{name}.json"
    details = tmp_path / "details.json"
    _, out, _ = run_cli("extract", path, "--strategy", strategy, "--details", details)
    graph = sb.extract(sb.Scene.from_file(path), strategy=strategy)
    assert graph.to_json() == out
    assert graph.details == json.loads(details.read_text())
    assert graph.strategy == strategy and graph.kind == "hypothesis" and graph.gt_mode is None


def test_fig3b_graph_as_the_paper_describes(bundled):
    graph = sb.extract(bundled / "fig3b.json")
    assert graph.nodes == ["table", "C", "A", "B"]
    assert graph.edges == [
        {"from": "A", "to": "B", "kind": "certain"},
        {"from": "B", "to": "A", "kind": "uncertain"},
        {"from": "C", "to": "A", "kind": "certain"},
        {"from": "table", "to": "C", "kind": "certain"},
    ]
    assert graph.edge_kind("B", "A") == "uncertain" and graph.edge_kind("A", "table") is None
    assert graph.has_edge("C", "A") and not graph.has_edge("A", "C")
    assert graph.supporters("A") == ["C", "B"] and graph.supported("A") == ["B"]
    # Details: contacts with normals, distances and plane angles; UD's support ratio r_s(A).
    details = graph.details
    contact = next(c for c in details["contacts"] if {c["a"], c["b"]} == {"A", "B"})
    assert len(contact["normal_a_to_b_W"]) == 3 and abs(contact["plane_angle_deg"] - 90) < 1e-6
    ud = next(u for u in details["ud_checks"] if u["a"] == "A" and u["b"] == "B")
    assert ud["added"] and abs(ud["support_ratio"] - 0.25) < 0.02
    # Without UD there is no uncertain edge.
    assert not sb.extract(bundled / "fig3b.json", "a10N").has_edge("B", "A")


def test_options_reach_the_extractor(bundled):
    scene = sb.Scene.from_file(bundled / "fig3b.json")
    assert sb.extract(scene) == sb.extract(scene, "a10N+UD", 0.01, 0.7)
    assert sb.extract(scene, "A10n+ud").strategy == "a10N+UD"
    # r_s(A) = 0.25: a threshold below it adds no uncertain edge.
    assert not sb.extract(scene, rs_min=0.2).has_edge("B", "A")
    assert sb.extract(scene, contact_margin=0.0).num_edges <= sb.extract(scene).num_edges
    # Any name the C++ parser knows passes through.
    assert sb.extract(scene, "a7.5S+UD").strategy == sb.strategy_name("a7.5s+ud") == "a7.5S+UD"


def test_unknown_strategy_and_bad_options_raise_the_command_line_message(bundled):
    path = bundled / "fig3b.json"
    for args, kwargs in [
        (["--strategy", "b10"], {"strategy": "b10"}),
        (["--strategy", "a10"], {"strategy": "a10"}),
        (["--strategy", "a95N"], {"strategy": "a95N"}),
        (["--contact-margin", "-1"], {"contact_margin": -1}),
        (["--contact-margin", "1e308"], {"contact_margin": 1e308}),
        (["--rs-min", "1.5"], {"rs_min": 1.5}),
    ]:
        expected = cli_error("extract", path, *args)
        with pytest.raises(ValueError) as e:
            sb.extract(path, **kwargs)
        assert str(e.value) == expected
    with pytest.raises(ValueError, match="unknown strategy"):
        sb.extract(path, "a" + "9" * 400 + "N")


def test_graph_files_round_trip(bundled, tmp_path):
    graph = sb.extract(bundled / "fig3b.json")
    out = tmp_path / "g.json"
    graph.save(out)
    back = sb.Graph.from_file(out)
    assert back == graph and back.details is None and back.static_ids == []
    assert sb.Graph.from_dict(graph.to_dict()) == graph
    assert sb.Graph.from_json(graph.to_json()) == graph
    clone = pickle.loads(pickle.dumps(graph))
    assert clone == graph and clone.details == graph.details and clone.static_ids == ["table"]
    dot = graph.to_dot("fig3b")
    assert dot.startswith("digraph") and "red" in dot
    bad = graph.to_dict()
    bad["edges"][0]["to"] = "nobody"
    with pytest.raises(sb.InputError, match=r'<dict>: field "edges\[0\].to": unknown node'):
        sb.Graph.from_dict(bad)


def test_closure_reduction_and_filter(bundled):
    graph = sb.extract(bundled / "fig3b.json")
    closure = graph.closure()
    assert closure.has_edge("table", "B") and all(e["kind"] == "certain" for e in closure.edges)
    assert not graph.transitive_reduction().has_edge("table", "A")
    certain = graph.filtered(["certain"])
    assert not certain.has_edge("B", "A") and certain.has_edge("A", "B")
    with pytest.raises(ValueError):
        graph.filtered(["maybe"])


def test_check_action_on_the_vl_scene(bundled):
    # Paper §V-B: the heavy box B holds the overhanging board A down; lift B off A.
    scene = sb.Scene.from_file(bundled / "vl_counterweight.json")
    graph = sb.extract(scene)
    assert graph.edge_kind("A", "B") == "certain" and graph.edge_kind("B", "A") == "uncertain"
    check = sb.check_action(graph, "lift", "B", "A")
    assert check["verdict"] == "unsafe"
    assert check["objects_to_secure"] == ["A"]
    assert check["uncertain_edges"] == [{"from": "B", "to": "A", "kind": "uncertain"}]
    assert check["violating_edges"] == [] and check["other_supported"] == []
    assert any("secure A" in r for r in check["reasons"])
    # Without UD the same lift looks safe for one hand (the paper's point about UD).
    assert sb.check_action(sb.extract(scene, "a10N"), "lift", "B", "A")["verdict"] == "allowed"
    # Lifting A off C: allowed, and B (certainly on A) moves with it.
    under = sb.check_action(graph, "lift", "A", "C")
    assert under["verdict"] == "allowed" and under["other_supported"] == ["B"]
    # Static objects (the table) are never moved: refused.
    assert sb.check_action(graph, "lift", "table", "C")["verdict"] == "refused"
    after = sb.apply_effects(graph, "lift", "B", "A", hand="right_hand")
    assert after.has_edge("right_hand", "B") and not after.has_edge("A", "B")
    assert after.nodes == graph.nodes + ["right_hand"]


def test_check_action_errors(bundled):
    graph = sb.extract(bundled / "fig3b.json")
    with pytest.raises(ValueError, match='check_action: target: no node "Z" in the graph'):
        sb.check_action(graph, "lift", "Z", "A")
    with pytest.raises(ValueError, match="unknown action type 'fly'"):
        sb.check_action(graph, "fly", "B", "A")
    with pytest.raises(ValueError, match="target and from are both"):
        sb.check_action(graph, "push", "B", "B")
    with pytest.raises(TypeError):
        sb.check_action(graph.to_dict(), "lift", "B", "A")
    with pytest.raises(TypeError):
        sb.check_action(graph, "lift", 3, "A")
    with pytest.raises(TypeError):
        sb.check_action(graph, "lift", "B", "A", static_ids="table")
    # The static list can be overridden.
    assert sb.check_action(graph, "lift", "B", "A")["verdict"] == "unsafe"
    refused = sb.check_action(graph, "lift", "B", "A", static_ids=["B"])
    assert refused["verdict"] == "refused" and "B is static" in refused["reasons"][0]


def test_score_and_micro_average(bundled):
    scene = sb.Scene.from_file(bundled / "fig3b.json")
    hyp = sb.extract(scene, "a10N+UD")
    ref = sb.extract(scene, "a10N")
    s = sb.score(hyp, ref)
    assert s["true_positives"] == ref.num_edges == 3 and s["hypothesis_edges"] == 4
    assert s["precision"] == 0.75 and s["recall"] == 1.0
    assert abs(s["f1"] - 2 * 0.75 / 1.75) < 1e-15
    m = sb.micro_score([s, sb.score(ref, ref)])
    assert m["true_positives"] == 6 and m["hypothesis_edges"] == 7 and m["precision"] == 6 / 7
    assert sb.micro_score([])["precision"] == 1.0
    with pytest.raises(ValueError):
        sb.micro_score([{"true_positives": 5, "hypothesis_edges": 1, "ground_truth_edges": 1}])
