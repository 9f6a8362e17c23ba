#!/usr/bin/env python3
"""Draws docs/images/decay-<name>.png, one plot of f(r) per decay function, from what the
sculptor itself computes: a headless replay deforms a flat grid with every function (apex at the
centre, A = (0, 0, 1), the whole grid selected), saves the mesh after each, and each vertex's
height is then f at its normalised distance from the apex (docs/sculpting.md §1.5). Plain
Python: the PNG is written with zlib, so the same program gives the same bytes everywhere.

Usage: decay_plots.py --program ballmouse-sculpt --out FOLDER"""
import argparse
import math
import pathlib
import struct
import subprocess
import sys
import tempfile
import zlib

# The names of host/sculpt/falloff.cpp, in the order of docs/sculpting.md §3.1.
FALLOFFS = ["bell", "cusp", "single", "box", "sine", "wave", "alps", "smooth", "sphere", "root",
            "inverse-square", "sharp", "linear", "constant"]
SEGMENTS = 200  # a grid of (SEGMENTS + 1)^2 vertices from -1 to 1
APEX = (SEGMENTS // 2) * (SEGMENTS + 1) + SEGMENTS // 2  # the centre vertex

WIDTH, HEIGHT = 320, 200
LEFT, RIGHT, TOP, BOTTOM = 34, 12, 12, 26  # margins around the plot area
WHITE, GRID, AXIS, CURVE = (255, 255, 255), (215, 215, 215), (90, 90, 90), (200, 60, 30)

# A 3 x 5 pixel font for the tick labels.
GLYPHS = {
    "0": ["111", "101", "101", "101", "111"],
    "1": ["010", "110", "010", "010", "111"],
    "2": ["111", "001", "111", "100", "111"],
    "5": ["111", "100", "111", "001", "111"],
    "7": ["111", "001", "010", "010", "010"],
    ".": ["000", "000", "000", "000", "010"],
}
TICKS = [(0.0, "0"), (0.25, ".25"), (0.5, ".5"), (0.75, ".75"), (1.0, "1")]


def replay_log(folder):
    """The session log: for each function, a deformation saved as text OBJ, then undone."""
    lines = ['{"ev":"cmd","name":"primitive","shape":"grid","segments":%d}' % SEGMENTS,
             '{"ev":"cmd","name":"select-all","element":"vertex"}']
    for name in FALLOFFS:
        lines += ['{"ev":"cmd","name":"falloff","falloff":"%s"}' % name,
                  '{"ev":"cmd","name":"deform","apex":%d,"offset":[0,0,1]}' % APEX,
                  '{"ev":"cmd","name":"save","path":"%s.obj"}' % name,
                  '{"ev":"cmd","name":"undo"}']
    log = folder / "decay.jsonl"
    log.write_text("\n".join(lines) + "\n")
    return log


def read_vertices(path):
    return [tuple(float(x) for x in line.split()[1:4])
            for line in path.read_text().splitlines() if line.startswith("v ")]


def curves(program):
    """{name: [(r, f), ...]} sorted by r, as the program deformed the grid."""
    with tempfile.TemporaryDirectory(prefix="ballmouse-decay-") as scratch:
        folder = pathlib.Path(scratch)
        log = replay_log(folder)
        result = subprocess.run([program, "--headless", "--replay", str(log)], capture_output=True,
                                text=True, env={"PATH": "/usr/bin:/bin", "HOME": scratch})
        if result.returncode != 0:
            raise RuntimeError(f"{program} failed (exit {result.returncode}): {result.stderr}")
        found = {}
        for name in FALLOFFS:
            vertices = read_vertices(folder / f"{name}.obj")
            apex = vertices[APEX]
            distances = [math.hypot(x - apex[0], y - apex[1]) for x, y, _ in vertices]
            reach = max(distances)
            found[name] = sorted((d / reach, z) for d, (_, _, z) in zip(distances, vertices))
    return found


class Canvas:
    def __init__(self):
        self.rows = [[WHITE] * WIDTH for _ in range(HEIGHT)]

    def dot(self, x, y, colour, size=1):
        for dy in range(size):
            for dx in range(size):
                if 0 <= x + dx < WIDTH and 0 <= y + dy < HEIGHT:
                    self.rows[y + dy][x + dx] = colour

    def line(self, x0, y0, x1, y1, colour, size=1):
        steps = max(abs(x1 - x0), abs(y1 - y0), 1)
        for i in range(steps + 1):
            self.dot(round(x0 + (x1 - x0) * i / steps), round(y0 + (y1 - y0) * i / steps), colour,
                     size)

    def text(self, x, y, label, colour):
        for glyph in label:
            for row, bits in enumerate(GLYPHS[glyph]):
                for column, bit in enumerate(bits):
                    if bit == "1":
                        self.dot(x + 2 * column, y + 2 * row, colour, 2)
            x += 8

    def png(self):
        raw = b"".join(b"\0" + bytes(channel for pixel in row for channel in pixel)
                       for row in self.rows)

        def chunk(kind, data):
            body = kind + data
            return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

        header = struct.pack(">IIBBBBB", WIDTH, HEIGHT, 8, 2, 0, 0, 0)
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def plot(points):
    canvas = Canvas()
    span_x, span_y = WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM

    def at(r, f):
        return LEFT + round(r * span_x), TOP + round((1.0 - f) * span_y)

    for value, label in TICKS:
        x, _ = at(value, 0.0)
        _, y = at(0.0, value)
        canvas.line(x, TOP, x, TOP + span_y, GRID)
        canvas.line(LEFT, y, LEFT + span_x, y, GRID)
        canvas.text(x - 4 * len(label) + 1, TOP + span_y + 8, label, AXIS)
        canvas.text(LEFT - 8 * len(label) - 4, y - 5, label, AXIS)
    canvas.line(LEFT, TOP, LEFT, TOP + span_y, AXIS)
    canvas.line(LEFT, TOP + span_y, LEFT + span_x, TOP + span_y, AXIS)
    previous = None
    for r, f in points:
        here = at(r, f)
        if previous is not None:
            canvas.line(*previous, *here, CURVE, 2)
        previous = here
    return canvas.png()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--program", required=True, help="the ballmouse-sculpt program")
    parser.add_argument("--out", required=True, help="folder for decay-<name>.png")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        found = curves(args.program)
    except (OSError, RuntimeError) as error:
        print(f"decay_plots.py: {error}", file=sys.stderr)
        return 1
    for name, points in found.items():
        (out / f"decay-{name}.png").write_bytes(plot(points))
    print(f"wrote {len(found)} plots to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
