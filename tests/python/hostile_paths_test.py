"""Hostile paths in Python: a NUL byte in a path is a ValueError (it must not open
the file named by the part before it), and a depth PNG that links to /dev/zero or a FIFO is
refused at once by views() instead of reading forever."""

import contextlib
import os
import shutil
import threading

import pytest

import supportbench as sb


@contextlib.contextmanager
def _unblocked_after(fifo, seconds=10):
    """A reader blocked on `fifo` (the bug under test) is released after `seconds` by a writer
    that opens and closes it: it then reads an empty file, whose error is not the refusal the
    test matches, so a regression fails instead of hanging."""

    def release():
        with contextlib.suppress(OSError):
            os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))

    timer = threading.Timer(seconds, release)
    timer.start()
    try:
        yield
    finally:
        timer.cancel()


def test_nul_in_a_path_is_a_value_error(bundled, tmp_path):
    ok = str(bundled / "fig3b.json")
    assert sb.Scene.from_file(ok).name  # the same path without the NUL opens
    for call in (
        lambda p: sb.Scene.from_file(p),
        lambda p: sb.Graph.from_file(p),
        lambda p: sb.read_views(p),
        lambda p: sb.read_cloud(p),
    ):
        with pytest.raises(ValueError, match="path contains a NUL byte at position"):
            call(ok + "\0x")
    scene = sb.Scene.from_file(ok)
    target = tmp_path / "out.json"
    with pytest.raises(ValueError, match="Scene.save: path contains a NUL byte"):
        scene.save(str(target) + "\0x")
    assert not target.exists()


def test_nul_in_json_text_and_ids_is_a_value_error(bundled):
    text = (bundled / "fig3b.json").read_text()
    with pytest.raises(ValueError, match="a NUL byte at byte"):
        sb.Scene.from_json(text + "\0 garbage")
    with pytest.raises(ValueError, match=r'field "id": must not contain U\+0000'):
        sb.Scene.from_json(text.replace('"B"', '"B\\u0000x"', 1))


def test_views_refuse_a_depth_png_that_is_not_a_regular_file(generated_set, tmp_path):
    scene_dir = tmp_path / "scene"
    shutil.copytree(sorted((generated_set / "scenes").iterdir())[0], scene_dir)
    depth = scene_dir / "depth" / "000000.png"
    assert len(sb.read_views(scene_dir)) == 1
    for make, what in ((lambda: os.symlink("/dev/zero", depth), "character device"),
                       (lambda: os.mkfifo(depth), "FIFO")):
        depth.unlink()
        make()
        with _unblocked_after(depth), pytest.raises(ValueError, match=f"{depth}: is a {what}"):
            sb.read_views(scene_dir)


def test_read_table_refuses_special_files_at_once(tmp_path):
    fifo = tmp_path / "table.json"
    os.mkfifo(fifo)
    with _unblocked_after(fifo), pytest.raises(ValueError, match=f"cannot read {fifo}: is a FIFO"):
        sb.read_table(fifo)
    with pytest.raises(ValueError, match="cannot read /dev/zero: is a character device"):
        sb.read_table("/dev/zero")
    text = tmp_path / "nul.json"
    text.write_bytes(b'{"format": "supportbench.table"}\0 garbage')
    with pytest.raises(ValueError, match="contains a NUL byte at byte 32"):
        sb.read_table(text)
