#!/usr/bin/python3
"""Side-by-side timing of 1024x1024 `scene` figures (~35k points, ~70 boxes, PNG written):
`spatiallidar render` against matplotlib drawing the same scans and boxes the way the
nuScenes devkit renders BEV (mpl_bev.py), in one run, the two alternating, N times each.

  (a) whole process, one figure: `render --sample T --out f.png` vs `mpl_bev.py ... f.png`
      and, as the before-and-after of the module split, the same render with the three
      run-time modules preloaded (libtorch, PCL and VTK mapped at start-up, as every
      render did before they became modules)
  (b) a batch of K figures in one process, the way a paper's figure set is made:
      `render --ids ids.txt --figure scene --out DIR` vs `mpl_bev.py --batch ... K tokens`;
      per figure = batch time / K, and the marginal figure = (batch of L - batch of K) / (L - K)
      (--batch K, --batch-large L: 10 and 30 by default; --jobs 1 for render)

Prints medians of wall time and of CPU time (user + sys of the process and its threads;
steadier than wall time when other jobs share the cores), their ratios, and the load
average before and after. Goal: matplotlib / spatiallidar >= 20 for (a). It also times the
floor of the design (osmesa_floor: an OSMesa 3.3 core context, one triangle, the pixels read
back, nothing else linked) and prints render / floor (goal <= 1.5x).

usage: bench_render.py [--bin build/app/cli/spatiallidar] [--repeats 7] [--batch 10] [--batch-large 30]
Simulates one scene of --batch keyframes with `spatiallidar sim` (the first seed with a
keyframe of >= 70 boxes, else the one with the most) in a temporary folder; (a) draws
its keyframe with the most boxes."""
import argparse
import glob
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
VERSION = "v1.0-sim"


def find_bin():
    cands = glob.glob(os.path.join(ROOT, "build*", "app", "cli", "spatiallidar"))
    if not cands:
        sys.exit("no spatiallidar binary under build*/app/cli; pass --bin")
    return max(cands, key=os.path.getmtime)


