#!/usr/bin/env python3
"""The PRL ceiling with raw LiDAR points instead of point tokens: would finer tokens help?

p^ = sum_i beta_i c_i is a convex combination, so it cannot leave the convex hull of the points
it averages. `spatiallidar eval` prints that ceiling for the model's own point tokens (the
"PRL ceiling" table). This script computes it for the raw points of each coordinate question's
target: the hull of the points whose lidarseg class is the target's class within r_agg = 2.5 m
of the target centre, and the share of val questions whose centre lies within 0.5 / 1 / 2 m of
that hull. Other instances of the class within 2.5 m can only enlarge the hull, so this is an
upper bound. Distances come from Frank-Wolfe on the simplex (300 iterations, within mm).

usage: raw_point_ceiling.py DATAROOT QA.jsonl [VERSION]   (VERSION defaults to v1.0-sim)
needs numpy (Debian: python3-numpy)
"""
import json
import sys

import numpy as np

CLASS_LABELS = {  # docs/qa_rules.md class -> nuScenes lidarseg category indices
    'car': [17], 'truck': [23], 'bus': [15, 16], 'trailer': [22], 'construction_vehicle': [18],
    'pedestrian': [2, 3, 4, 6], 'bicycle': [14], 'motorcycle': [21], 'barrier': [9], 'traffic_cone': [12]}
R_AGG = 2.5


def hull_distance(points, q, iterations=300):
    """min ||sum_i w_i points_i - q|| over the simplex; inf for no points."""
    if len(points) == 0:
        return np.inf
    w = np.zeros(len(points))
    w[np.argmin(((points - q) ** 2).sum(1))] = 1
    for _ in range(iterations):
        x = w @ points
        i = np.argmin(points @ (x - q))
        d = -w.copy()
        d[i] += 1
        dx = d @ points
        den = dx @ dx
        if den < 1e-12:
            break
        w += np.clip(-(x - q) @ dx / den, 0, 1) * d
    return float(np.linalg.norm(w @ points - q))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    root, qa_path = sys.argv[1], sys.argv[2]
    version = sys.argv[3] if len(sys.argv) > 3 else 'v1.0-sim'
    data_token = {d['filename']: d['token'] for d in json.load(open(f'{root}/{version}/sample_data.json'))}
    seg_file = {d['sample_data_token']: d['filename'] for d in json.load(open(f'{root}/{version}/lidarseg.json'))}
    dist = {}
    for n, line in enumerate(open(qa_path), 1):
        r = json.loads(line)
        if r['split'] != 'val' or r['task'] not in ('localization', 'single_step', 'multi_step'):
            continue
        cls = r['target']['class']
        if cls not in CLASS_LABELS:
            sys.exit(f'{qa_path}:{n}: target class {cls!r} is not one of {sorted(CLASS_LABELS)}')
        pts = np.fromfile(f"{root}/{r['lidar_path']}", dtype=np.float32).reshape(-1, 5)
        labels = np.fromfile(f"{root}/{seg_file[data_token[r['lidar_path']]]}", dtype=np.uint8)
        if len(labels) != len(pts):
            sys.exit(f"{r['lidar_path']}: {len(pts)} points but {len(labels)} lidarseg labels")
        g = np.array(r['target']['xy'][:2])
        near = np.isin(labels, CLASS_LABELS[cls]) & (np.linalg.norm(pts[:, :2] - g, axis=1) <= R_AGG)
        dist.setdefault(r['task'], []).append(hull_distance(pts[near, :2].astype(np.float64), g))
    print('| task | n | raw-point ceiling, % within 0.5 / 1 / 2 m |\n|---|---|---|')
    for task, v in dist.items():
        v = np.array(v)
        print(f'| {task} | {len(v)} | ' + ' / '.join(f'{100 * np.mean(v <= t):.1f}' for t in (0.5, 1, 2)) + ' |')


if __name__ == '__main__':
    main()
