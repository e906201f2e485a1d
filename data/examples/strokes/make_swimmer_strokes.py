#!/usr/bin/env python3
"""The strokes of the swimmers' examples (data/examples/euglena, data/examples/jellyfish), as a hand
draws them in the root part's frame (+y along its axis). The euglena's body is 60 long, tail to
front: a loop drawn from the tail for the swim (4 s, closed), and a loop round the front, nearer
and farther, for the sway and squeeze (2 s). The jellyfish's bell is 20 tall: a stroke up and down
its axis from its top for the pulse (1 s out), and a loop drawn from its root, up while drifting
and back, for the swim (4 s)."""
import json
import math
import os

here = os.path.dirname(os.path.abspath(__file__))


def save(name, samples):
    with open(os.path.join(here, name), "w") as f:
        json.dump({"polyp_stroke": 1, "frame": "part", "samples": samples}, f)
        f.write("\n")


swim = []
for k in range(81):
    a = 2 * math.pi * k / 80
    swim.append([50 * k, round(40 * math.sin(a), 4), round(15 * (1 - math.cos(a)), 4), round(10 * math.sin(2 * a), 4)])
save("euglena_swim.json", swim)

body = []
for k in range(81):
    f = k / 80
    squeeze = math.sin(2 * math.pi * f)
    body.append([25 * k, round(8 * math.sin(2 * math.pi * f), 4), round(60 * (1 - 0.12 * squeeze * squeeze), 4), 0.0])
save("euglena_body.json", body)

pulse = [[50 * k, 0.0, round(20 * (0.85 + 0.4 * k / 20), 4), 0.0] for k in range(21)]
save("jellyfish_pulse.json", pulse)

drift = []
for k in range(81):
    a = 2 * math.pi * k / 80
    drift.append([50 * k, round(20 * math.sin(a), 4), round(18 * (1 - math.cos(a)), 4), round(6 * math.sin(2 * a), 4)])
save("jellyfish_swim.json", drift)
