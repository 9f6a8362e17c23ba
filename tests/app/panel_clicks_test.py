#!/usr/bin/env python3
"""A click on a panel never reaches the 3D tool: clicks on a checkbox, a panel's title and the
menu bar's title, by xdotool in the real window, with the pointer arriving with the click and
after sitting still, in the create tool (where a press in the view sets a first ray). The
checkbox's clicks must all reach it, and no press may reach the session. Run under xvfb-run."""
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from checks import Checks, window_test_arguments  # noqa: E402
from sculptor_window import SculptorWindow  # noqa: E402
from x_input import wait_until, xdotool  # noqa: E402

# Window points at 1280x720, in the panels' first places.
VIEW = (640, 360)             # the 3D view, away from every panel
WIREFRAME_CHECKBOX = (939, 412)  # the View panel's "Wireframe (W)"
TOOLS_TITLE = (200, 36)          # the Tools panel's title bar, right of its name
FILE_MENU = (25, 10)             # "File" in the menu bar
ROUNDS = 10

args = window_test_arguments()
check = Checks()
sculptor = SculptorWindow(args.program, args.workdir)

sculptor.move(*VIEW)
xdotool("key", "c")
check(wait_until(lambda: any(event.get("tool") == "create" for event in sculptor.events("cmd"))),
      "the C key did not choose the create tool")


def wireframe_toggles():
    return [event for event in sculptor.events("cmd")
            if event["name"] == "view" and "wireframe" in event]


def click_twice(target):
    """Arriving: from the view straight onto the panel, pressing as the pointer gets there; then
    sitting still: the pointer rests there a while (longer than a double click, which would
    fold the panel) before the second click."""
    sculptor.move(*VIEW)
    time.sleep(0.05)
    sculptor.click(*target)
    time.sleep(0.5)
    xdotool("click", 1)
    time.sleep(0.1)  # the menu opened by one click is closed by the other


def click_the_panels():
    """ROUNDS rounds over the targets; the checkbox clicks made, up to the first it missed."""
    clicks = 0
    for _ in range(ROUNDS):
        for target in (WIREFRAME_CHECKBOX, TOOLS_TITLE, FILE_MENU):
            click_twice(target)
            if target == WIREFRAME_CHECKBOX:
                clicks += 2
                if not wait_until(lambda: len(wireframe_toggles()) >= clicks, timeout=10):
                    return clicks
    return clicks


checkbox_clicks = click_the_panels()
presses = sculptor.events("press")
check(not presses, f"{len(presses)} clicks on the panels reached the create tool")
check(len(wireframe_toggles()) == checkbox_clicks,
      f"the checkbox toggled {len(wireframe_toggles())} times for {checkbox_clicks} clicks")
running, errors = sculptor.stop()
check(running, f"the sculptor ended by itself: {errors}")
check.finish()