def run_timed(cmd, env=None):
    """Wall seconds and CPU seconds (user + sys, children included) of one process."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    err = p.stderr.read().decode()
    p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), err))
    return wall, ru.ru_utime + ru.ru_stime


def keyframes(dataroot):
    """[(sample token, boxes, points)] of the LIDAR_TOP keyframes, in timestamp order."""
    tab = lambda n: json.load(open(os.path.join(dataroot, VERSION, n + ".json")))
    counts = {}
    for a in tab("sample_annotation"):
        counts[a["sample_token"]] = counts.get(a["sample_token"], 0) + 1
    out = []
    for sd in sorted(tab("sample_data"), key=lambda r: r["timestamp"]):
        if sd["is_key_frame"] and "LIDAR_TOP" in sd["filename"]:
            n_pts = os.path.getsize(os.path.join(dataroot, sd["filename"])) // 20
            out.append((sd["sample_token"], counts.get(sd["sample_token"], 0), n_pts))
    return out


def loadavg():
    return open("/proc/loadavg").read().split()[:3]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=None)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--batch", type=int, default=10, help="figures per batch for (b)")
    ap.add_argument("--batch-large", type=int, default=30, help="figures of the larger batch (marginal figure)")
    args = ap.parse_args()
    binary = args.bin or find_bin()
    work = tempfile.mkdtemp(prefix="sl_bench_viz_")
    best = None
    for seed in range(1, 13):
        d = os.path.join(work, "sim%d" % seed)
        subprocess.run([binary, "sim", "--out", d, "--scenes", "1", "--frames", str(max(args.batch, args.batch_large)),
                        "--seed", str(seed),
                        "--quiet"], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        kf = keyframes(d)
        most = max(k[1] for k in kf)
        if best is None or most > best[2]:
            best = (d, kf, most)
        if most >= 70:
            break
    dataroot, kf, _ = best
    sample, n_boxes, n_pts = max(kf, key=lambda k: k[1])  # (a) draws the keyframe with the most boxes
    all_tokens = [k[0] for k in kf]
    tokens = all_tokens[:args.batch]
    print("binary: %s" % binary)
    print("(a) scan: %s sample %s: %d points, %d boxes" % (dataroot, sample, n_pts, n_boxes))
    print("(b) batch: %d keyframes of the same scene, %d-%d points, %d-%d boxes" %
          (len(kf), min(k[2] for k in kf), max(k[2] for k in kf), min(k[1] for k in kf), max(k[1] for k in kf)))
    print("%d alternating repeats each; load average before: %s" % (args.repeats, " ".join(loadavg())))

    ids = os.path.join(work, "ids.txt")
    with open(ids, "w") as f:
        f.write("\n".join(tokens) + "\n")
    ids_large = os.path.join(work, "ids_large.txt")
    with open(ids_large, "w") as f:
        f.write("\n".join(all_tokens) + "\n")
    os.makedirs(os.path.join(work, "ours_large"), exist_ok=True)
    os.makedirs(os.path.join(work, "mpl_large"), exist_ok=True)
    os.makedirs(os.path.join(work, "ours_batch"), exist_ok=True)
    os.makedirs(os.path.join(work, "mpl_batch"), exist_ok=True)
    py = "/usr/bin/python3"
    cmds = {
        "ours_1": [binary, "render", "--dataroot", dataroot, "--sample", sample, "--figure", "scene", "--size", "1024",
                   "--out", os.path.join(work, "ours.png")],
        "mpl_1": [py, os.path.join(HERE, "mpl_bev.py"), dataroot, VERSION, sample, os.path.join(work, "mpl.png")],
        "ours_k": [binary, "render", "--dataroot", dataroot, "--ids", ids, "--figure", "scene", "--size", "1024",
                   "--out", os.path.join(work, "ours_batch")],
        "mpl_k": [py, os.path.join(HERE, "mpl_bev.py"), "--batch", dataroot, VERSION, os.path.join(work, "mpl_batch")]
        + tokens,
        "ours_l": [binary, "render", "--dataroot", dataroot, "--ids", ids_large, "--figure", "scene", "--size", "1024",
                   "--jobs", "1", "--out", os.path.join(work, "ours_large")],
        "mpl_l": [py, os.path.join(HERE, "mpl_bev.py"), "--batch", dataroot, VERSION, os.path.join(work, "mpl_large")]
        + all_tokens,
    }
    cmds["ours_k"] += ["--jobs", "1"]
    bindir = os.path.dirname(os.path.abspath(binary))
    floor = os.path.join(os.path.dirname(os.path.dirname(bindir)), "bench", "viz", "osmesa_floor")
    if os.path.exists(floor):
        cmds["floor"] = [floor, "1024"]
    modules = [os.path.join(bindir, m) for m in
               ("libspatiallidar_net.so", "libspatiallidar_pcd.so", "libspatiallidar_vtp.so")]
    modules = [m for m in modules if os.path.exists(m)]
    preload_env = dict(os.environ, LD_PRELOAD=":".join(modules))
    if modules:
        cmds["ours_1_preloaded"] = cmds["ours_1"]
    env_of = lambda k: preload_env if k == "ours_1_preloaded" else None
    for k, c in cmds.items():  # warm the page cache
        run_timed(c, env_of(k))
    t = {k: [] for k in cmds}
    for _ in range(args.repeats):
        for k, c in cmds.items():
            t[k].append(run_timed(c, env_of(k)))
    med = {k: (statistics.median(x[0] for x in v), statistics.median(x[1] for x in v)) for k, v in t.items()}
    K = len(tokens)
    ms = lambda s: 1e3 * s

    print("\n(a) whole process, one figure      wall ms   cpu ms")
    print("  spatiallidar render           %8.1f %8.1f" % (ms(med["ours_1"][0]), ms(med["ours_1"][1])))
    print("  matplotlib (devkit style)     %8.1f %8.1f" % (ms(med["mpl_1"][0]), ms(med["mpl_1"][1])))
    print("  ratio matplotlib / ours       %7.1fx %7.1fx   (goal >= 20x)" %
          (med["mpl_1"][0] / med["ours_1"][0], med["mpl_1"][1] / med["ours_1"][1]))
    if "floor" in med:
        print("  OSMesa floor (context, 1 tri) %8.1f %8.1f" % (ms(med["floor"][0]), ms(med["floor"][1])))
        print("  ratio ours / floor            %7.2fx %7.2fx   (goal <= 1.5x)" %
              (med["ours_1"][0] / med["floor"][0], med["ours_1"][1] / med["floor"][1]))
    if "ours_1_preloaded" in med:
        print("  render, modules preloaded     %8.1f %8.1f   (%d modules: torch, PCL, VTK mapped as before the split)" %
              (ms(med["ours_1_preloaded"][0]), ms(med["ours_1_preloaded"][1]), len(modules)))

    print("\n(b) batch of %d figures in one process  wall ms   cpu ms" % K)
    for name, key in (("spatiallidar render --ids", "ours_k"), ("matplotlib --batch", "mpl_k")):
        print("  %-26s whole %8.1f %8.1f" % (name, ms(med[key][0]), ms(med[key][1])))
    per = {k: (med[k + "_k"][0] / K, med[k + "_k"][1] / K) for k in ("ours", "mpl")}
    L = len(all_tokens)
    marg = {k: ((med[k + "_l"][0] - med[k + "_k"][0]) / (L - K), (med[k + "_l"][1] - med[k + "_k"][1]) / (L - K))
            for k in ("ours", "mpl")} if L > K else None
    print("  per figure (batch / %d)       ours %7.1f %7.1f   matplotlib %7.1f %7.1f   ratio %.1fx wall, %.1fx cpu" %
          (K, ms(per["ours"][0]), ms(per["ours"][1]), ms(per["mpl"][0]), ms(per["mpl"][1]),
           per["mpl"][0] / per["ours"][0], per["mpl"][1] / per["ours"][1]))
    if marg:
        print("  marginal figure ((batch of %d - batch of %d) / %d) ours %7.1f %7.1f   matplotlib %7.1f %7.1f   "
              "ratio %.1fx wall, %.1fx cpu   (goal >= 15x)" %
              (L, K, L - K, ms(marg["ours"][0]), ms(marg["ours"][1]), ms(marg["mpl"][0]), ms(marg["mpl"][1]),
               marg["mpl"][0] / marg["ours"][0], marg["mpl"][1] / marg["ours"][1]))
    print("\nload average after: %s" % " ".join(loadavg()))
    print("images: %s/ours.png %s/mpl.png %s/ours_batch/ %s/mpl_batch/" % (work, work, work, work))


if __name__ == "__main__":
    main()
