"""Markdown rows of eval reports: table.py NAME=eval.json ..."""
import json, sys
print("| variant | localization @0.5/1/2 m | single-step | multi-step | obj id | class single / multi | maneuver | proposals on objects / argmax-alpha on one |")
print("|---|---|---|---|---|---|---|---|")
for arg in sys.argv[1:]:
    name, path = arg.split("=", 1)
    d = json.load(open(path)); t = d["tasks"]
    f = lambda k: " / ".join("%.1f" % t[k][m] for m in ("acc_0.5m", "acc_1m", "acc_2m"))
    o = d["object_shares"]
    print("| %s | %s | %s | %s | %.1f | %.1f / %.1f | %.1f | %.1f / %.1f %% |" % (
        name, f("localization"), f("single_step"), f("multi_step"), t["object_identification"]["class_acc"],
        t["single_step"]["class_acc"], t["multi_step"]["class_acc"], t["maneuver"]["acc"],
        100 * o["proposal_share"], 100 * o["argmax_alpha_share"]))
