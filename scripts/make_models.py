#!/usr/bin/env python3
"""Builds the project's own SodaConstructor creatures and writes models/*.xml.

Every creature here is designed from scratch for this project (geometry,
springs, muscle phases and physics parameters are computed below); none is
derived from a third-party model file. The output is SodaConstructor v2 XML
(com.sodaplay.soda.constructor2), the format soda::load_model reads and
soda::export_model writes.

Conventions:
  * y points up and the ground is y = 0: every creature is translated so that
    its lowest mass sits exactly at y = 0 and its leftmost mass at x = 50;
  * every spring's and muscle's restLength is the initial distance between its
    ends, so a creature starts at rest (initial velocities are all zero);
  * muscle phases are in cycles; the muscle length follows
    L(n) = L0 * (1 + A * a * sin(2 pi (s n + phase - wavePhase))).

Usage:  scripts/make_models.py [--out DIR] [--list] [NAME ...]
Standard library only; the output is deterministic (same bytes on every run).
"""

import argparse
import math
import os
import sys

APP_TYPE = "com.sodaplay.soda.constructor2.ConstructorApplication"
TYPE_PREFIX = "com.sodaplay.soda.constructor2.model."


# --------------------------------------------------------------------------
# Building blocks


class Creature:
    """Masses, springs and muscles under construction, plus model parameters."""

    def __init__(self, name, comment, friction, gravity, springyness,
                 wave_amplitude, wave_speed, wave_phase=0.0, direction="forward"):
        self.name = name
        self.comment = comment
        self.friction = friction
        self.gravity = gravity
        self.springyness = springyness
        self.wave_amplitude = wave_amplitude
        self.wave_speed = wave_speed
        self.wave_phase = wave_phase
        self.direction = direction
        self.masses = []   # [x, y]
        self.springs = []  # (a, b)
        self.muscles = []  # (a, b, amplitude, phase)
        self._links = set()

    def mass(self, x, y):
        self.masses.append([float(x), float(y)])
        return len(self.masses) - 1

    def _check(self, a, b):
        if a == b:
            raise ValueError("%s: link from mass %d to itself" % (self.name, a))
        key = (min(a, b), max(a, b))
        if key in self._links:
            raise ValueError("%s: duplicate link %d-%d" % (self.name, a, b))
        self._links.add(key)

    def spring(self, a, b):
        self._check(a, b)
        self.springs.append((a, b))

    def muscle(self, a, b, amplitude, phase):
        self._check(a, b)
        self.muscles.append((a, b, float(amplitude), float(phase) % 1.0))

    def has_link(self, a, b):
        return (min(a, b), max(a, b)) in self._links

    def finish(self, left=50.0):
        """Puts the lowest mass on the ground and the leftmost at x = left,
        rounds positions to 1/1000 px (rest lengths are computed afterwards
        from the rounded positions, so the creature is exactly at rest)."""
        min_x = min(p[0] for p in self.masses)
        min_y = min(p[1] for p in self.masses)
        for p in self.masses:
            p[0] = round(p[0] - min_x + left, 3) + 0.0
            p[1] = round(p[1] - min_y, 3) + 0.0
        return self

    def length(self, a, b):
        (xa, ya), (xb, yb) = self.masses[a], self.masses[b]
        return math.hypot(xa - xb, ya - yb)


def fmt(v):
    """Shortest round-trip text of a double, Java style (55.0, not 55)."""
    s = repr(float(v))
    if s in ("nan", "inf", "-inf"):
        raise ValueError("non-finite value")
    return s


