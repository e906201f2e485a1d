#!/usr/bin/env python3
"""The examples' strokes: real strokes drawn in the report's prototype, taken from its logs
(data/prototype/logs, see data/prototype/README.md) into Polyp stroke files. The samples are
in the object's root-bone frame, which is Polyp's part frame; times start at 0.

Run from this folder: python3 from_logs.py (the outputs are committed beside it)."""
import json
import os

here = os.path.dirname(os.path.abspath(__file__))
logs = os.path.join(here, "..", "..", "prototype", "logs")

# (output, log, stroke number, what it is)
TAKEN = [
    ("hair_sway.json", "Performance_Anemone", 1, "a hair of the anemone swept once across"),
    ("body_sway.json", "ParentVS3_Test2", 1, "the body of Test2 bent to one side and back"),
    ("petal_close.json", "Example_Flower", 0, "a petal closing over the flower's heart and opening"),
    ("branch_jiggle.json", "Cycle_Pole", 0, "a branch of the Pole jiggled up and down five times"),
]

for out, log, k, what in TAKEN:
    with open(os.path.join(logs, log + ".json")) as f:
        stroke = json.load(f)["strokes"][k]
    t0 = stroke["samples"][0][0]
    samples = [[t - t0, x, y, z] for t, x, y, z in stroke["samples"]]
    doc = {"polyp_stroke": 1, "frame": "part", "samples": samples}
    with open(os.path.join(here, out), "w") as f:
        json.dump(doc, f)
        f.write("\n")
    print(f"{out}: {log} stroke {k} (object {stroke['object']}, effector {stroke['effector']}), "
          f"{len(samples)} samples, {samples[-1][0]} ms: {what}")

# The current of Figure 46/52 is a timing stroke (report §3.4.3): drawn in the world across the
# anemone's crown, left to right in half a second. Not from a log (the prototype does not log timing
# strokes): a straight line, as a user would sweep it.
line = [[40.0 * k, -36.0 + 6.0 * k, 45.0, 0.0] for k in range(13)]
with open(os.path.join(here, "current.json"), "w") as f:
    json.dump({"polyp_stroke": 1, "frame": "world", "samples": line}, f)
    f.write("\n")
print("current.json: a world stroke across the crown, 13 samples, 480 ms")
