#!/usr/bin/env python3
"""An example breeder for `sodasumo evolve --breeder` (protocol: docs/evolve.md).

Reads one generation as JSON lines on stdin, writes the next as JSON lines
{"xml": ...} on stdout, as many as the population. It keeps the two best,
fills the rest by tournaments of three with the engine's seeded operators
(sodasumo.crossover, sodasumo.mutate), and adds an edit of its own with NumPy:
now and then it scales every muscle's amplitude. Every random choice comes from
the generation's "seed", so a run is as reproducible as the built-in breeder.

    sodasumo evolve models/inchworm.xml --opponents models --out run \\
        --breeder "python3 python/examples/breeder.py"
"""
import json
import random
import sys

import numpy as np

import sodasumo

ELITES = 2
TOURNAMENT = 3
CROSSOVER_RATE = 0.3


def main():
    lines = [json.loads(line) for line in sys.stdin if line.strip()]
    header, individuals = lines[0], [l for l in lines if l["type"] == "individual"]
    assert header["type"] == "generation" and lines[-1]["type"] == "end"
    rng = random.Random(header["seed"])
    pop = [(ind["fitness"], ind["index"], sodasumo.load(ind["xml"])) for ind in individuals]
    ranked = sorted(pop, key=lambda p: (-p[0], p[1]))

    def pick():
        return max(rng.sample(pop, min(TOURNAMENT, len(pop))), key=lambda p: (p[0], -p[1]))[2]

    children = [m for _, _, m in ranked[:ELITES]]
    while len(children) < len(pop):
        child = pick()
        if rng.random() < CROSSOVER_RATE:
            child = sodasumo.crossover(child, pick(), rng.getrandbits(64)).child
        child = sodasumo.mutate(child, rng.getrandbits(64)).child
        if rng.random() < 0.2 and len(child.muscles):
            muscles = child.muscles
            muscles[:, 3] = np.clip(muscles[:, 3] * rng.uniform(0.8, 1.25), -1, 1)
            child.muscles = muscles
        try:
            child.check()
        except sodasumo.LoadError:
            child = pick()
        children.append(child)
    for c in children:
        print(json.dumps({"xml": c.to_xml()}))


if __name__ == "__main__":
    main()
