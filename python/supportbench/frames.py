"""The data as researchers hold it: scene poses as numpy arrays, graphs as networkx graphs,
the comparison table as tidy pandas DataFrames.

numpy is required; pandas and networkx are optional and imported on first use, with an
ImportError naming the Debian package when missing (python3-pandas, python3-networkx).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Dict, Iterable, List, Optional, Tuple

from ._core import Graph, InputError, Scene

if TYPE_CHECKING:
    import networkx
    import numpy as np
    import pandas


def _optional(module: str, debian: str, pip: str):
    """Imports an optional dependency; ImportError saying how to install it otherwise."""
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise ImportError(
            f"this supportbench function needs {module}: on Debian `apt-get install {debian}` "
            f"(or `pip install {pip}`)"
        ) from e


def _pandas():
    return _optional("pandas", "python3-pandas", "pandas")


def _networkx():
    return _optional("networkx", "python3-networkx", "networkx")


# --- Scene poses -------------------------------------------------------------------------

def _shape_extent_m(shape: Dict[str, Any]) -> Tuple[float, float, float]:
    """The extent of a shape along its own axes in metres: a box's size, a cylinder's
    (2r, 2r, h) (axis z), a sphere's (2r, 2r, 2r)."""
    kind = shape["type"]
    if kind == "box":
        return tuple(shape["size"])  # type: ignore[return-value]
    if kind == "cylinder":
        return (2 * shape["radius"], 2 * shape["radius"], shape["height"])
    if kind == "sphere":
        return (2 * shape["radius"],) * 3  # type: ignore[return-value]
    raise InputError(f"unknown shape type {kind!r}")


def scene_arrays(scene: Scene) -> Dict[str, Any]:
    """The scene's objects as arrays, in scene order: ids (list), p_WO (N, 3) positions in
    metres, q_WO_wxyz (N, 4) unit quaternions (w, x, y, z), extent_m (N, 3) sizes along the
    object's axes, shape (list of 'box' | 'cylinder' | 'sphere'), mass_kg (N,), static (N,)."""
    import numpy as np

    objects = scene.objects
    return {
        "ids": [o["id"] for o in objects],
        "p_WO": np.array([o["position"] for o in objects], dtype=np.float64).reshape(-1, 3),
        "q_WO_wxyz": np.array([o["orientation_wxyz"] for o in objects],
                              dtype=np.float64).reshape(-1, 4),
        "extent_m": np.array([_shape_extent_m(o["shape"]) for o in objects],
                             dtype=np.float64).reshape(-1, 3),
        "shape": [o["shape"]["type"] for o in objects],
        "mass_kg": np.array([o.get("mass", np.nan) for o in objects], dtype=np.float64),
        "static": np.array([bool(o.get("static", False)) for o in objects], dtype=bool),
    }


def scene_with_poses(scene: Scene, p_WO: Any = None, q_WO_wxyz: Any = None) -> Scene:
    """A copy of the scene with new positions (N, 3) and/or orientations (N, 4 wxyz), in
    scene order; validated as the command line validates a scene file (a non-unit quaternion
    is InputError naming the object and field)."""
    import numpy as np

    data = scene.to_dict()
    n = len(data["objects"])
    for name, values, width, key in (("p_WO", p_WO, 3, "position"),
                                     ("q_WO_wxyz", q_WO_wxyz, 4, "orientation_wxyz")):
        if values is None:
            continue
        a = np.asarray(values, dtype=np.float64)
        if a.shape != (n, width):
            raise ValueError(f"{name}: expected shape ({n}, {width}), got {a.shape}")
        for o, row in zip(data["objects"], a):
            o[key] = row.tolist()
    return Scene.from_dict(data)


# --- Graphs ------------------------------------------------------------------------------

def graph_to_networkx(graph: Graph) -> "networkx.DiGraph":
    """The graph as a networkx.DiGraph: nodes in graph order with `static` (bool), an edge
    u -> v when u supports v with `kind` ('certain', 'unknown', 'uncertain'); the graph's
    kind, strategy and gt_mode in G.graph."""
    nx = _networkx()
    g = nx.DiGraph(kind=graph.kind, strategy=graph.strategy, gt_mode=graph.gt_mode)
    static = set(graph.static_ids)
    for node in graph.nodes:
        g.add_node(node, static=node in static)
    for e in graph.edges:
        g.add_edge(e["from"], e["to"], kind=e["kind"])
    return g


