#!/usr/bin/env python3
"""Writes penguin.jsonl, the session `ballmouse-sculpt --demo` plays: a penguin sculpted from a
sphere as in figure 2 of the ball-and-mouse paper, one hand turning the object (motion events)
while the other selects and pinches it with the mouse.

Regenerate after changing it:  python3 host/app/demo/make_penguin.py

The script knows the view the way the user knows it from the screen: it keeps the turn and the
place the motion events have given the object (the centre of rotation stays at the model's
origin), so that it can aim the mouse at points of the model and drag by lengths of it. It does
not know the deformed surface: the points it aims at are where the figure is at that moment,
found by looking at it.
"""

import json
import math
import pathlib

WIDTH, HEIGHT = 1280, 720
EYE_DISTANCE = 3.5  # the camera of a new document (transform_chain.h)
HALF_FOV_TAN = math.tan(math.radians(20.0))
ROTATION_GAIN = 1.0 / 4096.0  # radians per count (apply_motion.h)
TRANSLATION_GAIN = 1.0 / 4096.0  # per count, times the distance to the centre of rotation
MOTION_RATE = 40.0  # motion events per second while the ball is turned
MOUSE_RATE = 50.0  # mouse events per second while the mouse moves
HEAD_PULL = 1.15  # how far the top of the sphere is pulled up into a head
# Where the right eye is on the head, as it stands after the pull, and how big and deep.
EYE, EYE_RADIUS, EYE_DEPTH = [0.5, 1.5, 0.3], 0.15, 0.1
# The back of the neck, pressed in toward the front.
NAPE, NAPE_RADIUS, NAPE_DEPTH = [0.0, 1.05, -0.8], 0.45, 0.25


def rotation(vector):
    """The right-handed rotation by the angle |vector| about it, as rows."""
    angle = math.sqrt(sum(c * c for c in vector))
    if angle == 0.0:
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    x, y, z = (c / angle for c in vector)
    c, s = math.cos(angle), math.sin(angle)
    k = 1.0 - c
    return [
        [c + x * x * k, x * y * k - z * s, x * z * k + y * s],
        [y * x * k + z * s, c + y * y * k, y * z * k - x * s],
        [z * x * k - y * s, z * y * k + x * s, c + z * z * k],
    ]


