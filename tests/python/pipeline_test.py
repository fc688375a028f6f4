"""The pipeline from Python (python/supportbench/pipeline.py, python/cli_module.cc): each
subcommand run in-process gives the files and output the command line gives, byte for byte,
on the bundled scenes and a small generated set; bad input raises the command line's message
as InputError, ValueError or FileNotFoundError, never SystemExit."""

import filecmp
import json
import os
import shutil

import pytest

import supportbench as sb
from supportbench import pipeline

from conftest import BUNDLED, cli_error, run_cli

FIG3B = BUNDLED / "fig3b.json"


def files_of(root):
    """Relative path -> bytes of every file under root."""
    out = {}
    for folder, _, names in os.walk(root):
        for name in names:
            path = os.path.join(folder, name)
            with open(path, "rb") as f:
                out[os.path.relpath(path, root)] = f.read()
    return out


TIMED_KEYS = ("wall_s", "seconds", "stage_seconds", "stage_cpu_seconds")


def untimed(value):
    """A report without its clock readings (wall_s, seconds, stage_seconds,
    stage_cpu_seconds): what differs between two runs of the same command."""
    if isinstance(value, dict):
        return {k: untimed(v) for k, v in value.items() if k not in TIMED_KEYS}
    if isinstance(value, list):
        return [untimed(v) for v in value]
    return value


def test_settle_writes_the_command_lines_file(tmp_path):
    run_cli("settle", BUNDLED / "fig3a.json", "--out", tmp_path / "cli.json")
    settled = sb.settle(BUNDLED / "fig3a.json", out=tmp_path / "py.json")
    assert (tmp_path / "py.json").read_bytes() == (tmp_path / "cli.json").read_bytes()
    assert settled == sb.Scene.from_file(tmp_path / "cli.json")
    # A Scene object from anywhere (saved to a scratch file first) settles the same.
    assert sb.settle(sb.Scene.from_dict(sb.Scene.from_file(BUNDLED / "fig3a.json").to_dict())) == settled


def test_groundtruth_with_the_ensemble(tmp_path):
    _, out, _ = run_cli("groundtruth", FIG3B, "--gt", "reduced")
    graph = pipeline.groundtruth(FIG3B, gt="reduced")
    assert graph.to_json() == sb.Graph.from_json(out).to_json()
    _, out, _ = run_cli("groundtruth", FIG3B, "--no-gt-ensemble")
    assert pipeline.groundtruth(FIG3B, no_gt_ensemble=True).to_json() == out
    assert sb.groundtruth(FIG3B).to_json() == out


def test_render_writes_the_command_lines_images(tmp_path):
    _, out, _ = run_cli("render", FIG3B, "--views", 2, "--out", tmp_path / "cli")
    views = sb.render(FIG3B, tmp_path / "py", views=2)
    assert files_of(tmp_path / "py") == files_of(tmp_path / "cli")
    assert len(views) == 2
    v = views[0]
    assert v.rgb.shape == (v.height, v.width, 3) and v.rgb.dtype.name == "uint8"
    assert v.depth_mm.shape == (v.height, v.width) and v.depth_mm.dtype.name == "uint16"
    # label k is the k-th object of the scene: every label seen names an object.
    ids = sb.Scene.from_file(FIG3B).ids
    assert v.label_ids == {k + 1: i for k, i in enumerate(ids)}
    assert set(int(x) for x in set(v.label.ravel().tolist()) - {0}) <= set(v.label_ids)
    assert v.rgb.reshape(-1, 3).max() > 0


@pytest.fixture(scope="module")
def two_sets(tmp_path_factory):
    """The same small rendered set, generated and perceived by the command line and by Python."""
    root = tmp_path_factory.mktemp("sets")
    args = dict(count=2, seed=7, objects="3:4", views=1)
    run_cli("generate", "--count", 2, "--seed", 7, "--objects", "3:4", "--views", 1,
            "--out", root / "cli")
    ticks = []
    heaps = sb.generate(root / "py", progress=lambda *t: ticks.append(t), **args)
    run_cli("perceive", root / "cli")
    perceived = sb.perceive(root / "py")
    return root, heaps, perceived, ticks


def test_generate_and_perceive_write_the_command_lines_files(two_sets):
    root, heaps, perceived, ticks = two_sets
    cli, py = files_of(root / "cli"), files_of(root / "py")
    assert sorted(cli) == sorted(py)
    # perception_report.json records how long perception took: everything else is identical.
    timed = [p for p in cli if p.endswith("perception_report.json")]
    assert len(timed) == 2
    assert {p: b for p, b in py.items() if p not in timed} == {
        p: b for p, b in cli.items() if p not in timed}
    for p in timed:
        a = cli[p].replace(str(root / "cli").encode(), b"DIR")
        b = py[p].replace(str(root / "py").encode(), b"DIR")
        assert untimed(json.loads(a)) == untimed(json.loads(b)), p
    # The set is loaded lazily, as scene objects with their files.
    assert len(heaps) == 2 and [r.name for r in heaps] == ["000000", "000001"]
    record = perceived[0]
    assert record.scene == sb.Scene.from_file(root / "cli" / "scenes" / "000000" / "scene.json")
    assert record.groundtruth("direct").kind == "ground_truth"
    assert record.perceived is not None and record.views()[0].rgb is not None
    # generate's progress: one call per scene, up to the total.
    assert ticks[-1] == ("scenes", 2, 2) and len(ticks) == 2


