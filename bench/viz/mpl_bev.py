#!/usr/bin/python3
"""The matplotlib side of bench_render.py: one LIDAR_TOP keyframe of a nuScenes-layout
dataroot drawn in BEV the way the nuScenes devkit does it (NuScenesExplorer's
render_sample_data for a lidar channel): a scatter of the points coloured by height and
each box as its bottom rectangle plus a heading line, 1024x1024, written to PNG.
Usage: mpl_bev.py DATAROOT VERSION SAMPLE_TOKEN OUT.png
       mpl_bev.py --batch DATAROOT VERSION OUT_DIR SAMPLE_TOKEN...   (one process, one figure
       per token, <token>.png; the tables are read once, as a devkit session would)"""
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def quat_to_rot(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


class Tables:
    def __init__(self, dataroot, version):
        tab = lambda n: json.load(open(os.path.join(dataroot, version, n + ".json")))
        self.dataroot = dataroot
        self.sample_data = tab("sample_data")
        self.calibrated_sensor = {r["token"]: r for r in tab("calibrated_sensor")}
        self.ego_pose = {r["token"]: r for r in tab("ego_pose")}
        self.annotations = tab("sample_annotation")


def render(t, token, out):
    sd = next(r for r in t.sample_data if r["sample_token"] == token and r["is_key_frame"]
              and "LIDAR_TOP" in r["filename"])
    cs = t.calibrated_sensor[sd["calibrated_sensor_token"]]
    ep = t.ego_pose[sd["ego_pose_token"]]
    pts = np.fromfile(os.path.join(t.dataroot, sd["filename"]), dtype=np.float32).reshape(-1, 5)
    # Boxes: global -> ego -> sensor, as Box.translate(-t) / Box.rotate(q.inverse).
    r_ep, r_cs = quat_to_rot(ep["rotation"]), quat_to_rot(cs["rotation"])
    boxes = []
    for a in t.annotations:
        if a["sample_token"] != token:
            continue
        c = np.array(a["translation"]) - ep["translation"]
        c = r_ep.T @ c - cs["translation"]
        c = r_cs.T @ c
        r = r_cs.T @ r_ep.T @ quat_to_rot(a["rotation"])
        w, l, h = a["size"]
        boxes.append((c, r, l, w))

    fig, ax = plt.subplots(1, 1, figsize=(10.24, 10.24), dpi=100)
    dists = pts[:, 2]
    ax.scatter(pts[:, 0], pts[:, 1], c=dists, s=0.2, cmap="viridis")
    ax.plot(0, 0, "x", color="red")
    for c, r, l, w in boxes:
        # Box.render: the bottom corners as a closed outline, the front edge, a heading line.
        corners = np.array([[l / 2, w / 2], [l / 2, -w / 2], [-l / 2, -w / 2], [-l / 2, w / 2]])
        xy = (r[:2, :2] @ corners.T).T + c[:2]
        col = "b"
        ax.plot(np.r_[xy[:, 0], xy[0, 0]], np.r_[xy[:, 1], xy[0, 1]], color=col, linewidth=2)
        front = (xy[0] + xy[1]) / 2
        ax.plot([c[0], front[0]], [c[1], front[1]], color=col, linewidth=2)
    ax.set_xlim(-54, 54)
    ax.set_ylim(-54, 54)
    ax.axis("off")
    ax.set_aspect("equal")
    ax.set_title(sd["filename"])
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main():
    if sys.argv[1] == "--batch":
        dataroot, version, out_dir = sys.argv[2:5]
        t = Tables(dataroot, version)
        for token in sys.argv[5:]:
            render(t, token, os.path.join(out_dir, token + ".png"))
    else:
        dataroot, version, token, out = sys.argv[1:5]
        render(Tables(dataroot, version), token, out)


if __name__ == "__main__":
    main()
