#!/usr/bin/env python3
"""What a click changes in the interface is on the screen without any further event: after the
first-run help is closed with its close button, and after a panel is folded with its arrow, the
screen, captured with the pointer left where it clicked, shows the change. Run under xvfb-run."""
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from checks import Checks, window_test_arguments  # noqa: E402
from sculptor_window import SculptorWindow  # noqa: E402
from x_input import Screen, wait_until  # noqa: E402

# Window points at 1280x720 (the window sits at the screen's origin), in the first places.
HELP_CLOSE = (1008, 63)               # the help's close button
HELP_TITLE = (600, 63), (41, 74, 122)  # a point of the help's title bar, in its colour
HELP_TEXT = (300, 180, 900, 400)      # inside the help, over its text and the object behind
TOOLS_FOLD = (19, 36)                 # the Tools panel's arrow
TOOLS_CONTENTS = (20, 60, 340, 520)   # the Tools panel below its title

args = window_test_arguments()
check = Checks()
sculptor = SculptorWindow(args.program, args.workdir, first_run=True)


def shows_change(action, region, what):
    """Clicks at action, then, with nothing moving, waits for most of region to change."""
    before = Screen()
    sculptor.click(*action)
    check(wait_until(lambda: Screen().changed_share(before, *region) > 0.5, timeout=10),
          f"{what}: the screen did not show it without a further event")




def settled():
    """Two captures a moment apart are the same: the first frames have been drawn."""
    first = Screen()
    time.sleep(0.3)
    return Screen().changed_share(first, 0, 0, 1280, 720) == 0.0


# The help comes up at the first start; the frames it takes to settle pass before the click.
check(wait_until(lambda: Screen().pixel(*HELP_TITLE[0]) == HELP_TITLE[1], timeout=30),
      "the first-run help did not come up")
check(wait_until(settled, timeout=30), "the window never settled")
shows_change(HELP_CLOSE, HELP_TEXT, "closing the help")
shows_change(TOOLS_FOLD, TOOLS_CONTENTS, "folding the Tools panel")
running, errors = sculptor.stop()
check(running, f"the sculptor ended by itself: {errors}")
check.finish()
