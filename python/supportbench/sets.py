"""Generated scene sets on disk, their rendered views, and the table JSON.

A set folder is what `supportbench generate --out DIR` writes:

    DIR/manifest.json
    DIR/scenes/NNNNNN/scene.json              true shapes
    DIR/scenes/NNNNNN/groundtruth.json        direct ground truth; _reduced, _closure beside it
    DIR/scenes/NNNNNN/perceived_scene.json    after `supportbench perceive DIR`
    DIR/scenes/NNNNNN/depth/, label/, scene_camera.json, cloud.pcd   with --views K

A scene folder (with scene.json) is a set of one. Every file is read by the C++ readers the
command line uses, so errors carry the same messages.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import os
import stat
from typing import TYPE_CHECKING, Any, Dict, Iterator, List, Optional, Sequence, Union

from . import _core
from ._core import Graph, InputError, Scene

if TYPE_CHECKING:  # numpy loads with the first read_views(), not with `import supportbench`
    import numpy as np

PathLike = Union[str, "os.PathLike[str]"]

SCENE_FILE = "scene.json"
PERCEIVED_SCENE_FILE = "perceived_scene.json"
PERCEPTION_REPORT_FILE = "perception_report.json"
ROBOT_RUNS_FILE = "robot_runs.json"
GROUND_TRUTH_FILES = {
    "direct": "groundtruth.json",
    "reduced": "groundtruth_reduced.json",
    "closure": "groundtruth_closure.json",
}


def _path(value, name: str) -> str:
    if not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"{name} must be a str or os.PathLike, got {type(value).__name__}")
    path = os.fspath(value)
    if not isinstance(path, str):
        raise TypeError(f"{name} must be a text path, got {type(path).__name__}")
    return path


# As the C++ readers (scenes/scene_io.h kMaxInputFileBytes): larger inputs are refused unread.
_MAX_INPUT_BYTES = 256 << 20
_SPECIAL_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"),
                  (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                  (stat.S_ISSOCK, "a socket"))


def _read_json(path: str) -> dict:
    """A JSON object file; InputError naming the file if it is not one. Only a regular file of
    at most _MAX_INPUT_BYTES is read (checked before opening: a FIFO would block)."""
    try:
        mode = os.stat(path).st_mode
        for test, kind in _SPECIAL_KINDS:
            if test(mode):
                raise InputError(f"cannot read {path}: is {kind}, and only regular files are read")
        with open(path, "rb") as f:
            raw = f.read(_MAX_INPUT_BYTES + 1)
        if len(raw) > _MAX_INPUT_BYTES:
            raise InputError(f"cannot read {path}: larger than the {_MAX_INPUT_BYTES} bytes "
                             "an input file may have")
        nul = raw.find(b"\0")
        if nul >= 0:
            raise InputError(f"{path}: contains a NUL byte at byte {nul}")
        data = json.loads(raw)
    except FileNotFoundError:
        raise FileNotFoundError(f"cannot open {path}: No such file or directory") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"{path}: not valid JSON: {e}") from None
    if not isinstance(data, dict):
        raise InputError(f"{path}: the document must be a JSON object, got {type(data).__name__}")
    return data


@dataclasses.dataclass(frozen=True)
class View:
    """One rendered view (BOP conventions, OpenCV camera frame: +x right, +y down, +z forward).

    depth_mm: (height, width) uint16, millimetres times depth_scale, 0 = no reading.
    label: (height, width) uint16, object index + 1 in scene order, 0 = background (or None).
    K: 3x3 camera matrix. R_w2c, t_w2c_mm: p_C[mm] = R_w2c @ p_W[mm] + t_w2c_mm.
    X_WC: 4x4 pose of the camera in the world, metres.
    rgb: (height, width, 3) uint8 colour image (rgb/NNNNNN.png), None if not rendered.
    label_ids: label value -> object id (label k is the k-th object of the scene, from 1),
    empty when the scene is not known.
    """

    depth_mm: np.ndarray
    label: Optional[np.ndarray]
    K: np.ndarray
    R_w2c: np.ndarray
    t_w2c_mm: np.ndarray
    X_WC: np.ndarray
    depth_scale: float
    width: int
    height: int
    rgb: Optional[np.ndarray] = None
    label_ids: Dict[int, str] = dataclasses.field(default_factory=dict)

    @property
    def depth_m(self) -> np.ndarray:
        """Depth along the optical axis in metres (float32), NaN where there is no reading."""
        import numpy as np

        depth = self.depth_mm.astype(np.float32) * np.float32(self.depth_scale / 1000.0)
        depth[self.depth_mm == 0] = np.nan
        return depth


def read_png_rgb8(path: PathLike) -> np.ndarray:
    """An 8-bit RGB PNG (what the renderer writes to rgb/) as a (height, width, 3) uint8
    array (libpng). InputError naming the file if it is not a PNG; FileNotFoundError if absent."""
    return _core._read_rgb(_path(path, "path"))


def read_views(scene_dir: PathLike, labels: bool = True,
               label_ids: Optional[Sequence[str]] = None) -> List[View]:
    """Every view of a rendered scene folder: scene_camera.json, depth/, label/ and (when
    rendered) rgb/ PNGs. label_ids: the scene's object ids in scene order (label k is the
    k-th); by default those of the folder's scene.json, if it has one."""
    if not isinstance(labels, bool):
        raise TypeError(f"labels must be a bool, got {type(labels).__name__}")
    scene_dir = _path(scene_dir, "scene_dir")
    views = _core._read_views(scene_dir, labels)
    if label_ids is None and os.path.isfile(os.path.join(scene_dir, SCENE_FILE)):
        label_ids = Scene.from_file(os.path.join(scene_dir, SCENE_FILE)).ids
    ids = {k + 1: i for k, i in enumerate(label_ids or [])}
    out = []
    for k, v in enumerate(views):
        rgb_path = os.path.join(scene_dir, "rgb", f"{k:06d}.png")
        rgb = read_png_rgb8(rgb_path) if os.path.isfile(rgb_path) else None
        out.append(View(**v, rgb=rgb, label_ids=dict(ids)))
    return out