def to_xml(c):
    out = []
    depth = [0]

    def line(s):
        out.append("  " * depth[0] + s)

    def open_(s):
        line(s)
        depth[0] += 1

    def close(s):
        depth[0] -= 1
        line(s)

    def value(name, typ, text):
        open_('<field name="%s">' % name)
        line("<%s>%s</%s>" % (typ, text, typ))
        close("</field>")

    def string(name, text):
        open_('<field name="%s">' % name)
        text = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")
        line("<string>%s</string>" % text if text else "<string />")
        close("</field>")

    def ref(name, index):
        open_('<field name="%s">' % name)
        line('<ref refid="Mass#%d" />' % (index + 1))
        close("</field>")

    def obj(oid, typ):
        open_('<object id="%s" type="%s%s">' % (oid, TYPE_PREFIX, typ))

    xs = [p[0] for p in c.masses]
    ys = [p[1] for p in c.masses]
    width = int(math.ceil(max(xs) + 50))
    height = int(math.ceil(max(ys) + 50))

    line('<?xml version="1.0" encoding="UTF-8"?>')
    open_('<object id="ConstructorApplication#1" type="%s">' % APP_TYPE)
    open_('<field name="model">')
    obj("Model#1", "Model")
    value("autoReverse", "boolean", "true")
    string("comment", c.comment)
    value("friction", "double", fmt(c.friction))
    value("gravity", "double", fmt(c.gravity))
    value("gravityDirection", "int", "1")
    value("height", "int", str(height))
    open_('<field name="metadata">')
    obj("Metadata#1", "Metadata")
    open_('<field name="pairs">')
    line('<list class="java.util.Vector" />')
    close("</field>")
    close("</object>")
    close("</field>")
    string("name", c.name)
    open_('<field name="nodes">')
    open_('<list class="java.util.Vector">')
    for i, (x, y) in enumerate(c.masses):
        obj("Mass#%d" % (i + 1), "Mass")
        value("vx", "double", "0.0")
        value("vy", "double", "0.0")
        value("x", "double", fmt(x))
        value("y", "double", fmt(y))
        close("</object>")
    close("</list>")
    close("</field>")
    open_('<field name="springs">')
    open_('<list class="java.util.Vector">')
    for i, (a, b) in enumerate(c.springs):
        obj("Spring#%d" % (i + 1), "Spring")
        ref("a", a)
        ref("b", b)
        value("restLength", "double", fmt(c.length(a, b)))
        close("</object>")
    for i, (a, b, amp, phase) in enumerate(c.muscles):
        obj("Muscle#%d" % (i + 1), "Muscle")
        ref("a", a)
        value("amplitude", "double", fmt(amp))
        ref("b", b)
        value("phase", "double", fmt(phase))
        value("restLength", "double", fmt(c.length(a, b)))
        close("</object>")
    close("</list>")
    close("</field>")
    value("springyness", "double", fmt(c.springyness))
    value("surfaceFriction", "double", "0.1")
    value("surfaceReflection", "double", "-0.75")
    open_('<field name="wave">')
    obj("Wave#1", "Wave")
    value("amplitude", "double", fmt(c.wave_amplitude))
    string("direction", c.direction)
    value("phase", "double", fmt(c.wave_phase))
    value("speed", "double", fmt(c.wave_speed))
    close("</object>")
    close("</field>")
    value("width", "int", str(width))
    close("</object>")
    close("</field>")
    close("</object>")
    return "\n".join(out) + "\n"


def brace_grid(c, grid, diagonals="both"):
    """Springs along the rows and columns of a 2-D list of mass indices
    (grid[row][col], row 0 at the bottom) plus cell diagonals."""
    rows = len(grid)
    for r in range(rows):
        for k in range(len(grid[r])):
            if k + 1 < len(grid[r]):
                c.spring(grid[r][k], grid[r][k + 1])
            if r + 1 < rows and k < len(grid[r + 1]):
                c.spring(grid[r][k], grid[r + 1][k])
            if r + 1 < rows and k + 1 < len(grid[r]) and k + 1 < len(grid[r + 1]):
                if diagonals in ("both", "up"):
                    c.spring(grid[r][k], grid[r + 1][k + 1])
                if diagonals in ("both", "down"):
                    c.spring(grid[r][k + 1], grid[r + 1][k])


def add_leg(c, hip_back, hip_front, foot_x, amplitude, phase, lag):
    """A foot hanging from two hips by two muscles whose phases differ by
    `lag` cycles, so the foot draws a loop: down and back, then up and forward
    (or the other way round, which reverses the gait)."""
    foot = c.mass(foot_x, 0.0)
    c.muscle(hip_back, foot, amplitude, phase)
    c.muscle(hip_front, foot, amplitude, phase + lag)
    return foot


