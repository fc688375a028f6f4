#!/usr/bin/env python3
"""An independent reader and checker of a BOP dataset folder.

Written from the BOP toolkit's format document (docs/bop_datasets_format.md, the
"BOP-scenewise" format) and its definitions of scene_gt_info (calc_gt_info.py: delta 15 mm,
"bop19" visibility), not from supportbench's writer: it has its own PLY reader and its own
z-buffer rasterizer. For every annotated instance it
  * re-projects the model PLY with scene_gt's cam_R_m2c, cam_t_m2c and scene_camera's cam_K,
  * compares the silhouette with mask/ and the visible part with mask_visib/ (IoU),
  * re-derives the visible part from the depth image (visible where the model's distance
    from the camera is at most delta behind the depth image's, or where the image has no
    reading), and with it px_count_all, px_count_valid, px_count_visib, visib_fract and the
    two boxes,
  * checks that the model's depth agrees with the depth image where it is visible (median
    relative error within 3 %: catches depth_scale, unit and distance errors).
Plus the folder layout, ids (obj_id >= 1, im_id and gt_id from 0), file names, rotations,
camera.json, and models_info.json against the PLY vertices.

Exit 0 if every check passes, 1 if one fails (each failure is printed), 2 for a folder that
cannot be read. Needs numpy and PIL (Debian: python3-numpy python3-pil).
"""

import argparse
import json
import math
import os
import re
import sys
import time

import numpy as np
from PIL import Image


class Unreadable(Exception):
    """The dataset cannot be read at all (exit 2)."""


# ---- Reading ----

def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise Unreadable(f"{path}: {e}") from e


def load_png(path):
    try:
        with Image.open(path) as im:
            return np.array(im)
    except OSError as e:
        raise Unreadable(f"{path}: {e}") from e


def load_ply(path):
    """Vertices (n, 3) and triangles (m, 3) of an ASCII PLY (the format document's)."""
    try:
        with open(path, encoding="ascii") as f:
            lines = f.read().split("\n")
    except (OSError, UnicodeDecodeError) as e:
        raise Unreadable(f"{path}: {e}") from e
    if not lines or lines[0].strip() != "ply" or "format ascii 1.0" not in lines[1]:
        raise Unreadable(f"{path}: not an ASCII PLY file")
    elements, i = [], 2
    while lines[i].strip() != "end_header":
        words = lines[i].split()
        if words and words[0] == "element":
            elements.append([words[1], int(words[2]), []])
        elif words and words[0] == "property":
            elements[-1][2].append(words[-1])
        i += 1
    body = lines[i + 1:]
    start, vertices, faces = 0, None, None
    for name, count, props in elements:
        rows = body[start:start + count]
        start += count
        if name == "vertex":
            table = np.array([r.split() for r in rows], dtype=np.float64)
            vertices = table[:, [props.index(a) for a in ("x", "y", "z")]]
        elif name == "face":
            parsed = [r.split() for r in rows]
            if any(p[0] != "3" for p in parsed):
                raise Unreadable(f"{path}: a face is not a triangle")
            faces = np.array([p[1:4] for p in parsed], dtype=np.int64)
    if vertices is None or faces is None:
        raise Unreadable(f"{path}: no vertex or face element")
    return vertices, faces


# ---- Rasterizing ----

