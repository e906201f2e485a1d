#!/usr/bin/env python3
"""Writes the painted shapes whose strokes start from one spot (issue 28), the way people paint a
Y, a starfish, an anemone's crown, an octopus, and a trunk → branch → twig → leaf. Run from this
folder: python3 make_one_spot.py. Each file's "about" says the rig a person expects."""
import json
import math


def stroke(points, width, on_surface=True):
    s = {"points": [[round(x, 3), round(y, 3)] for x, y in points], "width": width}
    if on_surface:
        s["on_surface"] = True
    return s


def ray(start, angle_deg, length, bend=0.0, n=3):
    """A stroke from `start` in direction `angle_deg` (0 = +x), bending by `bend` degrees."""
    pts = [start]
    x, y = start
    for i in range(1, n):
        a = math.radians(angle_deg + bend * i / (n - 1))
        x += length / (n - 1) * math.cos(a)
        y += length / (n - 1) * math.sin(a)
        pts.append((x, y))
    return pts


def write(name, about, strokes):
    with open(name + ".json", "w") as f:
        json.dump({"polyp_regions": 1, "about": about, "strokes": strokes}, f, indent=1)
        f.write("\n")


# A Y: a stem, then two arms from its top.
write("y_from_top", "a stem, then two arms from its top: 3 parts, 2 levels (both arms on the stem)",
      [stroke([(0, 0), (0, 30)], 8, False),
       stroke(ray((0, 30), 60, 24), 6),
       stroke(ray((0, 30), 120, 24), 6)])

# A starfish: an outline (the body), then five arms from its centre.
outline = []
for i in range(10):
    a = math.radians(90 + 36 * i)
    r = 12 if i % 2 == 0 else 8
    outline.append([round(r * math.cos(a), 3), round(r * math.sin(a), 3)])
write("starfish_from_centre", "an outline, then five arms from its centre: 6 parts, 2 levels",
      [{"points": outline, "outline": True}] +
      [stroke(ray((0, 0), 90 + 72 * i, 32), 6) for i in range(5)])

# An anemone's crown: a trunk, then seven tentacles from one point at its top.
write("anemone_crown", "a trunk, then seven tentacles from one point at its top: 8 parts, 2 levels",
      [stroke([(0, 0), (0, 20), (0, 40)], 16, False)] +
      [stroke(ray((0, 40), 30 + 20 * i, 26, bend=(i - 3) * 8), 3) for i in range(7)])

# An octopus: a head, then eight arms from under it, all from near its bottom.
write("octopus", "a head, then eight arms from under it: 9 parts, 2 levels (every arm on the head)",
      [stroke([(0, 0), (0, 14), (0, 24)], 26, False)] +
      [stroke(ray((-7 + 2 * i, 0), -160 + 20 * i, 34, bend=(i - 3.5) * 10), 4) for i in range(8)])

# Four levels: a trunk, a branch from its side, a twig from the branch's middle, a leaf from the
# twig's tip.
write("trunk_to_leaf", "trunk, branch from its side, twig from the branch's middle, leaf from the "
      "twig's tip: 4 parts, 4 levels",
      [stroke([(0, 0), (0, 25), (0, 50)], 12, False),
       stroke([(0, 35), (12, 43), (25, 50)], 7),
       stroke([(12, 43), (18, 52), (24, 60)], 4),
       stroke([(24, 60), (27, 65), (30, 70)], 2.5)])
