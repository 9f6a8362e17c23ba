"""An interactive ballmouse-sculpt as a user starts it (a clean environment, its own home), with
no 6-DOF device and its session log written with --out, for the tests that drive it by hand."""
import os
import shutil
import signal
import subprocess

from emulated_device import log_events
from x_input import find_window, wait_for_display, xdotool


class SculptorWindow:
    SIZE = "1280x720"  # the window the tests' points are measured in, at the screen's origin

    def __init__(self, program, work, first_run=False):
        shutil.rmtree(work, ignore_errors=True)
        state = work / "state"
        (state / "ballmouse").mkdir(parents=True)
        if not first_run:
            (state / "ballmouse" / "help-shown").write_text("shown\n")
        env = {key: os.environ[key] for key in ("PATH", "DISPLAY", "XAUTHORITY")
               if key in os.environ}
        env.update(HOME=str(work / "home"), XDG_CONFIG_HOME=str(work / "config"),
                   XDG_STATE_HOME=str(state))
        self.log = work / "session.jsonl"
        wait_for_display()
        self.process = subprocess.Popen([program, "--no-device", "--out", str(self.log),
                                         "--size", self.SIZE], stdout=subprocess.DEVNULL,
                                        stderr=subprocess.PIPE, env=env, text=True)
        try:
            self.window = find_window("ballmouse-sculpt")
        except TimeoutError:
            running, errors = self.stop()
            raise RuntimeError(f"no sculptor window (running: {running}): {errors}") from None
        # xdotool's keys go to the window with the keyboard focus, which no window manager gives.
        xdotool("windowfocus", "--sync", self.window)

    def move(self, x, y):
        """The pointer to the window point."""
        xdotool("mousemove", "--window", self.window, x, y)

    def click(self, x, y):
        """The pointer to the window point and a left click there, in one go."""
        xdotool("mousemove", "--window", self.window, x, y, "click", 1)

    def events(self, kind=None):
        """The session log's events so far (those of one "ev" kind)."""
        return [event for event in log_events(self.log) if kind is None or event["ev"] == kind]

    def stop(self):
        """Ends the sculptor; whether it was still running, and its stderr."""
        running = self.process.poll() is None
        if running:
            self.process.send_signal(signal.SIGTERM)
        try:
            _, errors = self.process.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            _, errors = self.process.communicate()
        return running, errors