def render_depth(vertices_mm, faces, R, t_mm, K, region):
    """Depth (mm, 0 = background) of the posed model over pixel region (u0, v0, u1, v1),
    u1 and v1 excluded; pixel centres at integer (u, v), as cam_K's convention has them.
    A z-buffer over every triangle, depth interpolated perspective-correctly (1/z linear)."""
    u0, v0, u1, v1 = region
    P = vertices_mm @ R.T + t_mm
    z = P[:, 2]
    if np.any(z <= 1.0):
        raise ValueError("model vertices behind the camera")
    u = K[0, 0] * P[:, 0] / z + K[0, 2]
    v = K[1, 1] * P[:, 1] / z + K[1, 2]
    tu, tv, tz = u[faces], v[faces], z[faces]
    area = (tu[:, 1] - tu[:, 0]) * (tv[:, 2] - tv[:, 0]) - (tu[:, 2] - tu[:, 0]) * (tv[:, 1] - tv[:, 0])
    lo_u = np.maximum(np.ceil(tu.min(axis=1)), u0).astype(np.int64)
    hi_u = np.minimum(np.floor(tu.max(axis=1)), u1 - 1).astype(np.int64)
    lo_v = np.maximum(np.ceil(tv.min(axis=1)), v0).astype(np.int64)
    hi_v = np.minimum(np.floor(tv.max(axis=1)), v1 - 1).astype(np.int64)
    w = hi_u - lo_u + 1
    h = hi_v - lo_v + 1
    keep = (w > 0) & (h > 0) & (area != 0)
    depth = np.zeros((v1 - v0, u1 - u0))
    if not np.any(keep):
        return depth
    idx = np.nonzero(keep)[0]
    counts = (w[idx] * h[idx])
    tri = np.repeat(idx, counts)
    offset = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    pu = lo_u[tri] + offset % w[tri]
    pv = lo_v[tri] + offset // w[tri]
    # Barycentric coordinates from edge functions, signed by the triangle's orientation.
    a, s = area[tri], np.sign(area[tri])
    b0 = ((tu[tri, 1] - pu) * (tv[tri, 2] - pv) - (tu[tri, 2] - pu) * (tv[tri, 1] - pv)) / a
    b1 = ((tu[tri, 2] - pu) * (tv[tri, 0] - pv) - (tu[tri, 0] - pu) * (tv[tri, 2] - pv)) / a
    b2 = 1.0 - b0 - b1
    inside = (b0 >= 0) & (b1 >= 0) & (b2 >= -1e-12)
    del s
    tri, pu, pv = tri[inside], pu[inside], pv[inside]
    inv_z = (b0[inside] / tz[tri, 0] + b1[inside] / tz[tri, 1] + b2[inside] / tz[tri, 2])
    zbuf = np.full(depth.size, np.inf)
    np.minimum.at(zbuf, (pv - v0) * (u1 - u0) + (pu - u0), 1.0 / inv_z)
    zbuf[np.isinf(zbuf)] = 0
    return zbuf.reshape(depth.shape)


def distance_image(depth_mm, K, u0=0, v0=0):
    """The distance from the camera centre of each pixel's point (calc_gt_info compares
    distances, not depths)."""
    hgt, wid = depth_mm.shape
    us = np.arange(u0, u0 + wid)[None, :]
    vs = np.arange(v0, v0 + hgt)[:, None]
    x = (us - K[0, 2]) / K[0, 0]
    y = (vs - K[1, 2]) / K[1, 1]
    return depth_mm * np.sqrt(x * x + y * y + 1)


def bbox(mask, du=0, dv=0):
    """[x, y, w, h] with w = max x - min x (the toolkit's calc_2d_bbox), or -1s."""
    vs, us = np.nonzero(mask)
    if us.size == 0:
        return [-1, -1, -1, -1]
    return [int(us.min()) + du, int(vs.min()) + dv, int(us.max() - us.min()), int(vs.max() - vs.min())]


def iou(a, b):
    union = np.logical_or(a, b).sum()
    return 1.0 if union == 0 else np.logical_and(a, b).sum() / union


# ---- Checking ----

