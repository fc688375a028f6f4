"""read_views and read_cloud (python/image_bindings.cc): depth and label images as numpy
arrays with the camera matrices, checked against the scene's own cloud.pcd."""

import json
import shutil

import numpy as np
import pytest

import supportbench as sb


def scene_dir(generated_set):
    return generated_set / "scenes" / "000000"


def test_views_hold_the_images_and_the_recorded_cameras(generated_set):
    folder = scene_dir(generated_set)
    views = sb.read_views(folder)
    assert len(views) == 1
    v = views[0]
    assert v.depth_mm.dtype == np.uint16 and v.depth_mm.shape == (v.height, v.width) == (480, 640)
    assert v.label.dtype == np.uint16 and v.label.shape == v.depth_mm.shape
    recorded = json.loads((folder / "scene_camera.json").read_text())["0"]
    np.testing.assert_array_equal(v.K.ravel(), recorded["cam_K"])
    np.testing.assert_allclose(v.R_w2c.ravel(), recorded["cam_R_w2c"], atol=1e-12)
    np.testing.assert_allclose(v.t_w2c_mm, recorded["cam_t_w2c"], atol=1e-9)
    assert v.depth_scale == recorded["depth_scale"]
    # X_WC is the inverse of (R_w2c, t_w2c) in metres.
    X_CW = np.eye(4)
    X_CW[:3, :3], X_CW[:3, 3] = v.R_w2c, v.t_w2c_mm / 1000
    np.testing.assert_allclose(v.X_WC @ X_CW, np.eye(4), atol=1e-12)
    # Labels are object index + 1; every object of the scene but hidden ones shows up.
    n = len(sb.load_set(folder)[0].scene)
    assert set(np.unique(v.label)) <= set(range(n + 1))
    depth_m = v.depth_m
    assert np.isnan(depth_m[v.depth_mm == 0]).all()
    valid = v.depth_mm > 0
    np.testing.assert_allclose(depth_m[valid], v.depth_mm[valid] * v.depth_scale / 1000, rtol=1e-6)
    assert sb.read_views(folder, labels=False)[0].label is None


def test_back_projection_with_the_matrices_gives_the_cloud(generated_set):
    """OpenCV pinhole with K, then p_W = R_w2c^T (p_C - t): the points of cloud.pcd."""
    folder = scene_dir(generated_set)
    v = sb.read_views(folder)[0]
    points, labels = sb.read_cloud(folder / "cloud.pcd")
    assert points.dtype == np.float32 and points.shape[1] == 3 and labels.dtype == np.uint32
    rows, cols = np.nonzero(v.depth_mm)  # row-major, as the cloud is written
    z_mm = v.depth_mm[rows, cols] * v.depth_scale
    fx, fy, cx, cy = v.K[0, 0], v.K[1, 1], v.K[0, 2], v.K[1, 2]
    p_C_mm = np.stack([(cols - cx) * z_mm / fx, (rows - cy) * z_mm / fy, z_mm], axis=1)
    p_W = (p_C_mm - v.t_w2c_mm) @ v.R_w2c / 1000.0
    assert len(points) == len(p_W)
    np.testing.assert_allclose(points, p_W, atol=2e-5)
    np.testing.assert_array_equal(labels, v.label[rows, cols])


def test_missing_and_broken_files(generated_set, tmp_path):
    with pytest.raises(FileNotFoundError):
        sb.read_views(tmp_path / "nope")
    with pytest.raises(sb.InputError, match="scene_camera.json"):
        sb.read_views(tmp_path)
    broken = tmp_path / "broken"
    shutil.copytree(scene_dir(generated_set), broken)
    (broken / "depth" / "000000.png").write_bytes(b"\x89PNG\r\n\x1a\n truncated")
    with pytest.raises(sb.InputError, match="000000.png"):
        sb.read_views(broken)
    (broken / "cloud.pcd").write_text("# .PCD v0.7\nVERSION 0.7\nFIELDS x y\n")
    with pytest.raises(sb.InputError, match="cloud.pcd"):
        sb.read_cloud(broken / "cloud.pcd")
    with pytest.raises(FileNotFoundError):
        sb.read_cloud(tmp_path / "none.pcd")
    with pytest.raises(TypeError):
        sb.read_views(3)
    with pytest.raises(TypeError):
        sb.read_views(broken, labels="yes")