def test_table_prints_and_writes_the_command_lines_table(two_sets, tmp_path):
    root = two_sets[0]
    _, out, _ = run_cli("table", root / "cli", "--input", "both", "--robot", "off",
                        "--json", tmp_path / "cli.json", "--csv", tmp_path / "cli.csv")
    t = sb.table(root / "cli", input="both", robot="off", json_path=tmp_path / "py.json",
                 csv=tmp_path / "py.csv")
    assert t.markdown == out
    assert (tmp_path / "py.json").read_bytes() == (tmp_path / "cli.json").read_bytes()
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    assert t.doc == json.loads((tmp_path / "cli.json").read_text())


def test_manipulate_reports_what_the_command_line_reports(tmp_path):
    args = ["--action", "lift", "--target", "B", "--from", "A"]
    _, out, _ = run_cli("manipulate", FIG3B, *args)
    report = sb.manipulate(FIG3B, "lift", "B", from_="A")
    assert untimed(report) == untimed(json.loads(out))
    assert "wall_s" in json.dumps(report)


def test_replay_writes_the_command_lines_folder(tmp_path):
    common = ["--objects", "3", "--strategies", "a10N+UD"]
    run_cli("replay", "--seed", 11, *common, "--out", tmp_path / "cli")
    out = sb.replay(11, out=tmp_path / "py", objects="3", strategies="a10N+UD")
    assert out == str(tmp_path / "py")
    cli, py = files_of(tmp_path / "cli"), files_of(tmp_path / "py")
    assert sorted(cli) == sorted(py)
    # report.html, scores.csv and the manifest name their folder; the rest is byte-identical.
    # perception_report.json has its clock readings too.
    for path in cli:
        a = cli[path].replace(str(tmp_path / "cli").encode(), b"DIR")
        b = py[path].replace(str(tmp_path / "py").encode(), b"DIR")
        if path.endswith("perception_report.json"):
            a, b = untimed(json.loads(a)), untimed(json.loads(b))
        assert a == b, path


def test_bad_input_raises_the_command_lines_message(tmp_path):
    missing = tmp_path / "missing.json"
    with pytest.raises(FileNotFoundError) as e:
        sb.settle(missing, out=tmp_path / "x.json")
    assert str(e.value) == cli_error("settle", missing, "--out", tmp_path / "x.json")
    # A folder without cameras: FileNotFoundError naming the file.
    folder = tmp_path / "scene"
    folder.mkdir()
    shutil.copy(FIG3B, folder / "scene.json")
    with pytest.raises(FileNotFoundError, match="scene_camera.json: No such file") as e:
        sb.perceive(folder)
    assert str(e.value) == cli_error("perceive", folder)
    # A non-unit quaternion: normalized as the command line normalizes it (scenes/FORMAT.md);
    # one far from unit is InputError with the command line's message (exit 2 there).
    data = json.loads(FIG3B.read_text())
    data["objects"][2]["orientation_wxyz"] = [2, 0, 0, 0]
    scaled = tmp_path / "scaled.json"
    scaled.write_text(json.dumps(data))
    _, out, _ = run_cli("manipulate", scaled, "--action", "lift", "--target", "B")
    assert untimed(sb.manipulate(scaled, "lift", "B")) == untimed(json.loads(out))
    data["objects"][2]["orientation_wxyz"] = [1e-4, 0, 0, 0]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    with pytest.raises(sb.InputError) as e:
        sb.manipulate(bad, "lift", "B")
    assert str(e.value) == cli_error("manipulate", bad, "--action", "lift", "--target", "B")
    assert "orientation_wxyz" in str(e.value)
    # Flags: a bad value and an unknown flag are ValueError with CLI11's or the parser's text.
    with pytest.raises(ValueError, match="--views") as e:
        sb.render(FIG3B, tmp_path / "v", views=-1)
    with pytest.raises(ValueError, match="not expected"):
        sb.render(FIG3B, tmp_path / "v", no_such_flag=1)
    with pytest.raises(TypeError, match="progress must be callable"):
        sb.generate(tmp_path / "g", count=1, progress=3)


def test_a_failing_progress_callback_raises_after_the_command(tmp_path):
    def progress(label, done, total):
        raise KeyError("stop")

    with pytest.raises(KeyError, match="stop"):
        sb.generate(tmp_path / "g", count=1, seed=3, objects="3", progress=progress)
    # The command itself ran to its end.
    assert (tmp_path / "g" / "scenes" / "000000" / "scene.json").is_file()


def test_help_is_returned_not_exited():
    out = sb.run_cli("table", "--help")
    assert "--strategies" in out.stdout
