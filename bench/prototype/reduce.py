#!/usr/bin/env python3
"""Reduces the prototype's replay of a log (run.sh's LOG.json: every joint of every animated object,
per 16 ms step) to the reference tests/libmodel/replay_fidelity_test.cpp holds Polyp's replay
against: per animated object, its effector's path every 4th step (64 ms) — in the world for an
object on a still parent, relative to its own root joint for a detail on a moving parent — with
its height, effector and parent, and for a detail its tip relative to its root (where its own
velocity skinning shows); up to 8 objects a log (the first ones, and every moving parent).
  bench/prototype/reduce.py IN.json OUT.json"""
import json
import sys

source = json.load(open(sys.argv[1]))
paths = {int(k): v for k, v in source["paths"].items()}
keep = sorted(paths)[:8]
keep = sorted(set(keep) | {paths[i]["parent"] for i in keep if paths[i]["parent"] in paths})
objects = []
for i in keep:
    p = paths[i]
    moving = p["parent"] in paths  # the prototype animates the parent too
    rows, tips = [], []
    for step in range(0, len(p["joints"]), 4):
        joints = p["joints"][step]
        e, r, t = joints[p["effector"]], joints[0], joints[-1]
        v = [e[k] - r[k] for k in range(3)] if moving else e
        rows.append([round(x, 3) for x in v])
        tips.append([round(t[k] - r[k], 3) for k in range(3)])
    o = {"object": i, "parent": p["parent"], "height": p["height"], "effector": p["effector"],
         "frame": "root" if moving else "world", "path": rows}
    if p["parent"] >= 0:
        o["tip"] = tips
    objects.append(o)
json.dump({"log": source["log"], "step_seconds": 0.064, "objects": objects}, open(sys.argv[2], "w"),
          separators=(",", ":"))
print(f"{source['log']}: {len(objects)} objects, {len(objects[0]['path'])} samples each")
