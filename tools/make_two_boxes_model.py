#!/usr/bin/env python3
"""Writes data/models/baselines/two-boxes-geometry.json: the uBot two-box model of Sec. 4.4
(Figs. 4.3-4.5, 5.4) from geometry, a baseline to compare the learned data/models/two-boxes.json with.

The model is written from the box geometry rather than typed number by number, so every
probability can be traced to one of the assumptions below.

Boxes: six faces with tags. Box-frame faces +x and +z carry tag 2, -x and +y tag 1 (the two
repeated features, red and blue in Fig. 4.3), -y tag 3, and the discriminating face -z carries
tag 4 on box1 and tag 5 on box2 (green in Fig. 4.3). So the boxes agree on five faces, no
single view of a repeated tag tells the pose, and a view of one tag on both faces is possible
(aspect "near:tag2"). Why this layout: tools/two_box_layouts.py.

Viewpoint: the robot looks along +y and down at the table (data/scenes/two-boxes.json). A box
within reach ("near") and one out of reach ("far") both show their front (-y) and top (+z) faces:
the simulated camera reads the top tag even at the far box's 68 degrees, so the two reaches look
alike and only the manual programs (GRASP, ROTATE-*) tell them apart.

Aspects are the distinct patterns of program states: (reach, tags visible). Within an aspect
every box orientation is equally likely (uniform placement; rotations preserve uniformity), so
P(x'|x,a,o) averages the orientation-level dynamics over the orientations of x.

Programs and their reliability p(gamma=+|x):
  TRACK-tag<k> (visual): 0.95 if tag k faces the camera, else 0.03 (false detections).
  PULL: 0.95 (the arms can always get a contact on the box).
  GRASP: 0.95 near, 0.05 far.      ROTATE-X, ROTATE-Z: 0.90 near, 0.05 far.
Dynamics:
  PULL brings a far box near with 0.9; a near box stays near.
  ROTATE-X / ROTATE-Z turn a near box 90 degrees counterclockwise about the world X / Z axis
  (Fig. 4.5): 0.8 turned and still near, 0.1 turned and pushed out of reach, 0.1 no effect.
  A far box cannot be rotated. GRASP and the TRACK programs leave the box as it is.
Prior: orientation uniform over the 24 rotations; reach far or near with 0.5 each.
"""
import itertools
import json
import os
from collections import defaultdict
from fractions import Fraction

TAGS = {"box1": {(1, 0, 0): 2, (-1, 0, 0): 1, (0, 1, 0): 1, (0, -1, 0): 3, (0, 0, 1): 2, (0, 0, -1): 4},
        "box2": {(1, 0, 0): 2, (-1, 0, 0): 1, (0, 1, 0): 1, (0, -1, 0): 3, (0, 0, 1): 2, (0, 0, -1): 5}}
TOP, FRONT = (0, 0, 1), (0, -1, 0)
TAG_IDS = [1, 2, 3, 4, 5]
VISUAL = [f"TRACK-tag{k}" for k in TAG_IDS]
MANUAL = ["PULL", "GRASP", "ROTATE-X", "ROTATE-Z"]


def matmul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def det(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def rotations():
    out = []
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1, -1), repeat=3):
            m = tuple(tuple(signs[i] if j == perm[i] else 0 for j in range(3)) for i in range(3))
            if det(m) == 1:
                out.append(m)
    return out


RX = ((1, 0, 0), (0, 0, -1), (0, 1, 0))   # +90 degrees about world X
RZ = ((0, -1, 0), (1, 0, 0), (0, 0, 1))   # +90 degrees about world Z


def tag_facing(obj, R, world_dir):
    # The box face whose normal R maps onto world_dir: n = R^T d.
    n = tuple(sum(R[k][i] * world_dir[k] for k in range(3)) for i in range(3))
    return TAGS[obj][n]


def aspect_of(obj, R, reach):
    # Named as the sim names what it sees: the region, then each tag in view once, in order.
    seen = sorted({tag_facing(obj, R, FRONT), tag_facing(obj, R, TOP)})
    return f"{reach}:" + "+".join(f"tag{t}" for t in seen)


def visible(aspect):
    return {int(t) for t in aspect.split(":")[1].replace("tag", "").split("+")}


def step(R, reach, action):
    """Orientation-level dynamics: list of ((R', reach'), probability)."""
    F = Fraction
    if action == "PULL":
        return [((R, "near"), F(9, 10)), ((R, "far"), F(1, 10))] if reach == "far" else [((R, "near"), F(1))]
    if action in ("ROTATE-X", "ROTATE-Z"):
        if reach == "far":
            return [((R, "far"), F(1))]
        turned = matmul(RX if action == "ROTATE-X" else RZ, R)
        return [((turned, "near"), F(8, 10)), ((turned, "far"), F(1, 10)), ((R, "near"), F(1, 10))]
    return [((R, reach), F(1))]


def p_plus(aspect, program):
    near = aspect.startswith("near")
    if program.startswith("TRACK-tag"):
        return 0.95 if int(program[len("TRACK-tag"):]) in visible(aspect) else 0.03
    return {"PULL": 0.95, "GRASP": 0.95 if near else 0.05}.get(program, 0.90 if near else 0.05)


def main():
    rots = rotations()
    assert len(rots) == 24
    states = [(R, reach) for R in rots for reach in ("far", "near")]
    names = set()
    objects = []
    for obj in TAGS:
        members = defaultdict(list)
        for R, reach in states:
            members[aspect_of(obj, R, reach)].append((R, reach))
        names.update(members)
        prior = {x: Fraction(len(m), len(states)) for x, m in members.items()}
        transitions = {}
        for action in MANUAL:
            rows = {}
            for x, m in members.items():
                row = defaultdict(Fraction)
                for s in m:
                    for (R2, reach2), p in step(*s, action):
                        row[aspect_of(obj, R2, reach2)] += p / len(m)
                if dict(row) != {x: 1}:
                    rows[x] = {y: float(p) for y, p in sorted(row.items())}
            if rows:
                transitions[action] = dict(sorted(rows.items()))
        objects.append({"name": obj, "prior": {x: float(p) for x, p in sorted(prior.items())},
                        "transitions": transitions})
    aspects = [{"name": x, "p_plus": {p: p_plus(x, p) for p in VISUAL + MANUAL}} for x in sorted(names)]
    model = {
        "format": "aspectlab.model/1",
        "name": "two-boxes-geometry",
        "description": "Baseline, not learned: uBot-5 two-box recognition (Sec. 4.4): boxes alike on five faces, tags 1 and 2 repeated, "
                       "one discriminating face (tag 4 on box1, tag 5 on box2). Written by tools/make_two_boxes_model.py.",
        "programs": [{"name": p, "kind": "visual"} for p in VISUAL] + [{"name": p, "kind": "manual"} for p in MANUAL],
        "aspects": aspects,
        "objects": objects,
    }
    out = os.path.join(os.path.dirname(__file__), "..", "data", "models", "baselines", "two-boxes-geometry.json")
    with open(out, "w") as f:
        json.dump(model, f, indent=2)
        f.write("\n")
    print(f"wrote {os.path.normpath(out)}: {len(aspects)} aspects, {len(objects)} objects")


if __name__ == "__main__":
    main()
