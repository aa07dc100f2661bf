#!/usr/bin/env python3
"""Which tag layouts of the two boxes make the dissertation's plans optimal.

Fig. 4.3 (the boxes' faces and tags) is an image the text does not carry; the text says only
that two features are repeated (red and blue) and one face discriminates (green). This tool
enumerates every layout of that kind: the discriminating face D on -z, one unique tag U, and two
pairs R and B (up to swapping R and B). For each one it finds, by exhaustive search over
beliefs, the plans that see D in the fewest expected actions. The world is idealised: no
noise, orientation uniform over the 24 rotations, the camera seeing the front (-y) and top (+z)
faces, a turn possible only in reach and leaving the box out of it, PULL bringing it back. The
turns are ROTATE-X, a quarter about world +x (back to top), and ROTATE-Z, a quarter about world
+z (data/scenes/two-boxes.json, sim/ubot_skills.cpp).

For each layout it prints, for the plans of Figs. 4.6, 4.7/5.5, 5.2 and 5.3, in how many
starting states the plan is optimal, and in how many it is the only optimal plan.

    tools/two_box_layouts.py            # every layout, one line each
    tools/two_box_layouts.py -z=D +z=U +x=R -x=R +y=B -y=B   # one layout's plans in full
    tools/two_box_layouts.py --mi       # the lab's mi planner in this world, undiscounted and γ = 0.9

With --mi it runs, in the same idealised world, the lab's recognition planner (core/plan/
mi_planner.hpp: information about the object two actions ahead, three when two tell nothing,
ties at random) from 400 random starts, far or near, and prints its mean actions until the
object is known, with the second action's information undiscounted and discounted by 0.9.
"""
import math
import random
import functools
import itertools
import sys
from collections import Counter

FACES = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0), "+z": (0, 0, 1), "-z": (0, 0, -1)}
FRONT, TOP = (0, -1, 0), (0, 0, 1)


def matmul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def apply(m, v):
    return tuple(sum(m[i][k] * v[k] for k in range(3)) for i in range(3))


def rotations():
    out = []
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1, -1), repeat=3):
            m = tuple(tuple(signs[i] if perm[i] == j else 0 for j in range(3)) for i in range(3))
            det = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                   + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
            if det == 1:
                out.append(m)
    return out


POSES = rotations()
INDEX = {m: i for i, m in enumerate(POSES)}
TURN = {"X": ((1, 0, 0), (0, 0, -1), (0, 1, 0)), "Z": ((0, -1, 0), (1, 0, 0), (0, 0, 1))}
AFTER = {a: [INDEX[matmul(r, m)] for m in POSES] for a, r in TURN.items()}
ACTIONS = ("PULL", "X", "Z")


def face_towards(pose, world):
    return next(f for f, n in FACES.items() if apply(POSES[pose], n) == world)


class Task:
    """States (pose, object, near); done when D is seen (goal: box1's D only)."""

    def __init__(self, layout, goal):
        self.layout, self.goal = layout, goal
        self.value = functools.lru_cache(maxsize=None)(self._value)
        self.q = functools.lru_cache(maxsize=None)(self._q)

    def seen(self, s):
        pose, obj, near = s
        tags = frozenset(("D%d" % obj) if self.layout[face_towards(pose, w)] == "D" else self.layout[face_towards(pose, w)]
                         for w in (FRONT, TOP))
        return tags, near

    def done(self, s):
        tags, _ = self.seen(s)
        return "D1" in tags or (not self.goal and "D2" in tags)

    @staticmethod
    def step(s, a):
        pose, obj, near = s
        if a == "PULL":
            return pose, obj, 1
        return (AFTER[a][pose], obj, 0) if near else s

    def split(self, belief, a):
        parts = {}
        for s in belief:
            t = self.step(s, a)
            parts.setdefault(self.seen(t), set()).add(t)
        return [frozenset(p) for p in parts.values()]

    def _value(self, belief, depth):
        return min(self.q(belief, a, depth) for a in ACTIONS) if depth else float("inf")

    def _q(self, belief, a, depth):
        cost = 1.0
        for part in self.split(belief, a):
            if not all(self.done(s) for s in part):
                cost += len(part) / len(belief) * self.value(part, depth - 1)
        return cost

    def plans(self, start, states, depth=9):
        """Every plan an optimal policy may run from the true state `start`."""
        out = set()

        def go(belief, s, plan, d):
            if self.done(s):
                out.add(" ".join(plan))
                return
            best = self.value(belief, d)
            for a in ACTIONS:
                if abs(self.q(belief, a, d) - best) < 1e-9:
                    t = self.step(s, a)
                    go(frozenset(self.step(x, a) for x in belief if self.seen(self.step(x, a)) == self.seen(t)), t,
                       plan + [a], d - 1)

        go(frozenset(x for x in states if self.seen(x) == self.seen(start)), start, [], depth)
        return out


