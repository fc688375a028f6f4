"""supportbench: physically plausible support relations between objects in piles.

After Kartmann et al., "Extraction of Physically Plausible Support Relations to Predict and
Validate Manipulation Action Effects" (RA-L 2018). The C++ library does the work; this package
gives it to Python:

    import supportbench as sb
    scene = sb.Scene.from_file("scenes/bundled/fig3b.json")
    graph = sb.extract(scene, strategy="a10N+UD")        # graph.nodes, graph.edges, graph.details
    truth = sb.groundtruth(scene)                        # Bullet, ground truth by removal
    sb.score(graph, truth)                               # precision / recall / F1 (eq. 6)
    sb.check_action(graph, "lift", "B", "A")             # allowed / refused / unsafe

    heaps = sb.generate("heaps", count=5, seed=1, views=1)  # the command line's code, in-process
    heaps[0].views()[0].depth_mm                         # numpy arrays; scene.positions too
    sb.table("heaps", robot="off").frame()               # a tidy pandas DataFrame
    graph.to_networkx()                                  # networkx.DiGraph, edge kind attributes

Scenes and graphs are in SI units and in the file formats of the command line
(scenes/FORMAT.md). Bad input raises ValueError (supportbench.InputError) with the message the
command line prints, wrong argument types raise TypeError, a missing file FileNotFoundError.
"""

from __future__ import annotations

import numbers
import os
from typing import Iterable, Optional, Sequence, Union

from . import _core
from ._core import Graph, InputError, Scene, apply_effects as _apply_effects, read_cloud, strategy_name
from ._core import check_action as _check_action, score as _score
from .sets import SceneRecord, SceneSet, View, load_set, read_png_rgb8, read_table, read_views
from . import frames as _frames
from .pipeline import (
    CommandOutput,
    Table,
    generate,
    manipulate,
    perceive,
    render,
    replay,
    report,
    run_cli,
    settle,
    table,
)

__all__ = [
    "CommandOutput",
    "Graph",
    "InputError",
    "Scene",
    "SceneRecord",
    "SceneSet",
    "View",
    "apply_effects",
    "Table",
    "as_scene",
    "check_action",
    "extract",
    "generate",
    "groundtruth",
    "load_set",
    "manipulate",
    "micro_score",
    "perceive",
    "read_cloud",
    "read_png_rgb8",
    "read_table",
    "read_views",
    "render",
    "replay",
    "report",
    "run_cli",
    "score",
    "settle",
    "strategy_name",
    "table",
]

# numpy views of a scene and networkx conversions of a graph, as methods of the bound types
# (supportbench/frames.py; numpy and networkx load on first use).
def _positions(self: Scene):
    """p_WO: (N, 3) float64 object positions in the world, metres, scene order (a copy)."""
    return _frames.scene_arrays(self)["p_WO"]


def _quaternions(self: Scene):
    """q_WO: (N, 4) float64 unit quaternions (w, x, y, z), scene order (a copy)."""
    return _frames.scene_arrays(self)["q_WO_wxyz"]


def _sizes(self: Scene):
    """(N, 3) float64 extents along each object's axes in metres: a box's size, a cylinder's
    (2r, 2r, h), a sphere's (2r, 2r, 2r) (a copy)."""
    return _frames.scene_arrays(self)["extent_m"]


Scene.positions = property(_positions)
Scene.quaternions_wxyz = property(_quaternions)
Scene.sizes = property(_sizes)
Scene.arrays = _frames.scene_arrays
Scene.with_poses = _frames.scene_with_poses
Graph.to_networkx = _frames.graph_to_networkx
Graph.from_networkx = staticmethod(_frames.graph_from_networkx)

SceneLike = Union[Scene, dict, str, "os.PathLike[str]"]


def as_scene(scene: SceneLike) -> Scene:
    """A Scene from a Scene, a dict (Scene.from_dict) or a file path (Scene.from_file).

    JSON text goes through Scene.from_json explicitly: a str here is always a path.
    """
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, dict):
        return Scene.from_dict(scene)
    if isinstance(scene, (str, os.PathLike)):
        return Scene.from_file(scene)
    raise TypeError(
        f"scene must be a supportbench.Scene, a dict or a file path, got {type(scene).__name__}"
    )