class Checker:
    def __init__(self, root, args):
        self.root, self.args = root, args
        self.failures = []
        self.stats = {"instances": 0, "compared": 0, "min_iou_visib": 1.0, "min_iou_mask": 1.0,
                      "max_visib_fract_error": 0.0, "max_depth_error": 0.0, "images": 0}

    def fail(self, where, message):
        self.failures.append(f"{where}: {message}")

    def check_models(self):
        info = load_json(os.path.join(self.root, "models", "models_info.json"))
        self.models = {}
        for key, entry in info.items():
            obj_id = int(key)
            where = f"models/models_info.json: \"{key}\""
            if obj_id < 1:
                self.fail(where, f"obj_id must be >= 1, got {obj_id}")
            path = os.path.join(self.root, "models", f"obj_{obj_id:06d}.ply")
            if not os.path.isfile(path):
                self.fail(where, f"no model file {path}")
                continue
            vertices, faces = load_ply(path)
            self.models[obj_id] = (vertices, faces)
            unique = np.unique(vertices, axis=0)
            d = np.sqrt(((unique[:, None, :] - unique[None, :, :]) ** 2).sum(axis=2)).max()
            lo, size = vertices.min(axis=0), vertices.max(axis=0) - vertices.min(axis=0)
            expected = {"diameter": d, "min_x": lo[0], "min_y": lo[1], "min_z": lo[2],
                        "size_x": size[0], "size_y": size[1], "size_z": size[2]}
            for field, value in expected.items():
                if field not in entry:
                    self.fail(where, f"field \"{field}\" missing")
                elif abs(entry[field] - value) > 1e-3 + 1e-5 * abs(value):
                    self.fail(where, f"field \"{field}\": {entry[field]} but the PLY gives {value:.6f}")
            if np.abs(lo + size / 2).max() > 1e-3:
                self.fail(where, f"the model's bounding box is not centred on its origin: {lo + size / 2}")

    def check_camera(self):
        cam = load_json(os.path.join(self.root, "camera.json"))
        for field in ("cx", "cy", "depth_scale", "fx", "fy", "height", "width"):
            if field not in cam:
                self.fail("camera.json", f"field \"{field}\" missing")
        self.camera = cam

    def scenes(self):
        split = os.path.join(self.root, self.args.split)
        if not os.path.isdir(split):
            raise Unreadable(f"{split}: no such split folder")
        names = sorted(n for n in os.listdir(split) if os.path.isdir(os.path.join(split, n)))
        for n in names:
            if not re.fullmatch(r"\d{6}", n):
                self.fail(split, f"scene folder \"{n}\" is not a 6-digit scene id")
        return [os.path.join(split, n) for n in names if re.fullmatch(r"\d{6}", n)]

    def check_scene(self, scene_dir):
        cams = load_json(os.path.join(scene_dir, "scene_camera.json"))
        gts = load_json(os.path.join(scene_dir, "scene_gt.json"))
        infos = load_json(os.path.join(scene_dir, "scene_gt_info.json"))
        if set(cams) != set(gts) or set(gts) != set(infos):
            self.fail(scene_dir, "scene_camera, scene_gt and scene_gt_info name different images")
        expected_masks = set()
        for im_key in sorted(gts, key=int):
            where = f"{scene_dir}/scene_gt.json: image \"{im_key}\""
            im_id = int(im_key)
            cam = cams[im_key]
            for field in ("cam_K", "depth_scale"):
                if field not in cam:
                    self.fail(f"{scene_dir}/scene_camera.json: image \"{im_key}\"", f"field \"{field}\" missing")
            K = np.array(cam["cam_K"], dtype=np.float64).reshape(3, 3)
            # One sensor per dataset (camera.json): every image's camera is that one.
            c = self.camera
            if all(f in c for f in ("fx", "fy", "cx", "cy", "depth_scale")):
                dataset_K = np.array([[c["fx"], 0, c["cx"]], [0, c["fy"], c["cy"]], [0, 0, 1]])
                if np.abs(K - dataset_K).max() > 1e-6 or abs(float(cam["depth_scale"]) -
                                                            float(c["depth_scale"])) > 1e-9:
                    self.fail(f"{scene_dir}/scene_camera.json: image \"{im_key}\"",
                              f"cam_K {K.ravel().tolist()} / depth_scale {cam['depth_scale']} differ "
                              f"from camera.json's ({dataset_K.ravel().tolist()} / {c['depth_scale']})")
            depth = load_png(os.path.join(scene_dir, "depth", f"{im_id:06d}.png")).astype(np.float64)
            depth_mm = depth * float(cam["depth_scale"])
            rgb_path = os.path.join(scene_dir, "rgb", f"{im_id:06d}.png")
            rgb = load_png(rgb_path)
            if rgb.shape[:2] != depth.shape or rgb.ndim != 3:
                self.fail(rgb_path, f"shape {rgb.shape} does not match the depth image {depth.shape}")
            if len(gts[im_key]) != len(infos.get(im_key, [])):
                self.fail(where, "scene_gt and scene_gt_info list different numbers of instances")
            self.stats["images"] += 1
            for gt_id, gt in enumerate(gts[im_key]):
                expected_masks.add(f"{im_id:06d}_{gt_id:06d}.png")
                info = infos[im_key][gt_id] if gt_id < len(infos.get(im_key, [])) else None
                self.check_instance(scene_dir, where, im_id, gt_id, gt, info, K, depth_mm)
        for folder in ("mask", "mask_visib"):
            present = set(os.listdir(os.path.join(scene_dir, folder)))
            if present != expected_masks:
                self.fail(f"{scene_dir}/{folder}", f"{len(present - expected_masks)} files without an "
                          f"annotation, {len(expected_masks - present)} annotations without a file")

    def check_instance(self, scene_dir, where, im_id, gt_id, gt, info, K, depth_mm):
        where = f"{where}, gt_id {gt_id}"
        self.stats["instances"] += 1
        obj_id = gt.get("obj_id")
        if obj_id not in self.models:
            self.fail(where, f"obj_id {obj_id} has no model")
            return
        R = np.array(gt["cam_R_m2c"], dtype=np.float64).reshape(3, 3)
        t = np.array(gt["cam_t_m2c"], dtype=np.float64)
        if np.abs(R @ R.T - np.eye(3)).max() > 1e-6 or abs(np.linalg.det(R) - 1) > 1e-6:
            self.fail(where, "cam_R_m2c is not a rotation")
            return
        hgt, wid = depth_mm.shape
        vertices, faces = self.models[obj_id]
        large = render_depth(vertices, faces, R, t, K, (-wid, -hgt, 2 * wid, 2 * hgt))
        model = large[hgt:2 * hgt, wid:2 * wid]
        dist_model = distance_image(model, K)
        dist_scene = distance_image(depth_mm, K)
        silhouette = model > 0
        visib = silhouette & ((dist_model - dist_scene <= self.args.delta) | (depth_mm == 0))
        derived = {"px_count_all": int((large > 0).sum()),
                   "px_count_valid": int((silhouette & (depth_mm > 0)).sum()),
                   "px_count_visib": int(visib.sum())}
        derived["visib_fract"] = derived["px_count_visib"] / derived["px_count_all"] if derived["px_count_all"] else 0.0
        mask = load_png(os.path.join(scene_dir, "mask", f"{im_id:06d}_{gt_id:06d}.png")) > 0
        mask_visib = load_png(os.path.join(scene_dir, "mask_visib", f"{im_id:06d}_{gt_id:06d}.png")) > 0
        if info is None:
            self.fail(where, "no scene_gt_info entry")
            return
        self.compare_info(where, info, derived, large, visib, wid, hgt)
        if info.get("visib_fract", 0) > self.args.min_visib_fract:
            self.stats["compared"] += 1
            iou_mask, iou_visib = iou(mask, silhouette), iou(mask_visib, visib)
            self.stats["min_iou_mask"] = min(self.stats["min_iou_mask"], iou_mask)
            self.stats["min_iou_visib"] = min(self.stats["min_iou_visib"], iou_visib)
            if iou_mask < self.args.iou:
                self.fail(where, f"mask/ IoU {iou_mask:.4f} with the re-projected model < {self.args.iou}")
            if iou_visib < self.args.iou:
                self.fail(where, f"mask_visib/ IoU {iou_visib:.4f} with the re-derived visible part < {self.args.iou}")
            # Units and distance: the depth image over the visible part, relative to the
            # model's (an occluder within delta of the surface counts as visible, so not 0).
            seen = visib & (depth_mm > 0)
            if seen.sum() >= 20:
                err = float(np.median(np.abs(depth_mm[seen] / model[seen] - 1)))
                self.stats["max_depth_error"] = max(self.stats["max_depth_error"], err)
                if err > self.args.depth_tolerance:
                    self.fail(where, f"the depth image differs from the model's depth by {100 * err:.1f} % (median)")

    def compare_info(self, where, info, derived, large, visib, wid, hgt):
        for field in ("bbox_obj", "bbox_visib", "px_count_all", "px_count_valid", "px_count_visib", "visib_fract"):
            if field not in info:
                self.fail(where, f"scene_gt_info field \"{field}\" missing")
                return
        error = abs(info["visib_fract"] - derived["visib_fract"])
        self.stats["max_visib_fract_error"] = max(self.stats["max_visib_fract_error"], error)
        if error > self.args.fract_tolerance:
            self.fail(where, f"visib_fract {info['visib_fract']:.4f}, re-derived {derived['visib_fract']:.4f}")
        for field in ("px_count_all", "px_count_valid", "px_count_visib"):
            if abs(info[field] - derived[field]) > 3 + 0.02 * derived[field]:
                self.fail(where, f"{field} {info[field]}, re-derived {derived[field]}")
        boxes = {"bbox_obj": bbox(large > 0, -wid, -hgt) if derived["px_count_visib"] else [-1] * 4,
                 "bbox_visib": bbox(visib)}
        for field, box in boxes.items():
            if (box[0] == -1) != (info[field][0] == -1) or max(abs(a - b) for a, b in zip(box, info[field])) > 2:
                if derived["px_count_visib"] > 20:
                    self.fail(where, f"{field} {info[field]}, re-derived {box}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("dataset", help="BOP dataset folder (camera.json, models/, SPLIT/)")
    p.add_argument("--split", default="test")
    p.add_argument("--delta", type=float, default=15.0, help="visibility tolerance, mm")
    p.add_argument("--iou", type=float, default=0.98)
    p.add_argument("--min-visib-fract", type=float, default=0.1,
                   help="compare masks where visib_fract exceeds this")
    p.add_argument("--fract-tolerance", type=float, default=0.02)
    p.add_argument("--depth-tolerance", type=float, default=0.03,
                   help="median relative error of the depth image on the visible part")
    args = p.parse_args()
    start = time.monotonic()
    checker = Checker(args.dataset, args)
    try:
        checker.check_camera()
        checker.check_models()
        scenes = checker.scenes()
        if not scenes:
            raise Unreadable(f"{args.dataset}/{args.split}: no scene folders")
        for scene_dir in scenes:
            checker.check_scene(scene_dir)
    except Unreadable as e:
        print(f"bop_check: {e}", file=sys.stderr)
        return 2
    s = checker.stats
    print(f"bop_check: {len(scenes)} scenes, {s['images']} images, {s['instances']} instances, "
          f"{len(checker.models)} models; masks compared on {s['compared']} instances with "
          f"visib_fract > {args.min_visib_fract}: min IoU mask {s['min_iou_mask']:.4f}, "
          f"mask_visib {s['min_iou_visib']:.4f}; max |visib_fract error| "
          f"{s['max_visib_fract_error']:.4f}; max median relative depth error {100 * s['max_depth_error']:.2f} %; "
          f"{time.monotonic() - start:.1f} s")
    for f in checker.failures[:50]:
        print(f"FAIL {f}")
    if checker.failures:
        print(f"bop_check: {len(checker.failures)} failures")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
