#!/usr/bin/env python3
"""The strokes of data/examples/curl, as a hand draws them in a tentacle's frame (+y along it,
30 long, 21 joints: joint 10 at y = 15, the tip at y = 30). The sway: joint 10 swept across,
12 units in 1.5 s (played out and back). The curl: from the tip, a loop drawn round the line the
tentacle would hold at rest past joint 10 (the stroke is kept in the terms of that joint, as the
sway carries it), 10 units wide, in 1 s."""
import json
import math
import os

here = os.path.dirname(os.path.abspath(__file__))


def save(name, samples):
    with open(os.path.join(here, name), "w") as f:
        json.dump({"polyp_stroke": 1, "frame": "part", "samples": samples}, f)
        f.write("\n")


save("curl_sway.json", [[75 * k, round(-6 + 12 * k / 20, 4), 15.0, 0.0] for k in range(21)])

curl = []
for k in range(41):
    a = 2 * math.pi * k / 40
    curl.append([25 * k, round(5 * math.sin(a), 4), round(30 - 2 * (1 - math.cos(a)), 4), round(5 * (1 - math.cos(a)), 4)])
save("curl_tip.json", curl)
