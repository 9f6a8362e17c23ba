#!/usr/bin/env python3
"""The paper's two-handed interaction end to end, the way a person does it: real X input
(xdotool) on the sculptor's window under Xvfb while the emulated Spaceball (`ballmouse emulate` on
a pty, read through --serial) turns the object steadily. The mouse picks the select tool by its
button and sweeps across the turning object, picks the deform tool and drags twice, committing
with Enter, and Ctrl+Z undoes the second drag; the work is saved through the path field and
Ctrl+S. The sculptor is then killed, the next start's restore offer is answered with its Restore
button, and the restored work must be the saved mesh. The session log of the first run, replayed
headless, must give that mesh byte for byte. Run under xvfb-run."""
import argparse
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from checks import Checks  # noqa: E402
from emulated_device import log_events  # noqa: E402

WIDTH, HEIGHT = 1280, 720
# The emulated ball turned steadily about the vertical axis from 3 s on (about 28° a second),
# until the emulator is stopped.
TURN = [0, 0, 0, 0, 40, 0]
SCRIPT = json.dumps({"t": 3.0, "axes": TURN}) + "\n"
EMULATOR_S = 600

# Where widgets are, from the layout: ImGui 1.86's default style with its built-in 13-pixel
# font (ProggyClean, 7 pixels a character), which the sculptor keeps.
FONT = 13
CHARACTER = 7
TITLE_BAR = FONT + 2 * 3  # the font and the frame padding above and below
PADDING = 8  # a window's padding
ROW = FONT + 4  # a line of text or a selectable, and the item spacing below it
BUTTON_HEIGHT = FONT + 2 * 3
BUTTON_PADDING = 4  # each side of a button's label
# The tools as the palette lists them from its top (host/app/ui/tool_palette.cpp, kTools).
TOOL_ROWS = ["Navigate", "Create vertex", "Select", "Deform", "Move centre of rotation"]
# The view between the panel columns at this size: the object in its middle, the new sphere's
# outline about 280 pixels round it.
MIDDLE = (WIDTH // 2, HEIGHT // 2)


def wait_for(condition, timeout_s):
    """Polls until condition() holds; whether it did within the time."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.1)
    return bool(condition())


def command(*words):
    return [str(word) for word in words]


def xdotool(*arguments):
    return subprocess.run(command("xdotool", *arguments), capture_output=True, text=True,
                          check=True, timeout=60).stdout


class Hands:
    """The user's hand on the mouse and the keyboard of one sculptor window."""

    def __init__(self, pid):
        found = xdotool("search", "--sync", "--onlyvisible", "--pid", pid).split()
        self.window = found[0]
        xdotool("windowfocus", "--sync", self.window)

    def point(self, at):
        """Moves the pointer and rests it there, so that the window draws a frame with it before
        the button goes down (a press in the same frame as the move can miss a widget)."""
        xdotool("mousemove", "--window", self.window, round(at[0]), round(at[1]))
        time.sleep(0.3)

    def click(self, at):
        self.point(at)
        xdotool("mousedown", "1")
        time.sleep(0.15)
        xdotool("mouseup", "1")
        time.sleep(0.3)

    def drag(self, start, end, seconds):
        self.point(start)
        xdotool("mousedown", "1")
        steps = 30
        for k in range(1, steps + 1):
            time.sleep(seconds / steps)
            xdotool("mousemove", "--window", self.window,
                    round(start[0] + (end[0] - start[0]) * k / steps),
                    round(start[1] + (end[1] - start[1]) * k / steps))
        time.sleep(0.2)
        xdotool("mouseup", "1")
        time.sleep(0.3)

    def chord(self, *keys):
        """Presses the keys one after another and lets them go in reverse, each in its own frame,
        as fingers do."""
        for key in keys:
            xdotool("keydown", key)
            time.sleep(0.15)
        for key in reversed(keys):
            xdotool("keyup", key)
            time.sleep(0.15)

    def save_as(self, path):
        """Types the path into the path field (Ctrl+L), leaves it with Return, saves (Ctrl+S)."""
        self.chord("ctrl", "l")
        time.sleep(0.3)
        xdotool("type", "--delay", "30", str(path))
        self.chord("Return")
        self.chord("ctrl", "s")


def tools_panel_place(settings):
    """Where the Tools panel is, from the panels' places the sculptor writes to its settings."""
    if not settings.exists():
        return None
    section = None
    for line in settings.read_text().splitlines():
        if line.startswith("["):
            section = line
        elif section == "[Window][Tools]" and line.startswith("Pos="):
            x, y = line[len("Pos="):].split(",")
            return float(x), float(y)
    return None


def tool_button(panel, tool):
    x, y = panel
    row = TOOL_ROWS.index(tool)
    return x + PADDING + 40, y + TITLE_BAR + PADDING + row * ROW + FONT / 2


def restore_button(folder):
    """The Restore button of the restore offer, a modal in the middle of the window that fits its
    two lines and its buttons (host/app/restore_offer.cpp)."""
    lines = ["The last session did not end cleanly.", f"Its work is kept in {folder}."]
    width = max(len(line) for line in lines) * CHARACTER + 2 * PADDING
    height = TITLE_BAR + PADDING + 2 * ROW + BUTTON_HEIGHT + PADDING
    left, top = (WIDTH - width) / 2, (HEIGHT - height) / 2
    button_width = len("Restore") * CHARACTER + 2 * BUTTON_PADDING
    return (left + PADDING + button_width / 2,
            top + TITLE_BAR + PADDING + 2 * ROW + BUTTON_HEIGHT / 2)


def is_command(event, name, **arguments):
    return (event.get("ev") == "cmd" and event.get("name") == name and
            all(event.get(key) == value for key, value in arguments.items()))


def is_device(event):
    return event.get("ev") in ("motion", "advance")


def first_index(events, predicate, start=0):
    return next((k for k in range(start, len(events)) if predicate(events[k])), None)


class Place:
    """The test's folder, and the environment of a user in it who has started the sculptor before
    (the how-to help was shown then)."""

    def __init__(self, work):
        shutil.rmtree(work, ignore_errors=True)
        (work / "state" / "ballmouse").mkdir(parents=True)
        (work / "state" / "ballmouse" / "help-shown").write_text("shown\n")
        self.work = work
        self.env = {key: os.environ[key] for key in ("PATH", "DISPLAY", "XAUTHORITY")
                    if key in os.environ}
        self.env.update(HOME=str(work / "home"), XDG_CONFIG_HOME=str(work / "config"),
                        XDG_STATE_HOME=str(work / "state"))
        self.recovery = work / "state" / "ballmouse" / "recovery"
        self.settings = work / "config" / "ballmouse" / "imgui.ini"
        self.log = work / "session.jsonl"

    def start(self, *words):
        return subprocess.Popen(command(*words), env=self.env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, text=True)

    def events(self):
        return log_events(self.log)

    def logged(self, predicate):
        return lambda: first_index(self.events(), predicate) is not None


def is_undo(event):
    return event.get("ev") == "key" and event.get("key") == "z" and event.get("mods") == ["ctrl"]


def sculpt_with_both_hands(args, place, check):
    """The session: the ball turning all along, the mouse and keys as listed at the top. Returns
    the mesh the window saved."""
    link = place.work / "ball"
    (place.work / "script.jsonl").write_text(SCRIPT)
    emulator = place.start(args.ballmouse, "emulate", "--model", "4000flx", "--link", link,
                           "--script", place.work / "script.jsonl", "--duration", EMULATOR_S)
    wait_for(link.exists, 10)
    sculptor = place.start(args.program, "--serial", link, "--out", place.log, "--size",
                           f"{WIDTH}x{HEIGHT}")
    live = place.work / "live.ply"
    try:
        hands = Hands(sculptor.pid)
        check(wait_for(lambda: tools_panel_place(place.settings) is not None, 30),
              f"the panels' places never reached {place.settings}")
        check(wait_for(place.logged(lambda e: e.get("ev") == "motion" and e["axes"] == TURN), 30),
              "the emulated ball's turn never reached the session log")
        panel = tools_panel_place(place.settings) or (0.0, 0.0)

        hands.click(tool_button(panel, "Select"))
        check(wait_for(place.logged(lambda e: is_command(e, "tool", tool="select")), 10),
              "a click on the Select button did not pick the select tool")
        hands.drag((MIDDLE[0] - 90, MIDDLE[1] - 70), (MIDDLE[0] + 90, MIDDLE[1] + 70), 2.0)

        hands.click(tool_button(panel, "Deform"))
        check(wait_for(place.logged(lambda e: is_command(e, "tool", tool="deform")), 10),
              "a click on the Deform button did not pick the deform tool")
        hands.drag(MIDDLE, (MIDDLE[0] + 40, MIDDLE[1] - 80), 1.5)
        hands.chord("Return")
        hands.drag((MIDDLE[0] - 30, MIDDLE[1] + 40), (MIDDLE[0] - 90, MIDDLE[1] + 100), 1.5)
        hands.chord("Return")
        hands.chord("ctrl", "z")
        check(wait_for(place.logged(is_undo), 10), "Ctrl+Z never reached the session as an undo")

        hands.save_as(live)
        check(wait_for(live.exists, 20), "Ctrl+S with the path typed saved nothing")
        saved = live.read_bytes() if live.exists() else b"?"
        mesh, recovery_log = place.recovery / "mesh.ply", place.recovery / "recovery.jsonl"
        check(wait_for(lambda: recovery_log.exists() and mesh.exists() and
                       mesh.read_bytes() == saved, 30),
              "the recovery file never held the saved work")
    finally:
        running = sculptor.poll() is None
        sculptor.send_signal(signal.SIGKILL)
        _, errors = sculptor.communicate(timeout=30)
        emulator.terminate()
        emulator.communicate(timeout=30)
    check(running, f"the sculptor ended by itself: {errors[-800:]}")
    return saved


def recorded_steps(events, check):
    """Where the log holds each step, in the order they were taken; None if one is missing."""
    select = first_index(events, lambda e: is_command(e, "tool", tool="select"))
    sweep = first_index(events, lambda e: e.get("ev") == "press", select or 0)
    sweep_end = first_index(events, lambda e: e.get("ev") == "release", sweep or 0)
    deform = first_index(events, lambda e: is_command(e, "tool", tool="deform"), sweep_end or 0)
    after_deform = [(k, e) for k, e in enumerate(events) if deform is not None and k > deform]
    pinches = [k for k, e in after_deform if e.get("ev") == "press"]
    commits = [k for k, e in after_deform if e.get("ev") == "key" and e.get("key") == "enter"]
    undo = first_index(events, is_undo)
    steps = [select, sweep, sweep_end, deform, *pinches[:2], *commits[:2], undo]
    found = (None not in steps and len(pinches) >= 2 and len(commits) >= 2 and
             sorted(steps) == [select, sweep, sweep_end, deform, pinches[0], commits[0],
                               pinches[1], commits[1], undo])
    check(found, f"the log does not hold select, sweep, deform, two pinches with Enter, Ctrl+Z "
          f"in order (at {steps})")
    if not found:
        return None
    return {"sweep": sweep, "sweep_end": sweep_end, "pinches": pinches[:2],
            "commits": commits[:2]}


def check_both_hands_at_once(events, steps, check):
    """During the sweep the device's motion and the mouse's moves come by turns."""
    during = events[steps["sweep"] + 1:steps["sweep_end"]]
    kinds = ["device" if is_device(e) else "mouse" for e in during
             if is_device(e) or e.get("ev") == "mouse"]
    turns, moves = kinds.count("device"), kinds.count("mouse")
    alternations = sum(1 for a, b in zip(kinds, kinds[1:]) if a != b)
    check(turns >= 10 and moves >= 10 and alternations >= 10,
          f"device motion and the sweep did not interleave: {turns} device events and "
          f"{moves} mouse moves during the sweep, {alternations} alternations")


def check_replays(args, place, steps, saved, check):
    """Replayed headless, the log gives the saved mesh byte for byte; its beginnings show what
    each drag and the undo did."""
    lines = place.log.read_text().splitlines()

    def replay(upto, name):
        prefix = place.work / f"{name}.jsonl"
        prefix.write_text("".join(line + "\n" for line in lines[:upto]))
        out = place.work / f"{name}.ply"
        result = subprocess.run(
            command(args.program, "--headless", "--replay", prefix, "--save", out),
            capture_output=True, text=True, env=place.env, timeout=120)
        check(result.returncode == 0, f"headless replay of {prefix}: {result.stderr[-600:]}")
        return out.read_bytes() if out.exists() else name.encode()

    whole = replay(len(lines), "replayed")
    check(whole == saved, "the recorded log replayed headless is not the mesh the window saved")
    if steps is None:
        return
    before = replay(steps["pinches"][0], "before-pinching")
    first = replay(steps["commits"][0] + 1, "first-pinch")
    second = replay(steps["commits"][1] + 1, "second-pinch")
    check(first != before, "the first drag with the deform tool changed nothing")
    check(second != first, "the second drag with the deform tool changed nothing")
    check(whole == first, "Ctrl+Z did not bring back the mesh before the second drag")


def restore_after_kill(args, place, saved, check):
    """The next start offers the killed work back; its Restore button brings it, and a clean
    quit (Ctrl+Q) leaves no recovery file."""
    sculptor = place.start(args.program, "--no-device", "--size", f"{WIDTH}x{HEIGHT}")
    restored = place.work / "restored.ply"
    try:
        hands = Hands(sculptor.pid)
        hands.click(restore_button(place.recovery))
        hands.save_as(restored)
        check(wait_for(restored.exists, 20), "after the Restore click Ctrl+S saved nothing")
        check(restored.exists() and restored.read_bytes() == saved,
              "the Restore button did not bring back the killed session's work")
        hands.chord("ctrl", "q")
        check(wait_for(lambda: sculptor.poll() is not None, 20), "Ctrl+Q did not quit")
    finally:
        if sculptor.poll() is None:
            sculptor.send_signal(signal.SIGKILL)
        _, errors = sculptor.communicate(timeout=30)
    check(sculptor.returncode == 0,
          f"the restored session exited {sculptor.returncode}: {errors[-800:]}")
    check(not (place.recovery / "recovery.jsonl").exists(), "a clean exit left the recovery file")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--program", required=True)
    parser.add_argument("--ballmouse", required=True)
    parser.add_argument("--workdir", required=True, type=pathlib.Path)
    args = parser.parse_args()
    check = Checks()
    if shutil.which("xdotool") is None:
        check(False, "xdotool is not installed (scripts/setup.sh installs it)")
        check.finish()
    place = Place(args.workdir)
    saved = sculpt_with_both_hands(args, place, check)
    events = place.events()
    steps = recorded_steps(events, check)
    if steps is not None:
        check_both_hands_at_once(events, steps, check)
    check_replays(args, place, steps, saved, check)
    restore_after_kill(args, place, saved, check)
    check.finish()


if __name__ == "__main__":
    main()