# --------------------------------------------------------------------------
# The creatures


BUILDERS = []


def creature(fn):
    BUILDERS.append(fn)
    return fn


@creature
def pocket_tripod(base=80.0, height=40.0, lag=0.35, amp=0.4, k=0.3, g=0.05, f=0.05, s=0.03, wa=0.4):
    """Three masses: a stiff base and two muscles to the apex, a third of a
    cycle out of step, so the apex rocks and the feet shuffle forwards."""
    c = Creature("Pocket Tripod", "Three masses and two muscles: the smallest walker here.",
                 f, g, k, wa, s)
    a = c.mass(0, 0)
    b = c.mass(base, 0)
    top = c.mass(base / 2, height)
    c.spring(a, b)
    c.muscle(a, top, amp, 0.0)
    c.muscle(b, top, amp, lag)
    return c


@creature
def inchworm(n=4, seg=25.0, thick=15.0, amp=0.6, dphi=-0.25, k=0.3, g=0.1, f=0.03, s=0.02, wa=0.6):
    """A flat two-row strip whose belly muscles squeeze in a travelling wave."""
    c = Creature("Inchworm", "A flat strip; a squeeze runs along its belly and it creeps.",
                 f, g, k, wa, s)
    bot = [c.mass(i * seg, 0) for i in range(n)]
    top = [c.mass(i * seg, thick) for i in range(n)]
    for i in range(n):
        c.spring(bot[i], top[i])
    for i in range(n - 1):
        c.spring(top[i], top[i + 1])
        c.muscle(bot[i], bot[i + 1], amp, i * dphi)
        c.spring(bot[i], top[i + 1])
        c.spring(top[i], bot[i + 1])
    return c


def legged_box(c, cols, seg, hip_height, row_height, rows=2):
    grid = [[c.mass(i * seg, hip_height + r * row_height) for i in range(cols)] for r in range(rows)]
    brace_grid(c, grid)
    return grid


@creature
def stilt_strider(hips=130.0, seg=50.0, top=45.0, spread=1.5, amp=0.15, lag=0.25, legs=3, lp=0.5,
                  k=0.15, g=0.05, f=0.05, s=0.02, wa=0.4):
    """A small braced box high up on three long legs splayed wide; the springs
    are soft, so the box wobbles and shears as it strides."""
    c = Creature("Stilt Strider", "A little box on three long, splayed, wobbly legs. Soft springs.",
                 f, g, k, wa, s)
    grid = legged_box(c, legs + 1, seg, hips, top)
    bot, tp = grid
    head = c.mass((legs + 1.3) * seg, hips + top + 15)
    c.spring(tp[-1], head)
    c.spring(bot[-1], head)
    for i in range(legs):
        x = (i + 0.5) * seg + (i - (legs - 1) / 2) * spread * seg
        add_leg(c, bot[i], bot[i + 1], x, amp, i * lp, lag)
    return c


@creature
def box_trotter(legs=4, seg=50.0, hips=60.0, top=40.0, amp=0.5, lag=0.25, lp=0.5,
                k=0.45, g=0.1, f=0.03, s=0.008, wa=0.6):
    """A long braced box on four two-muscle legs; legs 1 and 3 step together,
    then 2 and 4 (a trot)."""
    c = Creature("Box Trotter", "A braced box on four legs that trot in pairs.", f, g, k, wa, s)
    bot, tp = legged_box(c, 2 * legs, seg, hips, top)
    for i in range(legs):
        add_leg(c, bot[2 * i], bot[2 * i + 1], (2 * i + 0.5) * seg, amp, i * lp, lag)
    return c