def multiply(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(m):
    return [list(row) for row in zip(*m)]


def ease(u):
    """Starts and stops smoothly, as a hand does."""
    return 0.5 - 0.5 * math.cos(math.pi * u)


class Log:
    """The session log being written, with the time and what the screen shows."""

    def __init__(self):
        self.lines = []
        self.time = 0.0
        self.orientation = rotation([0.0, 0.0, 0.0])  # N's rotation part
        self.centre = [0.0, 0.0, -EYE_DISTANCE]  # the centre of rotation, eye coordinates
        self.cursor = (WIDTH / 2, HEIGHT / 2)
        self.apex = None  # where the apex of the running deformation is
        self.pinching = False

    def event(self, ev, **fields):
        line = {"t": round(self.time, 3), "ev": ev}
        line.update(fields)
        self.lines.append(json.dumps(line, separators=(",", ":")))

    def command(self, name, **arguments):
        self.time += 0.25  # the hand goes to the tool palette
        self.event("cmd", name=name, **arguments)

    def pause(self, seconds):
        self.time += seconds

    def turn(self, axis, degrees, seconds):
        """Twists the ball about an eye axis, speeding up and slowing down smoothly."""
        steps = max(1, round(seconds * MOTION_RATE))
        total = [c * math.radians(degrees) / ROTATION_GAIN for c in axis]
        sent = [0, 0, 0]
        for k in range(1, steps + 1):
            self.time += seconds / steps
            wanted = [round(c * ease(k / steps)) for c in total]
            counts = [w - s for w, s in zip(wanted, sent)]
            sent = wanted
            self.event("motion", axes=[0, 0, 0] + counts)
            self.orientation = multiply(rotation([c * ROTATION_GAIN for c in counts]),
                                        self.orientation)

    def move(self, by, seconds):
        """Pushes the ball: moves the object by `by` (eye coordinates), smoothly."""
        steps = max(1, round(seconds * MOTION_RATE))
        for k in range(1, steps + 1):
            self.time += seconds / steps
            scale = TRANSLATION_GAIN * math.sqrt(sum(c * c for c in self.centre))
            step = ease(k / steps) - ease((k - 1) / steps)
            counts = [round(c * step / scale) for c in by]
            self.event("motion", axes=counts + [0, 0, 0])
            self.centre = [c + n * scale for c, n in zip(self.centre, counts)]

    def spin(self, model_axis, degrees, seconds):
        """Turns the object about one of its own axes, wherever that axis points now."""
        self.turn(apply(self.orientation, model_axis), degrees, seconds)

    def move_mouse(self, to, seconds):
        steps = max(1, round(seconds * MOUSE_RATE))
        start = self.cursor
        for k in range(1, steps + 1):
            self.time += seconds / steps
            u = ease(k / steps)
            x = start[0] + (to[0] - start[0]) * u
            y = start[1] + (to[1] - start[1]) * u
            if self.pinching:
                # The pinch: the apex follows the cursor at its own depth.
                scale = self.pixels_per_unit(self.apex)
                shift = apply(transpose(self.orientation),
                              [(x - self.cursor[0]) / scale, (self.cursor[1] - y) / scale, 0.0])
                self.apex = [a + d for a, d in zip(self.apex, shift)]
            self.cursor = (x, y)
            self.event("mouse", x=round(x, 2), y=round(y, 2))

    def pull(self, right, down, seconds):
        """Drags the pinched apex by model units across and down the screen."""
        scale = self.pixels_per_unit(self.apex)
        self.move_mouse((self.cursor[0] + right * scale, self.cursor[1] + down * scale), seconds)

    def press(self, button="left"):
        self.event("press", button=button)

    def release(self, button="left"):
        self.event("release", button=button)
        self.pinching = False

    def pinch(self, apex=None):
        """Presses with the deform tool; apex: where the vertex under the cursor is (model
        coordinates), when the press starts a deformation."""
        self.press()
        self.pinching = True
        if apex:
            self.apex = list(apex)

    def commit(self):
        self.command("commit")
        self.apex = None

    def eye(self, point):
        return [a + c for a, c in zip(apply(self.orientation, point), self.centre)]

    def screen(self, point):
        """Where a model point is shown now, in window pixels."""
        x, y, _ = self.eye(point)
        scale = self.pixels_per_unit(point)
        return (WIDTH / 2 + x * scale, HEIGHT / 2 - y * scale)

    def pixels_per_unit(self, point):
        """How many pixels a model unit in the screen plane covers at the point's depth."""
        return HEIGHT / 2 / (-self.eye(point)[2] * HALF_FOV_TAN)

    def write(self, path):
        path.write_text("\n".join(self.lines) + "\n")


def start(log):
    log.event("viewport", w=WIDTH, h=HEIGHT)
    log.command("primitive", shape="icosphere", frequency=20)
    # A penguin is the same on its left and right: the mirror across x makes every deformation
    # on both sides.
    log.command("mirror", axis="x")
    log.pause(0.5)
    # A first look around: the ball turns the sphere this way and that.
    log.turn([0, 1, 0], 35, 0.9)
    log.turn([0, 1, 0], -35, 0.9)
    log.pause(0.3)


def pull_up_the_head(log):
    """Selects the upper part while the object spins, then pulls the top up into a head."""
    # Pushed back and down, so that the figure the sphere becomes stays in view, and a large
    # deformation takes a short drag.
    log.move([0.0, -0.45, -1.9], 1.5)
    log.command("tool", tool="select")
    log.turn([1, 0, 0], 25, 0.8)  # the top toward the user
    # A cursor disc from the top down to the rim of the head, held while the figure turns once
    # about its own up axis: everything that passes under it joins, the back as well.
    top = [0.0, 1.0, 0.0]
    rim = [0.0, -0.3, math.sqrt(1.0 - 0.3 * 0.3)]
    top_y, rim_y = log.screen(top)[1], log.screen(rim)[1]
    log.command("sweep", radius=round((rim_y - top_y) / 2))
    log.move_mouse((WIDTH / 2, (top_y + rim_y) / 2), 0.5)
    log.press()
    log.spin([0, 1, 0], 360, 4.0)
    log.release()
    log.pause(0.4)
    log.command("falloff", falloff="bell")
    log.command("tool", tool="deform")
    log.move_mouse(log.screen(top), 0.6)
    log.pinch(apex=top)
    log.pull(0, -HEAD_PULL, 1.2)
    log.release()
    # The drag followed the tilted screen: seen from the side, the head leans back. Turning the
    # figure and dragging again adds to the same deformation.
    log.turn([1, 0, 0], -25, 0.8)
    log.turn([0, 1, 0], 90, 1.2)  # the figure faces right
    log.pinch()
    log.pull(-log.apex[2], 0, 0.8)
    log.release()
    log.pause(0.3)
    log.commit()
    log.turn([0, 1, 0], -90, 1.2)


def on_sphere(x, y, z):
    """The point of the starting sphere in that direction."""
    length = math.sqrt(x * x + y * y + z * z)
    return [x / length, y / length, z / length]


def select_disc(log, centre, radius):
    """A tap with the select tool: the cursor disc at the point selects what it covers, radius
    in model units."""
    log.command("sweep", radius=round(radius * log.pixels_per_unit(centre)))
    log.move_mouse(log.screen(centre), 0.6)
    log.press()
    log.pause(0.2)
    log.release()
    log.pause(0.3)


def select_and_pinch(log, point, radius, falloff, first_pull=(0.0, 0.01)):
    """A disc at the point (facing the user) selected, and the deformation started there with a
    first short drag; the caller turns the figure and drags on."""
    log.command("tool", tool="select")
    log.command("select-none")
    select_disc(log, point, radius)
    log.command("falloff", falloff=falloff)
    log.command("tool", tool="deform")
    log.pinch(apex=point)
    log.pull(*first_pull, 0.3)
    log.release()


def drag_and_commit(log, right, down, seconds):
    log.pinch()
    log.pull(right, down, seconds)
    log.release()
    log.commit()


def press_in_the_eyes(log):
    """An eye pressed into the right side of the head; the mirror presses in the left one."""
    log.turn([0, 1, 0], -90, 1.0)  # its right side toward the user
    select_and_pinch(log, EYE, EYE_RADIUS, "bell")
    log.turn([0, 1, 0], 90, 1.0)  # from the front, into the side is the screen's left
    drag_and_commit(log, -EYE_DEPTH, 0, 0.4)


def pull_the_beak(log):
    """A small region at the front of the head, pinched on the symmetry plane and pulled forward
    into a cone."""
    root = [0.0, 1.47, 0.61]  # the front of the head, where the face was pulled up to
    select_and_pinch(log, root, 0.24, "linear", (0, 0.1))  # the tip a little down
    log.turn([0, 1, 0], 90, 1.0)
    drag_and_commit(log, 0.65, 0, 1.0)
    log.turn([0, 1, 0], -90, 1.0)


def pull_the_flippers(log):
    """One flipper pulled out from the figure's side and down along it; the mirror makes the
    other."""
    log.turn([0, 1, 0], -75, 1.1)  # its right side toward the user
    select_and_pinch(log, on_sphere(1, 0.3, 0.1), 0.44, "bell", (0, 0.35))  # down the side
    # Seen from the front, the screen's right is straight out of the figure's side.
    log.turn([0, 1, 0], 75, 1.1)
    drag_and_commit(log, 0.35, 0, 1.0)


def pull_the_feet(log):
    """One foot pulled forward and down from the bottom front; the mirror makes the other."""
    # Turned until the place faces the user, so that the cursor disc covers all around it.
    log.turn([0, 1, 0], -40, 1.0)
    log.turn([1, 0, 0], -55, 1.2)
    select_and_pinch(log, on_sphere(0.4, -0.85, 0.45), 0.4, "bell", (0, 0.015))
    log.turn([1, 0, 0], 55, 1.2)
    log.turn([0, 1, 0], 130, 1.6)  # the figure faces right
    drag_and_commit(log, 0.3, 0.2, 1.0)  # forward and down, the way the foot points


def shape_the_back(log):
    """The nape pressed in under the back of the head, and a short pointed tail at the bottom of
    the back, both on the symmetry plane."""
    log.turn([0, 1, 0], 90, 1.1)  # its back toward the user
    select_and_pinch(log, NAPE, NAPE_RADIUS, "bell")
    log.turn([0, 1, 0], -90, 1.1)  # the figure faces right
    drag_and_commit(log, NAPE_DEPTH, 0, 0.5)
    log.turn([0, 1, 0], 90, 1.1)
    select_and_pinch(log, on_sphere(0.0, -0.45, -0.9), 0.18, "cusp", (0, 0.02))
    log.turn([0, 1, 0], -90, 1.1)
    drag_and_commit(log, -0.3, 0, 0.8)


def show_it_round(log):
    """The finished figure, turned round once more for the user to see, and left in a three
    quarter view that shows the beak, an eye, a flipper and both feet."""
    log.command("tool", tool="navigate")
    log.command("select-none")
    log.turn([0, 1, 0], 305, 3.2)
    log.turn([1, 0, 0], 12, 0.6)


def main():
    log = Log()
    start(log)
    pull_up_the_head(log)
    pull_the_beak(log)
    press_in_the_eyes(log)
    pull_the_flippers(log)
    pull_the_feet(log)
    shape_the_back(log)
    show_it_round(log)
    log.write(pathlib.Path(__file__).with_name("penguin.jsonl"))


if __name__ == "__main__":
    main()
