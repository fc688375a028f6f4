"""load_set, SceneRecord and read_table (python/supportbench/sets.py) on a generated set."""

import json
import shutil

import pytest

import supportbench as sb
from conftest import run_cli


def test_a_set_reads_as_the_generator_wrote_it(generated_set):
    scenes = sb.load_set(generated_set)
    assert len(scenes) == 2 and [r.seed for r in scenes] == [7, 8]
    assert [r.name for r in scenes] == ["000000", "000001"]
    assert scenes.manifests and scenes.manifests[0]["format"] == "supportbench.manifest"
    for record in scenes:
        truth = record.scene
        assert truth == sb.Scene.from_file(f"{record.dir}/scene.json")
        for mode in ("direct", "reduced", "closure"):
            gt = record.groundtruth(mode)
            assert gt.gt_mode == mode and gt.nodes == truth.ids
            # The graph as written; the removal ensemble's keys (README, "Ensemble and
            # confidences") are the file's additions beside it.
            written = json.loads(open(f"{record.dir}/groundtruth{'' if mode == 'direct' else '_' + mode}.json").read())
            assert written["ensemble"]["members"] == 4 and isinstance(written["confidence"], list)
            extra = ("ensemble", "confidence")
            assert json.loads(gt.to_json()) == {k: v for k, v in written.items() if k not in extra}
        assert record.groundtruth() is record.groundtruth("direct")  # read once
        assert record.has_perceived and isinstance(record.perceived, sb.Scene)
        assert record.perception_report is not None
        oracle = record.extract("a10N+UD")
        assert oracle == sb.extract(truth)
        perceived = record.extract("a10N", input="perceived")
        assert perceived.nodes == record.perceived.ids


def test_scores_equal_the_table_json(generated_set):
    """Micro precision and recall from the Python API equal `supportbench table --json`."""
    table = sb.read_table(generated_set.parent / "table.json")
    assert table["gt"] == "direct" and table["strategy_order"][0] == "a0"
    scenes = sb.load_set(generated_set)
    for input_kind in ("oracle", "perceived"):
        for strategy in ("a0", "a10N+UD", "a10S+UD"):
            micro = sb.micro_score(
                sb.score(r.extract(strategy, input=input_kind), r.groundtruth()) for r in scenes
            )
            row = table[input_kind]["strategies"][strategy]
            assert micro["precision"] == row["micro_precision"]
            assert micro["recall"] == row["micro_recall"]
            assert micro["f1"] == row["micro_f1"]


def test_shards_and_single_scene_folders(generated_set, tmp_path):
    one = sb.load_set(generated_set / "scenes" / "000001")
    assert len(one) == 1 and one[0].seed == 8 and one.manifests == []
    # Two shard-like folders interleave back into seed order.
    for i, shard in ((0, "a"), (1, "b")):
        dst = tmp_path / shard / "scenes" / f"00000{i}"
        shutil.copytree(generated_set / "scenes" / f"00000{i}", dst)
    both = sb.load_set(tmp_path / "b", tmp_path / "a")
    assert [r.seed for r in both] == [7, 8]


def test_bad_folders_and_files(generated_set, tmp_path):
    with pytest.raises(FileNotFoundError, match="cannot open"):
        sb.load_set(tmp_path / "nope")
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(sb.InputError, match="neither a scene folder"):
        sb.load_set(empty)
    (empty / "scenes").mkdir()
    with pytest.raises(sb.InputError, match="holds no complete scene"):
        sb.load_set(empty)
    with pytest.raises(TypeError):
        sb.load_set()
    with pytest.raises(TypeError):
        sb.load_set(42)
    # A scene without perception, and a ground-truth file of the wrong mode.
    scene_dir = tmp_path / "s"
    shutil.copytree(generated_set / "scenes" / "000000", scene_dir)
    (scene_dir / "perceived_scene.json").unlink()
    record = sb.load_set(scene_dir)[0]
    assert record.perceived is None
    with pytest.raises(FileNotFoundError, match="perceived_scene.json"):
        record.extract(input="perceived")
    with pytest.raises(ValueError, match="input must be"):
        record.extract(input="both")
    shutil.copy(scene_dir / "groundtruth_closure.json", scene_dir / "groundtruth.json")
    with pytest.raises(sb.InputError, match="field 'gt_mode' is 'closure', expected 'direct'"):
        record.groundtruth()
    with pytest.raises(ValueError, match="unknown ground truth mode"):
        record.groundtruth("exact")
    (scene_dir / "groundtruth_reduced.json").write_text('{"format": "supportbench.graph", "ver')
    code, _, err = run_cli("table", scene_dir, "--gt", "reduced", check=False)
    assert code == 2
    with pytest.raises(sb.InputError) as e:
        record.groundtruth("reduced")
    assert str(e.value) in err


def test_read_table_checks_the_header(tmp_path):
    path = tmp_path / "t.json"
    for text, needle in [
        ('{"format": "supportbench.graph", "version": 1}', 'field "format"'),
        ('{"format": "supportbench.table", "version": 7}', 'field "version"'),
        ('{"format": "supportbench.table", "version": 1}', 'field "gt": missing'),
        ("[1, 2]", "must be a JSON object"),
        ('{"format": "supportbench.tab', "not valid JSON"),
    ]:
        path.write_text(text)
        with pytest.raises(sb.InputError, match=needle):
            sb.read_table(path)
    with pytest.raises(FileNotFoundError):
        sb.read_table(tmp_path / "missing.json")
    path.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(sb.InputError):
        sb.read_table(path)