def _real(value, name: str) -> float:
    """A real number argument (not a bool); TypeError naming the argument otherwise."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    try:
        return float(value)
    except OverflowError:
        raise ValueError(f"{name} must be finite, got an integer of {value.bit_length()} bits") from None


def _int(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    return int(value)


def _text(value, name: str) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a str, got {type(value).__name__}")
    return value


def _graph(value, name: str) -> Graph:
    if not isinstance(value, Graph):
        raise TypeError(f"{name} must be a supportbench.Graph, got {type(value).__name__}")
    return value


def extract(
    scene: SceneLike,
    strategy: str = "a10N+UD",
    contact_margin: float = 0.01,
    rs_min: float = 0.7,
) -> Graph:
    """The support graph of a scene (paper §III), as `supportbench extract` computes it.

    strategy: a<degrees><N|S>[+UD] (a0 a10N a10S a0+UD a10N+UD a10S+UD, case-insensitive) or
    any other name the C++ strategy parser knows. contact_margin is delta_c in metres, rs_min
    the UD threshold r_s,min. graph.details holds the contacts (normals, distances, plane
    angles) and the UD support ratios. The GIL is released while the extractor runs.
    """
    return _core.extract(
        as_scene(scene),
        _text(strategy, "strategy"),
        _real(contact_margin, "contact_margin"),
        _real(rs_min, "rs_min"),
    )


def groundtruth(
    scene: SceneLike,
    mode: str = "direct",
    t_gt: float = 2.0,
    move_mm: float = 10.0,
    move_deg: float = 5.0,
    threads: int = 0,
) -> Graph:
    """Ground truth by removal in Bullet, as `supportbench groundtruth` computes it.

    mode: direct (touching with force), reduced (the paper's transitive reduction) or closure
    (R: X supports Y iff removing X moves Y). t_gt is the simulated time per run (s); an object
    moved if it moved more than move_mm or turned more than move_deg. threads = 0 uses all
    cores; the result does not depend on it. The GIL is released while Bullet runs. A scene
    that is not at rest raises InputError naming the objects that moved.
    """
    from . import _sim  # Bullet loads on first use, not on import

    return _sim.groundtruth(
        as_scene(scene),
        _text(mode, "mode"),
        _real(t_gt, "t_gt"),
        _real(move_mm, "move_mm"),
        _real(move_deg, "move_deg"),
        _int(threads, "threads"),
    )


def _ids(values, name: str) -> list:
    if isinstance(values, str) or not isinstance(values, Iterable):
        raise TypeError(f"{name} must be a list of ids, got {type(values).__name__}")
    return [_text(v, name + " entry") for v in values]


def check_action(
    graph: Graph,
    action: str,
    target: str,
    from_: str,
    static_ids: Optional[Sequence[str]] = None,
) -> dict:
    """Checks push(target, from_) or lift(target, from_) on a support graph (paper §IV-A).

    Returns {"verdict": "allowed" | "refused" | "unsafe", "reasons": [...],
    "violating_edges", "uncertain_edges": [{"from", "to", "kind"}], "objects_to_secure",
    "other_supported": [ids]}. Static objects are those of the graph's scene (graph.static_ids)
    unless static_ids is given.
    """
    return _check_action(
        _graph(graph, "graph"),
        _text(action, "action"),
        _text(target, "target"),
        _text(from_, "from_"),
        None if static_ids is None else _ids(static_ids, "static_ids"),
    )


def apply_effects(graph: Graph, action: str, target: str, from_: str, hand: str = "hand") -> Graph:
    """The graph after the STRIPS effects of the action (lift: the hand now supports target)."""
    return _apply_effects(
        _graph(graph, "graph"),
        _text(action, "action"),
        _text(target, "target"),
        _text(from_, "from_"),
        _text(hand, "hand"),
    )


def score(hypothesis: Graph, truth: Graph) -> dict:
    """Eq. 6 by node name: {"precision", "recall", "f1", "true_positives",
    "hypothesis_edges", "ground_truth_edges"}; an empty denominator scores 1."""
    return _score(_graph(hypothesis, "hypothesis"), _graph(truth, "truth"))


def micro_score(scores: Iterable[dict]) -> dict:
    """Micro average of score() results: eq. 6 on the edge counts summed over scenes, as the
    `table` command's Micro columns."""
    tp = hyp = gt = 0
    for s in scores:
        tp += s["true_positives"]
        hyp += s["hypothesis_edges"]
        gt += s["ground_truth_edges"]
    return _core._score_counts(tp, hyp, gt)
