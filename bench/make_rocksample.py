#!/usr/bin/env python3
"""Writes RockSample[n,k] (Smith & Simmons 2004) as a flat Cassandra .pomdp file, the way the
shared RockSample files define it, for benchmarks larger than the shared ones:

  bench/make_rocksample.py N K [--seed S] [--rocks X,Y ...] [--start X,Y] [--out FILE]

- An N x N grid; the rover starts at (0, N // 2) (or --start); K rocks at distinct cells drawn
  with the seed (or --rocks), each good or bad with probability 1/2.
- States: index ((x * N + y) << K) | rock bits (rock 0 the highest bit), then one terminal state.
- Actions amn ame ams amw (north is +y, east +x), ac0 .. ac{K-1} (check a rock), as (sample).
- Moving east off the grid ends the episode with +10; moving off another edge, or sampling where
  there is no rock, ends it with -100 (as the shared files do). Sampling a good rock gives +10 and
  makes it bad; a bad rock gives -10.
- Checking rock i from distance d reads its value correctly with probability (1 + e^-d) / 2; every
  other action reads "ogood". Discount 0.95.

`--rocks 3,1 2,1 1,3 1,0 --start 0,2` with N = K = 4 gives the shared RockSample_4_4.pomdp
(tests/bench/make_rocksample_test.cpp compares the two models).
"""
import argparse
import math
import random
import sys


def cell(text):
    x, y = text.split(",")
    return int(x), int(y)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("n", type=int, help="grid size")
    p.add_argument("k", type=int, help="number of rocks")
    p.add_argument("--seed", type=int, default=1, help="rock positions are drawn with this seed (default 1)")
    p.add_argument("--rocks", type=cell, nargs="+", metavar="X,Y", help="rock positions instead of drawn ones")
    p.add_argument("--start", type=cell, metavar="X,Y", help="the rover's start (default 0,N//2)")
    p.add_argument("--out", help="the file to write (default stdout)")
    a = p.parse_args()
    n, k = a.n, a.k
    if n < 1 or k < 0 or k > n * n:
        p.error(f"need N >= 1 and 0 <= K <= N*N, got N={n}, K={k}")
    if k > 16:
        p.error(f"K={k}: more than 16 rocks makes more than {n * n} x 65536 states")
    rocks = a.rocks
    if rocks is None:
        rocks = random.Random(a.seed).sample([(x, y) for x in range(n) for y in range(n)], k)
    if len(rocks) != k or len(set(rocks)) != k or any(not (0 <= x < n and 0 <= y < n) for x, y in rocks):
        p.error(f"--rocks: need {k} distinct cells inside the {n} x {n} grid")
    start = a.start or (0, n // 2)
    if not (0 <= start[0] < n and 0 <= start[1] < n):
        p.error(f"--start {start}: outside the grid")

    combos = 1 << k
    terminal = n * n * combos

    def state(x, y, bits):
        return ((x * n + y) << k) | bits

    def bit(i):  # rock i's bit: rock 0 the highest
        return 1 << (k - 1 - i)

    rock_at = {r: i for i, r in enumerate(rocks)}
    moves = {"amn": (0, 1), "ame": (1, 0), "ams": (0, -1), "amw": (-1, 0)}

    def write_per_state(lines_of):
        """Writes lines_of(s, x, y, bits, rock, reach) for every non-terminal state, a cell at a
        time: rock is the cell's rock (or None), reach the cell each move leads to (None off
        the grid)."""
        for x in range(n):
            for y in range(n):
                reach = [(name, (x + dx, y + dy) if 0 <= x + dx < n and 0 <= y + dy < n else None)
                         for name, (dx, dy) in moves.items()]
                rock = rock_at.get((x, y))
                w("".join(line for bits in range(combos)
                          for line in lines_of(state(x, y, bits), x, y, bits, rock, reach)))

    checks = [f"ac{i}" for i in range(k)]
    out = open(a.out, "w") if a.out else sys.stdout
    w = out.write
    w(f"# RockSample[{n},{k}], written by bench/make_rocksample.py {n} {k}"
      + (f" --seed {a.seed}" if a.rocks is None else "") + "\n")
    w(f"# state = ((x * {n} + y) << {k}) | rock bits (rock 0 the highest bit); state {terminal} is terminal\n")
    w(f"# initial position is: ({start[0]}, {start[1]})\n")
    w("# rock positions are: " + " ".join(f"({x},{y})" for x, y in rocks) + "\n\n")
    w("discount: 0.95\nvalues: reward\n")
    w(f"states: {terminal + 1}\n")
    w("actions: amn ame ams amw " + " ".join(checks) + " as\n")
    w("observations: ogood obad\n\n")
    first = state(start[0], start[1], 0)
    w(f"start include: {' '.join(str(s) for s in range(first, first + combos))}\n\n")

    # Transitions: checks stay; the terminal state stays under every action.
    for c in checks:
        w(f"T: {c}\nidentity\n")

    def transitions(s, x, y, bits, rock, reach):
        for name, cell in reach:
            yield f"T: {name} : {s} : {state(*cell, bits) if cell else terminal} 1\n"
        yield f"T: as : {s} : {state(x, y, bits & ~bit(rock)) if rock is not None else terminal} 1\n"

    write_per_state(transitions)
    w(f"T: * : {terminal} : {terminal} 1\n\n")

    # Observations: ogood but for checks, whose reading is right with probability (1 + e^-d) / 2.
    w("O: * : * : ogood 1\n")
    lines = []
    for x in range(n):
        for y in range(n):
            for i, (rx, ry) in enumerate(rocks):
                right = (1 + math.exp(-math.hypot(x - rx, y - ry))) / 2
                for bits in range(combos):
                    good = bits & bit(i)
                    s = state(x, y, bits)
                    lines.append(f"O: ac{i} : {s} : ogood {right if good else 1 - right:.6f}\n")
                    lines.append(f"O: ac{i} : {s} : obad {1 - right if good else right:.6f}\n")
            w("".join(lines))
            lines.clear()
    w(f"O: * : {terminal} : ogood 1\nO: * : {terminal} : obad 0\n\n")

    # Rewards.
    def rewards(s, x, y, bits, rock, reach):
        for name, cell in reach:
            if cell is None:
                yield f"R: {name} : {s} : * : * {10 if name == 'ame' else -100}\n"
        yield f"R: as : {s} : * : * {-100 if rock is None else (10 if bits & bit(rock) else -10)}\n"

    write_per_state(rewards)
    if out is not sys.stdout:
        out.close()


if __name__ == "__main__":
    main()