def plan_counts(layout):
    """(task, near, plan) -> [starting states where it is optimal, where it is the only optimal plan]."""
    counts = {}
    for goal in (False, True):
        task = Task(layout, goal)
        for near in (0, 1):
            states = [(p, o, near) for p in range(len(POSES)) for o in ((1,) if goal else (1, 2))]
            for s in states:
                if task.done(s):
                    continue
                plans = task.plans(s, states)
                for plan in plans:
                    c = counts.setdefault((goal, near, plan), [0, 0])
                    c[0] += 1
                    c[1] += len(plans) == 1
    return counts


FIGURES = {(False, 0, "PULL X"): "Fig. 4.6", (False, 0, "PULL Z PULL Z"): "Figs. 4.7/5.5",
           (True, 0, "PULL X PULL X"): "Fig. 5.2", (True, 1, "Z PULL Z"): "Fig. 5.3"}


def layouts():
    seen, out = set(), []
    for u in [f for f in FACES if f != "-z"]:
        rest = [f for f in FACES if f not in ("-z", u)]
        for pair in itertools.combinations(rest, 2):
            layout = {"-z": "D", u: "U", **{f: "R" if f in pair else "B" for f in rest}}
            swapped = tuple(sorted((f, {"R": "B", "B": "R"}.get(t, t)) for f, t in layout.items()))
            if swapped not in seen:
                seen.add(tuple(sorted(layout.items())))
                out.append(layout)
    return out


def object_entropy(belief):
    counts = Counter(s[1] for s in belief)
    return -sum(c / len(belief) * math.log2(c / len(belief)) for c in counts.values())


def mi_value(task, belief, a, depth, gamma):
    """V_d(b, a) of core/plan/mi_planner.hpp over a uniform set of states: a's information about
    the object, plus γ times the best next value, in expectation over what a shows."""
    parts = task.split(belief, a)
    v = object_entropy(frozenset(task.step(s, a) for s in belief))
    for part in parts:
        v -= len(part) / len(belief) * object_entropy(part)
        if depth > 1 and object_entropy(part) > 0:
            v += gamma * len(part) / len(belief) * max(mi_value(task, part, b, depth - 1, gamma) for b in ACTIONS)
    return v


def mi_mean_actions(layout, gamma, trials=400, seed=1):
    task, rng, total = Task(layout, False), random.Random(seed), 0
    for _ in range(trials):
        near = rng.randint(0, 1)
        states = [(p, o, near) for p in range(len(POSES)) for o in (1, 2)]
        s = rng.choice(states)
        belief = frozenset(x for x in states if task.seen(x) == task.seen(s))
        actions = 0
        while object_entropy(belief) > 0 and actions < 20:
            scores = {a: mi_value(task, belief, a, 2, gamma) for a in ACTIONS}
            if max(scores.values()) < 1e-9 or max(scores.values()) - min(scores.values()) < 1e-9:
                scores = {a: mi_value(task, belief, a, 3, gamma) for a in ACTIONS}
            best = max(scores.values())
            a = rng.choice([a for a in ACTIONS if scores[a] >= best - 1e-9])
            s = task.step(s, a)
            belief = frozenset(task.step(x, a) for x in belief if task.seen(task.step(x, a)) == task.seen(s))
            actions += 1
        total += actions
    return total / trials


def main(argv):
    if argv == ["--mi"]:
        print("layout (faces: tag) | mi, undiscounted | mi, γ = 0.9   (mean actions until the object is known)")
        for layout in layouts():
            print(" ".join("%s=%s" % (f, layout[f]) for f in FACES) + " | %.2f | %.2f" %
                  (mi_mean_actions(layout, 1.0), mi_mean_actions(layout, 0.9)), flush=True)
        return
    if argv:
        layout = dict(a.split("=") for a in argv)
        for goal in (False, True):
            task = Task(layout, goal)
            for near in (0, 1):
                states = [(p, o, near) for p in range(len(POSES)) for o in ((1,) if goal else (1, 2))]
                plans = Counter(" | ".join(sorted(task.plans(s, states))) for s in states if not task.done(s))
                print(("goal" if goal else "recognise") + (", near" if near else ", far"))
                for plan, n in plans.most_common():
                    print("  %3d  %s" % (n, plan))
        return
    print("layout (faces: tag) | " + " | ".join(FIGURES.values()) + "   (optimal in / only optimal in, starting states)")
    for layout in layouts():
        counts = plan_counts(layout)
        cells = ["%d / %d" % tuple(counts.get(k, (0, 0))) for k in FIGURES]
        print(" ".join("%s=%s" % (f, layout[f]) for f in FACES) + " | " + " | ".join(cells))


if __name__ == "__main__":
    main(sys.argv[1:])
