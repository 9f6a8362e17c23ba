#!/usr/bin/env python3
"""Modifier chords typed in one go reach their shortcuts: `xdotool key ctrl+a` (the modifier and
the letter pressed and released back to back, within one frame) selects all, `alt+a` selects
none, every time, in the real window. Run under xvfb-run."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from checks import Checks, window_test_arguments  # noqa: E402
from sculptor_window import SculptorWindow  # noqa: E402
from x_input import wait_until, xdotool  # noqa: E402

ROUNDS = 10

args = window_test_arguments()
check = Checks()
sculptor = SculptorWindow(args.program, args.workdir)
sculptor.move(640, 360)


def select_all():
    return [event for event in sculptor.events("key")
            if event["key"] == "a" and event.get("mods") == ["ctrl"]]


def select_none():
    return [event for event in sculptor.events("cmd") if event["name"] == "select-none"]


def type_the_chords():
    """ROUNDS of ctrl+a and alt+a, each waited for, up to the first that was lost."""
    for round_number in range(1, ROUNDS + 1):
        for chord, done in (("ctrl+a", select_all), ("alt+a", select_none)):
            xdotool("key", "--delay", "0", chord)
            if not wait_until(lambda: len(done()) >= round_number, timeout=10):
                return


type_the_chords()
check(len(select_all()) == ROUNDS and len(select_none()) == ROUNDS,
      f"{ROUNDS} of each gave {len(select_all())} select-all, {len(select_none())} select-none")
# The letter alone is no chord: it selects nothing.
plain = len(sculptor.events("key"))
xdotool("key", "a")
xdotool("key", "ctrl+a")
check(wait_until(lambda: len(select_all()) == ROUNDS + 1, timeout=10),
      "ctrl+a after a plain a was lost")
check(len(sculptor.events("key")) == plain + 1, "a plain a reached the session")
running, errors = sculptor.stop()
check(running, f"the sculptor ended by itself: {errors}")
check.finish()