def graph_from_networkx(g: "networkx.DiGraph", kind: Optional[str] = None,
                        strategy: Optional[str] = None,
                        gt_mode: Optional[str] = None) -> Graph:
    """A supportbench.Graph from a networkx DiGraph (u -> v: u supports v). An edge's kind is
    its `kind` attribute (default 'certain'); kind, strategy and gt_mode default to G.graph's
    (as graph_to_networkx writes them), else a 'hypothesis' of strategy 'networkx'."""
    nx = _networkx()
    if not isinstance(g, nx.DiGraph) or g.is_multigraph():
        raise TypeError(f"expected a networkx.DiGraph, got {type(g).__name__}")
    kind = kind or g.graph.get("kind") or "hypothesis"
    doc: Dict[str, Any] = {
        "format": "supportbench.graph",
        "version": 1,
        "kind": kind,
        "nodes": [str(n) for n in g.nodes],
        "edges": [{"from": str(u), "to": str(v), "kind": d.get("kind", "certain")}
                  for u, v, d in g.edges(data=True)],
    }
    if kind == "hypothesis":
        doc["strategy"] = strategy or g.graph.get("strategy") or "networkx"
    else:
        doc["gt_mode"] = gt_mode or g.graph.get("gt_mode") or "direct"
    return Graph.from_dict(doc)


# --- The comparison table ----------------------------------------------------------------

INPUTS = ("oracle", "perceived")


def _flat(prefix: str, values: Dict[str, Any], out: Dict[str, Any]) -> None:
    """Nested dicts as columns 'prefix_key_subkey'."""
    for key, value in values.items():
        name = f"{prefix}_{key}" if prefix else key
        if isinstance(value, dict):
            _flat(name, value, out)
        else:
            out[name] = value


def _inputs(doc: Dict[str, Any]) -> List[str]:
    return [i for i in INPUTS if i in doc]


def _categories(frame, doc: Dict[str, Any]):
    pd = _pandas()
    frame["input"] = pd.Categorical(frame["input"], categories=list(INPUTS))
    frame["strategy"] = pd.Categorical(frame["strategy"], categories=doc["strategy_order"],
                                       ordered=True)
    return frame


def table_frame(doc: Dict[str, Any]) -> "pandas.DataFrame":
    """One row per input x gt mode x strategy (strategies in strategy_order, an ordered
    categorical), one column per measure: mean_precision, mean_recall, micro_*, closure_*,
    failed_scenes and the edge counts (micro_counts_true_positives, ...). Robot scores are in
    robot_frame()."""
    pd = _pandas()
    rows = []
    for name in _inputs(doc):
        strategies = doc[name]["strategies"]
        for strategy in doc["strategy_order"]:
            row: Dict[str, Any] = {"input": name, "gt": doc["gt"], "strategy": strategy}
            summary = {k: v for k, v in strategies[strategy].items() if k != "robot"}
            _flat("", summary, row)
            rows.append(row)
    return _categories(pd.DataFrame(rows), doc)


def robot_frame(doc: Dict[str, Any]) -> "pandas.DataFrame":
    """The robot table: one row per input x gt mode x strategy, then the bound rows, with the
    bound's name in `bound` (strategy empty) and `is_bound` True; one column per count
    (tasks, executed, ..., outcome_<name>). Empty when the robot did not run."""
    pd = _pandas()
    rows = []
    for name in _inputs(doc):
        table = doc[name]
        for strategy in doc["strategy_order"]:
            robot = table["strategies"][strategy].get("robot")
            if robot is None:
                continue
            row: Dict[str, Any] = {"input": name, "gt": doc["gt"], "strategy": strategy,
                                   "bound": None, "is_bound": False}
            _flat("", _outcomes(robot), row)
            rows.append(row)
        for bound, robot in table.get("robot_bounds", {}).items():
            row = {"input": name, "gt": doc["gt"], "strategy": None, "bound": bound,
                   "is_bound": True}
            _flat("", _outcomes(robot), row)
            rows.append(row)
    frame = pd.DataFrame(rows, columns=None if rows else
                         ["input", "gt", "strategy", "bound", "is_bound"])
    return _categories(frame, doc)


def _outcomes(robot: Dict[str, Any]) -> Dict[str, Any]:
    out = {k: v for k, v in robot.items() if k != "outcomes"}
    out.update({f"outcome_{k}": v for k, v in robot.get("outcomes", {}).items()})
    return out


def scene_frame(doc: Dict[str, Any]) -> "pandas.DataFrame":
    """Per scene: one row per input x scene x strategy with precision, recall, f1 and edge
    counts (edges_*, closure_*, no_table_*), the scene's seed, family and object counts."""
    pd = _pandas()
    rows = []
    for name in _inputs(doc):
        for scene in doc[name]["scenes"]:
            base: Dict[str, Any] = {"input": name, "gt": doc["gt"]}
            base.update({k: v for k, v in scene.items()
                         if not isinstance(v, (dict, list))})
            for strategy in doc["strategy_order"]:
                score = scene["strategies"].get(strategy)
                if score is None:
                    continue
                row = dict(base, strategy=strategy)
                _flat("", {k: v for k, v in score.items() if k != "robot"}, row)
                rows.append(row)
    return _categories(pd.DataFrame(rows), doc)


def records(values: Iterable[Dict[str, Any]]) -> "pandas.DataFrame":
    """Any list of flat or nested dicts (score() results, manipulation reports) as a
    DataFrame with nested keys flattened to 'a_b' columns."""
    pd = _pandas()
    rows = []
    for v in values:
        row: Dict[str, Any] = {}
        _flat("", v, row)
        rows.append(row)
    return pd.DataFrame(rows)
