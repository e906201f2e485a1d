#!/usr/bin/env python3
"""Issue 14's six figures, measured from outside through polyp-cli only.

usage: bench/exactness.py [POLYP_CLI] [--work DIR]
Prints one JSON object. Each figure is measured the way the issue describes it:
  rigged_chains_deg     worst angle, over every part of the rigged elephant (and the cactus and
                        mushroom), between root→effector and root→target at a straight stroke's
                        midpoint, secondary motion off
  closed_stroke_jump    a circle drawn round a demo tentacle's axis near its tip, 4% of a turn
                        short, --loop closed:
                        largest effector step over 4 ms ÷ the median step
  synced_loop_gap       body swinging once per 2 s, a tentacle drawn with 3 back-and-forths and
                        synced, loop 4 s: max |pose(t) − pose(t + 4)| ÷ the creature's size
  clip_loop_gap         the animated demo exported to .glb, imported, loop 7 s: the same ÷ size
  fast_swing_fold_deg   the demo body swept 0.6 of its length in 0.4 s, secondary on: the largest
                        turn between two consecutive tentacle bones
  paste_tip_deg         a polyp's motion pasted onto a branch several times as long (demo coral):
                        the angle each tip turns from rest, source and target
"""
import json
import math
import os
import subprocess
import sys
import tempfile

CLI = next((a for a in sys.argv[1:] if not a.startswith("--")), "build/ci/app/cli/polyp-cli")
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORK = tempfile.mkdtemp(prefix="polyp-exactness-")


def cli(*args):
    return subprocess.run([CLI, *map(str, args)], check=True, capture_output=True, text=True).stdout


def path(name):
    return os.path.join(WORK, name)


def pose(project, t):
    return {p["name"]: p["joints"] for p in json.loads(cli("pose", project, "--time", t, "--json"))["parts"]}


def info(project):
    return json.loads(cli("info", project, "--json"))["parts"]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def mul(a, s):
    return [x * s for x in a]


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def angle(a, b):
    return math.degrees(math.atan2(norm(cross(a, b)), dot(a, b)))