@creature
def caterpillar(cols=20, seg=20.0, hips=35.0, row=20.0, amp=0.7, lag=-0.25, lp=-0.25,
                k=0.45, g=0.05, f=0.03, s=0.01, wa=0.4):
    """A long two-row body on ten pairs of stubby legs, the steps running in a
    wave from tail to head."""
    c = Creature("Caterpillar", "Long body, ten legs; a wave of steps runs along it.", f, g, k, wa, s)
    bot, tp = legged_box(c, cols, seg, hips, row)
    head = c.mass((cols - 1) * seg + seg * 0.8, hips + row)
    c.spring(bot[-1], head)
    c.spring(tp[-1], head)
    for i in range(0, cols - 1, 2):
        add_leg(c, bot[i], bot[i + 1], (i + 0.5) * seg, amp, (i // 2) * lp, lag)
    return c


@creature
def bulldozer(cols=16, rows=6, seg=25.0, row=18.0, hips=20.0, blade=4, amp=0.4, lag=0.25, lp=-0.25,
              k=0.4, g=0.05, f=0.02, s=0.015, wa=0.9):
    """A dense braced block on eight short legs with a sloping plough at the
    front: slow, stiff and heavy."""
    c = Creature("Bulldozer", "A heavy braced block on eight short legs, plough first; slow, but hard to shift.",
                 f, g, k, wa, s)
    grid = legged_box(c, cols, seg, hips, row, rows)
    # the plough: a blade raked back from a low leading edge, in front of the
    # first column (it walks to the left, plough first)
    front = [grid[r][0] for r in range(rows)]
    prev = None
    for j in range(blade):
        r = j * (rows - 1) // max(1, blade - 1)
        y = hips * 0.4 + (c.masses[front[r]][1] - hips * 0.4) * j / max(1, blade - 1)
        m = c.mass(-seg * 0.6 * (blade - j), y)
        for rr in (r - 1, r, r + 1):
            if 0 <= rr < rows:
                c.spring(m, front[rr])
        if prev is not None:
            c.spring(prev, m)
        prev = m
    for i in range(0, cols - 1, 2):
        add_leg(c, grid[0][i], grid[0][i + 1], (i + 0.5) * seg, amp, (i // 2) * lp, lag)
    return c


@creature
def crab_scuttler(cols=8, seg=28.0, hips=22.0, dome=35.0, claw=20.0, amp=0.5, lag=0.25, lp=0.5,
                  k=0.45, g=0.05, f=0.02, s=0.006, wa=0.8):
    """A low domed shell on four short legs, with a pincer held out in front."""
    c = Creature("Crab Scuttler", "A low shell with a pincer out front; it scuttles to the left.",
                 f, g, k, wa, s)
    bot = [c.mass(i * seg, hips) for i in range(cols)]
    top = [c.mass(i * seg, hips + 10 + dome * math.sin(math.pi * (i + 0.5) / cols))
           for i in range(cols)]
    brace_grid(c, [bot, top])
    # the pincer, pointing left (the way it walks): two jaws on a stalk
    stalk = c.mass(-claw * 0.7, hips + 14)
    c.spring(stalk, bot[0])
    c.spring(stalk, top[0])
    c.spring(stalk, bot[1])
    jaw_top = c.mass(-claw * 1.3, hips + 24)
    jaw_bot = c.mass(-claw * 1.3, hips + 2)
    for j in (jaw_top, jaw_bot):
        c.spring(j, stalk)
        c.spring(j, bot[0])
    for i in range(0, cols - 1, 2):
        add_leg(c, bot[i], bot[i + 1], (i + 0.5) * seg, amp, (i // 2) * lp, lag)
    return c


@creature
def big_wheel(n=16, radius=70.0, inner=8, inner_radius=28.0, amp=0.5, sense=-1,
              k=0.35, g=0.2, f=0.02, s=0.0015, wa=0.9):
    """A two-ring wheel: a stiff hub disc and a rim, joined by muscles whose
    phase goes once round the wheel."""
    c = Creature("Big Wheel", "A rim on a stiff hub; a bulge runs round and it rolls.",
                 f, g, k, wa, s)
    hub = c.mass(0, radius)

    def ring(count, r):
        return [c.mass(r * math.sin(2 * math.pi * i / count), radius - r * math.cos(2 * math.pi * i / count))
                for i in range(count)]

    rim = ring(n, radius)
    core = ring(inner, inner_radius)
    for i in range(n):
        c.spring(rim[i], rim[(i + 1) % n])
        c.spring(rim[i], rim[(i + 2) % n])
    for j in range(inner):
        c.spring(hub, core[j])
        c.spring(core[j], core[(j + 1) % inner])
        c.spring(core[j], core[(j + 2) % inner])
    per = n // inner
    for i in range(n):
        j = i // per
        c.muscle(core[j], rim[i], amp, sense * i / n)
        c.muscle(core[(j + 1) % inner], rim[i], amp, sense * i / n + 0.1)
    return c


@creature
def jelly_blob(cols=7, rows=4, seg=24.0, row=20.0, amp=0.8, dphi=-0.25, wobble=0.3,
               k=0.12, g=0.05, f=0.04, s=0.015, wa=0.7):
    """A soft dome: a braced grid rounded on top, very low springyness; the
    sole squeezes in a travelling wave and the middle wobbles."""
    c = Creature("Jelly Blob", "A soft wobbling dome. Very low springyness: it squashes and creeps.",
                 f, g, k, wa, s)
    grid = []
    for r in range(rows):
        line = []
        for i in range(cols):
            bulge = math.sin(math.pi * (i + 0.5) / cols)
            # upper rows are pulled in a little at the sides, like a pudding
            x = i * seg + (0 if r == 0 else (0.5 - i / (cols - 1)) * r * 4)
            line.append(c.mass(x, r * row * (0.3 + 0.9 * bulge)))
        grid.append(line)
    for r in range(rows):
        for i in range(cols):
            if i + 1 < cols:
                if r == 0:
                    c.muscle(grid[r][i], grid[r][i + 1], amp, i * dphi)
                else:
                    c.spring(grid[r][i], grid[r][i + 1])
            if r + 1 < rows:
                if 0 < i < cols - 1:
                    c.muscle(grid[r][i], grid[r + 1][i], amp * wobble, i * dphi + 0.25)
                else:
                    c.spring(grid[r][i], grid[r + 1][i])
                if i + 1 < cols:
                    c.spring(grid[r][i], grid[r + 1][i + 1])
                    c.spring(grid[r][i + 1], grid[r + 1][i])
    return c


@creature
def tumbling_cube(side=50.0, amp=0.8, sense=-1, k=0.3, g=0.3, f=0.04, s=0.015, wa=1.0):
    """A square with a centre mass; the four half-diagonals are muscles a
    quarter cycle apart, so it heaves itself over from face to face."""
    c = Creature("Tumbling Cube", "A square that flops over and over, face to face.", f, g, k, wa, s)
    corners = [c.mass(0, 0), c.mass(side, 0), c.mass(side, side), c.mass(0, side)]
    centre = c.mass(side / 2, side / 2)
    for i in range(4):
        c.spring(corners[i], corners[(i + 1) % 4])
    for i in range(4):
        c.muscle(centre, corners[i], amp, sense * i / 4)
    return c


@creature
def belly_bumper(n=12, radius=35.0, legs_height=22.0, amp=0.3, lag=0.2, k=0.25, g=0.05, f=0.05,
                 s=0.02, wa=0.4):
    """A round, rigid belly on two short legs, with a little head on top: a
    wrestler who leads with the stomach."""
    c = Creature("Belly Bumper", "A big round belly on two stumpy legs. Leads with the stomach.",
                 f, g, k, wa, s)
    cy = legs_height + radius
    hub = c.mass(0, cy)
    rim = [c.mass(radius * math.sin(2 * math.pi * i / n), cy - radius * math.cos(2 * math.pi * i / n))
           for i in range(n)]
    for i in range(n):
        c.spring(rim[i], rim[(i + 1) % n])
        c.spring(hub, rim[i])
    # legs under the belly, hung from the rim either side of its lowest mass
    for j, (h1, h2) in enumerate(((rim[n - 2], rim[n - 1]), (rim[1], rim[2]))):
        foot_x = (c.masses[h1][0] + c.masses[h2][0]) / 2
        add_leg(c, h1, h2, foot_x, amp, 0.5 * j, lag)
    top = rim[n // 2]
    head = c.mass(0, cy + radius + 18)
    c.spring(head, top)
    c.spring(head, rim[n // 2 - 1])
    c.spring(head, rim[n // 2 + 1])
    return c


@creature
def swaying_tower(rows=7, width=40.0, row=24.0, amp=0.3, dphi=-0.1, k=0.2, g=0.05, f=0.04,
                  s=0.01, wa=0.4):
    """A tall, soft tower whose cross braces are muscles: it sways like a reed,
    a wave running up it, but its feet stay put. It does not walk: the ladder's
    immovable (and easily pushed) post."""
    c = Creature("Swaying Tower", "A tall floppy tower that sways like a reed and stays put.",
                 f, g, k, wa, s)
    left = [c.mass(0, r * row) for r in range(rows + 1)]
    right = [c.mass(width, r * row) for r in range(rows + 1)]
    for r in range(rows + 1):
        c.spring(left[r], right[r])
    for r in range(rows):
        c.spring(left[r], left[r + 1])
        c.spring(right[r], right[r + 1])
        c.muscle(left[r], right[r + 1], amp, r * dphi)
        c.muscle(right[r], left[r + 1], amp, r * dphi + 0.5)
    return c


@creature
def hoop_roller(n=12, radius=50.0, amp=0.5, sense=-1, k=0.4, g=0.3, f=0.02, s=0.002, wa=0.9):
    """A hub and a rim of n masses; every spoke is a muscle and the phase goes
    once round the rim, so a bulge travels round it and the hoop rolls after it."""
    c = Creature("Hoop Roller", "A twelve-spoke hoop; a bulge runs round the rim and it rolls.",
                 f, g, k, wa, s)
    hub = c.mass(0, radius)
    rim = [c.mass(radius * math.sin(2 * math.pi * i / n), radius - radius * math.cos(2 * math.pi * i / n))
           for i in range(n)]
    for i in range(n):
        c.spring(rim[i], rim[(i + 1) % n])
        c.spring(rim[i], rim[(i + 2) % n])
    for i in range(n):
        c.muscle(hub, rim[i], amp, sense * i / n)
    return c


def check(fname, c):
    """The promises models/README.md makes, and soda::default_limits."""
    ys = [p[1] for p in c.masses]
    problems = []
    if min(ys) != 0.0:
        problems.append("lowest mass at y = %r, not 0" % min(ys))
    if any(abs(v) > 5000 for p in c.masses for v in p):
        problems.append("a coordinate beyond 5000")
    if len(c.masses) > 400 or len(c.springs) + len(c.muscles) > 1200:
        problems.append("too many masses or links")
    if not c.muscles:
        problems.append("no muscles")
    for a, b in c.springs + [(m[0], m[1]) for m in c.muscles]:
        if c.length(a, b) == 0:
            problems.append("zero-length link %d-%d" % (a, b))
    if not (0 <= c.friction <= 1 and 0 <= c.springyness <= 10 and abs(c.gravity) <= 10
            and abs(c.wave_speed) <= 1 and abs(c.wave_amplitude) <= 10):
        problems.append("a parameter outside the limits")
    if problems:
        raise SystemExit("%s: %s" % (fname, "; ".join(problems)))


def run(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    here = os.path.dirname(os.path.abspath(__file__))
    p.add_argument("--out", default=os.path.join(here, "..", "models"))
    p.add_argument("--list", action="store_true", help="print the creatures and exit")
    p.add_argument("names", nargs="*")
    args = p.parse_args(argv)
    built = [(fn.__name__, fn().finish()) for fn in BUILDERS]
    for fname, c in built:
        check(fname, c)
    if args.list:
        for fname, c in built:
            print("%-20s %3d masses %3d springs %3d muscles  %s" % (
                fname, len(c.masses), len(c.springs), len(c.muscles), c.name))
        return 0
    os.makedirs(args.out, exist_ok=True)
    for fname, c in built:
        if args.names and fname not in args.names:
            continue
        with open(os.path.join(args.out, fname + ".xml"), "w", newline="\n") as f:
            f.write(to_xml(c))
    return 0


if __name__ == "__main__":
    sys.exit(run())