class SceneRecord:
    """One scene folder of a set; files are read on first access and kept."""

    def __init__(self, scene_dir: str):
        self.dir = scene_dir
        self._ground_truth: Dict[str, Graph] = {}

    def __repr__(self) -> str:
        return f"<supportbench.SceneRecord {self.dir}>"

    @property
    def name(self) -> str:
        """The folder name, e.g. 000042."""
        return os.path.basename(os.path.normpath(self.dir))

    @functools.cached_property
    def scene(self) -> Scene:
        """The true shapes (scene.json)."""
        return Scene.from_file(os.path.join(self.dir, SCENE_FILE))

    @property
    def seed(self) -> Optional[int]:
        return self.scene.seed

    @property
    def has_perceived(self) -> bool:
        return os.path.exists(os.path.join(self.dir, PERCEIVED_SCENE_FILE))

    @functools.cached_property
    def perceived(self) -> Optional[Scene]:
        """The perceived shapes (perceived_scene.json), None if the scene was not perceived.
        Matched objects carry their true id, the others unmatched_K."""
        if not self.has_perceived:
            return None
        return Scene.from_file(os.path.join(self.dir, PERCEIVED_SCENE_FILE))

    @functools.cached_property
    def perception_report(self) -> Optional[dict]:
        path = os.path.join(self.dir, PERCEPTION_REPORT_FILE)
        return _read_json(path) if os.path.exists(path) else None

    def groundtruth(self, mode: str = "direct") -> Graph:
        """The ground-truth graph the generator wrote: direct, reduced or closure (R)."""
        if not isinstance(mode, str):
            raise TypeError(f"mode must be a str, got {type(mode).__name__}")
        if mode not in GROUND_TRUTH_FILES:
            raise ValueError(
                f"unknown ground truth mode '{mode}' (expected direct, reduced or closure)"
            )
        if mode not in self._ground_truth:
            path = os.path.join(self.dir, GROUND_TRUTH_FILES[mode])
            graph = Graph.from_file(path)
            if graph.kind != "ground_truth":
                raise InputError(
                    f"{path}: field 'kind' is '{graph.kind}', expected 'ground_truth'"
                )
            if graph.gt_mode != mode:
                raise InputError(f"{path}: field 'gt_mode' is '{graph.gt_mode}', expected '{mode}'")
            self._ground_truth[mode] = graph
        return self._ground_truth[mode]

    def extract(self, strategy: str = "a10N+UD", input: str = "oracle", **options) -> Graph:
        """extract() on the true ("oracle") or the perceived shapes."""
        from . import extract

        if input == "oracle":
            return extract(self.scene, strategy, **options)
        if input == "perceived":
            if self.perceived is None:
                raise FileNotFoundError(
                    f"cannot open {os.path.join(self.dir, PERCEIVED_SCENE_FILE)}: No such file or "
                    "directory (run `supportbench perceive` on the set first)"
                )
            return extract(self.perceived, strategy, **options)
        raise ValueError(f"input must be 'oracle' or 'perceived', got {input!r}")

    def views(self, labels: bool = True) -> List[View]:
        """The rendered views (generate --views K): depth, labels and colour with their cameras
        and the label -> object id map."""
        return read_views(self.dir, labels, self.scene.ids)

    @functools.cached_property
    def robot_runs(self) -> Optional[dict]:
        """robot_runs.json (the robot executions `table` ran on this scene, per strategy and
        task; docs/table.md), None if the robot never ran here."""
        path = os.path.join(self.dir, ROBOT_RUNS_FILE)
        return _read_json(path) if os.path.exists(path) else None

    def cloud(self):
        """cloud.pcd: (points (N, 3) float32 in metres, world frame; labels (N,) uint32)."""
        return _core.read_cloud(os.path.join(self.dir, "cloud.pcd"))


