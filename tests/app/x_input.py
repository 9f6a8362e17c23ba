"""The sculptor's window driven as a user's hands drive it, through the X server (xdotool), and
the screen read back as the user sees it (xwd). Run under xvfb-run."""
import struct
import subprocess
import time


def xdotool(*arguments):
    """Runs xdotool; its output, stripped."""
    result = subprocess.run(["xdotool", *map(str, arguments)], capture_output=True, text=True,
                            timeout=30, check=True)
    return result.stdout.strip()


def wait_for_display(timeout=60):
    """Waits until the X server answers (xvfb-run may start the test before Xvfb is ready)."""
    def answers():
        return subprocess.run(["xdotool", "getdisplaygeometry"], capture_output=True,
                              timeout=30).returncode == 0
    if not wait_until(answers, timeout, step=0.2):
        raise TimeoutError(f"the X server did not answer in {timeout} s")


def find_window(name, timeout=60):
    """The id of the window called name, once it is mapped (the program may still be starting)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", f"^{name}$"],
                               capture_output=True, text=True, timeout=30)
        if found.returncode == 0 and found.stdout.split():
            return found.stdout.split()[0]
        time.sleep(0.1)
    raise TimeoutError(f"no window called {name} appeared in {timeout} s")


def wait_until(condition, timeout=30, step=0.05):
    """Polls condition() until it holds; whether it did within timeout seconds."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(step)
    return condition()


class Screen:
    """The root window's pixels, as `xwd -root` captures them (24-bit TrueColor ZPixmap)."""

    def __init__(self):
        data = subprocess.run(["xwd", "-root", "-silent"], capture_output=True, timeout=30,
                              check=True).stdout
        fields = struct.unpack(">25I", data[:100])
        header_size, pixmap_format, self.width, self.height = fields[0], fields[2], fields[4], \
            fields[5]
        byte_order, bits_per_pixel, self._stride, colour_count = fields[7], fields[11], \
            fields[12], fields[19]
        if pixmap_format != 2 or bits_per_pixel != 32:
            raise ValueError("xwd gave a screen other than 32-bit ZPixmap")
        self._little = byte_order == 0
        self._pixels = data[header_size + 12 * colour_count:]

    def pixel(self, x, y):
        """(r, g, b) at the screen point."""
        at = y * self._stride + x * 4
        b0, b1, b2, b3 = self._pixels[at:at + 4]
        return (b2, b1, b0) if self._little else (b1, b2, b3)

    def changed_share(self, other, left, top, right, bottom):
        """The share of the rectangle's pixels (sampled every 4th) that differ in other."""
        points = [(x, y) for y in range(top, bottom, 4) for x in range(left, right, 4)]
        changed = sum(1 for x, y in points if self.pixel(x, y) != other.pixel(x, y))
        return changed / len(points)