def unit_orthogonal(a):
    helper = [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 * norm(a) else [0.0, 1.0, 0.0]
    c = cross(a, helper)
    return mul(c, 1.0 / norm(c))


def write_stroke(name, samples, frame="world"):
    with open(path(name), "w") as f:
        json.dump({"polyp_stroke": 1, "frame": frame, "samples": [[t * 1e3, *p] for t, p in samples]}, f)
    return path(name)


def size_of(joints):
    points = [p for chain in joints.values() for p in chain]
    lo = [min(p[k] for p in points) for k in range(3)]
    hi = [max(p[k] for p in points) for k in range(3)]
    return norm(sub(hi, lo))


def largest_gap(project, loop, times):
    gap = 0.0
    for t in times:
        a, b = pose(project, t), pose(project, t + loop)
        for name in a:
            for p, q in zip(a[name], b[name]):
                gap = max(gap, norm(sub(p, q)))
    return gap


def rigged_chains():
    worst = {}
    for mesh in ("elephant", "cactus", "mushroom"):
        rigged = path(mesh + ".polyp")
        cli("rig", os.path.join(ROOT, "data", "meshes", mesh + ".off"), "-o", rigged)
        still = path(mesh + "_still.polyp")
        cli("set", rigged, "--scene", "secondary=off", "-o", still)
        rest = pose(still, 0.0)
        worst[mesh] = 0.0
        for part in info(still):
            joints = rest[part["name"]]
            if len(joints) < 3:
                continue
            root, tip = joints[0], joints[-1]
            reach = sub(tip, root)
            side = mul(unit_orthogonal(reach), 0.6 * norm(reach))
            samples = [(0.5 * k / 30, add(tip, mul(side, k / 30))) for k in range(31)]
            stroke = write_stroke("straight.json", samples)
            out = path("bent.polyp")
            cli("stroke", still, "--part", part["name"], "--effector", len(joints) - 1, "--input", stroke,
                "--loop", "pingpong", "-o", out)
            posed = pose(out, 0.25)[part["name"]]
            target = samples[15][1]
            worst[mesh] = max(worst[mesh], angle(sub(posed[-1], posed[0]), sub(target, posed[0])))
    return worst


def effector_jump(project, part, effector, t0, period):
    steps, last = [], None
    t = t0
    while t <= t0 + 2.0 * period:
        p = pose(project, t)[part][effector]
        if last is not None:
            steps.append(norm(sub(p, last)))
        last = p
        t += 0.004
    return max(steps) / sorted(steps)[len(steps) // 2]


def closed_stroke():
    demo = path("demo.polyp")
    cli("demo", "anemone", "-o", demo)
    # Round the tentacle's axis (its part frame's +y, 30 long) near the tip, 4% of a turn short.
    samples = []
    for k in range(61):
        a = 2.0 * math.pi * 0.96 * k / 60
        samples.append((k / 60, [6.0 * math.sin(a), 28.0, 6.0 * (1.0 - math.cos(a))]))
    out = path("circle.polyp")
    cli("stroke", demo, "--part", "tentacle_0", "--effector", 20, "--input",
        write_stroke("circle.json", samples, "part"), "--loop", "closed", "-o", out)
    return effector_jump(out, "tentacle_0", 20, 0.0, 1.0)


def body_sweep(demo, seconds, fraction, name):
    rest = pose(demo, 0.0)["body"]
    length = sum(norm(sub(b, a)) for a, b in zip(rest, rest[1:]))
    tip = rest[-1]
    half = mul([1.0, 0.0, 0.0], 0.5 * fraction * length)
    samples = [(seconds * k / 60, add(sub(tip, half), mul(half, 2.0 * k / 60))) for k in range(61)]
    out = path(name)
    cli("stroke", demo, "--part", "body", "--effector", len(rest) - 1, "--input",
        write_stroke(name + ".json", samples), "-o", out)
    return out


def synced_loop():
    demo = path("demo.polyp")
    swung = body_sweep(demo, 1.0, 0.5, "swing2s.polyp")  # 1 s each way: once per 2 s
    tip = pose(swung, 0.0)["tentacle_1"][-1]
    samples = [(1.7 * k / 240, add(tip, [8.0 * math.sin(2.0 * math.pi * 3 * k / 240), 0.0, 0.0])) for k in range(241)]
    drawn = path("detail.polyp")
    cli("stroke", swung, "--part", "tentacle_1", "--effector", 20, "--input",
        write_stroke("backforth.json", samples), "--at", 0.3, "-o", drawn)
    synced = path("synced.polyp")
    cli("sync", drawn, "--part", "tentacle_1", "-o", synced)
    looped = path("synced_loop.polyp")
    cli("loop", synced, "--length", 4, "-o", looped)
    return largest_gap(looped, 4.0, [0.0, 0.37, 1.1, 1.91, 3.3]) / size_of(pose(demo, 0.0))


def clip_loop():
    animated = path("animated.polyp")
    cli("demo", "anemone", "--animated", "-o", animated)
    glb = path("animated.glb")
    cli("export", animated, "-o", glb)
    imported = path("imported.polyp")
    cli("import", glb, "-o", imported)
    looped = path("imported_loop.polyp")
    cli("loop", imported, "--length", 7, "-o", looped)
    return largest_gap(looped, 7.0, [0.0, 0.37, 1.91, 3.3, 5.2]) / size_of(pose(imported, 0.0))


def fast_swing():
    demo = path("demo.polyp")
    fast = body_sweep(demo, 0.4, 0.6, "fast.polyp")
    worst = 0.0
    t = 0.0
    while t < 0.8:
        for name, joints in pose(fast, t).items():
            if name == "body":
                continue
            for a, b, c in zip(joints, joints[1:], joints[2:]):
                worst = max(worst, angle(sub(b, a), sub(c, b)))
        t += 0.01
    return worst


def paste_tip():
    coral = path("coral.polyp")
    cli("demo", "coral", "-o", coral)
    parts = {p["name"]: p for p in info(coral)}
    rest = pose(coral, 0.0)
    length = lambda j: sum(norm(sub(b, a)) for a, b in zip(j, j[1:]))
    polyp = "polyp_0_0"
    # a branch that does not carry the polyp, so each part's turn is its own
    branch = max((n for n in parts if n.startswith("branch") and n != parts[polyp]["parent"]),
                 key=lambda n: length(rest[n]) / length(rest[polyp]))
    joints = rest[polyp]
    root, tip = joints[0], joints[-1]
    reach = sub(tip, root)
    side = mul(unit_orthogonal(reach), 0.8 * norm(reach))
    samples = [(0.5 * k / 30, add(tip, mul(side, k / 30))) for k in range(31)]
    drawn = path("polyp.polyp")
    cli("stroke", coral, "--part", polyp, "--effector", len(joints) - 1, "--input",
        write_stroke("polyp.json", samples), "--loop", "pingpong", "-o", drawn)
    pasted = path("pasted.polyp")
    cli("paste", drawn, "--from", polyp, "--to", branch, "-o", pasted)
    still = path("pasted_still.polyp")
    cli("set", pasted, "--scene", "secondary=off", "-o", still)
    posed = pose(still, 0.48)  # the far end of the stroke

    def turn(name):
        r, p = rest[name], posed[name]
        return angle(sub(r[-1], r[0]), sub(p[-1], p[0]))

    return {"branch": branch, "ratio": length(rest[branch]) / length(rest[polyp]), "source_deg": turn(polyp),
            "target_deg": turn(branch)}


print(json.dumps({
    "rigged_chains_deg": rigged_chains(),
    "closed_stroke_jump": closed_stroke(),
    "synced_loop_gap": synced_loop(),
    "clip_loop_gap": clip_loop(),
    "fast_swing_fold_deg": fast_swing(),
    "paste_tip_deg": paste_tip(),
}, indent=1))