def _set_scene_dirs(path: str) -> List[str]:
    """The scene folders of one command-line folder, as the table command resolves them."""
    if not os.path.isdir(path):
        if not os.path.exists(path):
            raise FileNotFoundError(f"cannot open {path}: No such file or directory")
        raise InputError(
            f"{path}: not a folder (expected a set folder with scenes/ or a scene folder with "
            "scene.json)"
        )
    if os.path.exists(os.path.join(path, SCENE_FILE)):
        return [path]
    scenes = os.path.join(path, "scenes")
    if not os.path.isdir(scenes):
        raise InputError(
            f"{path}: neither a scene folder (no {SCENE_FILE}) nor a set folder (no scenes/)"
        )
    dirs = sorted(
        os.path.join(scenes, d)
        for d in os.listdir(scenes)
        if os.path.isfile(os.path.join(scenes, d, SCENE_FILE))
    )
    if not dirs:
        raise InputError(f"{path}/scenes: holds no complete scene (no scenes/*/scene.json)")
    return dirs


class SceneSet(Sequence[SceneRecord]):
    """The complete scenes (scene.json present) of one or more set or scene folders, in folder
    order (shards of one set interleave back into seed order)."""

    def __init__(self, paths: Sequence[str]):
        self.paths = list(paths)
        dirs = [d for p in self.paths for d in _set_scene_dirs(p)]
        dirs.sort(key=lambda d: (os.path.basename(os.path.normpath(d)), d))
        self._records = [SceneRecord(d) for d in dirs]

    def __len__(self) -> int:
        return len(self._records)

    def __getitem__(self, index):
        return self._records[index]

    def __iter__(self) -> Iterator[SceneRecord]:
        return iter(self._records)

    def __repr__(self) -> str:
        return f"<supportbench.SceneSet of {len(self)} scenes from {', '.join(self.paths)}>"

    @functools.cached_property
    def manifests(self) -> List[dict]:
        """manifest.json of each set folder that has one (resolved arguments, seeds, versions)."""
        out = []
        for p in self.paths:
            path = os.path.join(p, "manifest.json")
            if os.path.exists(path):
                out.append(_read_json(path))
        return out


def load_set(*paths: PathLike) -> SceneSet:
    """The scenes of generated sets (`supportbench generate --out DIR`), shards or single scene
    folders, as `supportbench table DIR...` reads them."""
    if not paths:
        raise TypeError("load_set needs at least one folder")
    return SceneSet([_path(p, "path") for p in paths])


def read_table(path: PathLike) -> dict:
    """The table JSON (`supportbench table --json FILE`): {"format": "supportbench.table",
    "version": 1, "gt", "strategy_order", "oracle": {"strategies": {NAME: {mean_precision,
    mean_recall, micro_precision, micro_recall, micro_f1, closure_precision, ...}}, "scenes":
    [...]}, "perceived": {...}} (docs/table.md)."""
    path = _path(path, "path")
    doc = _read_json(path)
    if doc.get("format") != "supportbench.table":
        raise InputError(
            f'{path}: field "format": must be "supportbench.table", got '
            f"{json.dumps(doc.get('format'))}"
        )
    if doc.get("version") != 1:
        raise InputError(
            f'{path}: field "version": unsupported version (this reader knows 1), got '
            f"{json.dumps(doc.get('version'))}"
        )
    for key in ("gt", "strategy_order"):
        if key not in doc:
            raise InputError(f'{path}: field "{key}": missing')
    return doc
