#!/usr/bin/env python3
"""The bridge firmware in front of the real Linux USB and HID stack (docs/testing.md §6).

The simulated bridge (the firmware ELF in simavr, an emulated Spaceball 4000 FLX on its USART1)
is served over USB/IP by linux_usb_bridge_server. A stock Debian kernel, fetched from Debian and
cached outside the build tree, boots in QEMU with a busybox initramfs built here, imports the
bridge through vhci-hcd and runs guest/init.sh. The guest only reports; every expectation is
computed here from `ballmouse decode` of the bytes the emulated ball sent, through the bridge's
documented mapping (protocol/bridge_mapping.h, docs/bridge.md §4), and compared here.
"""
import argparse
import gzip
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

# docs/testing.md §6.2: load order, relative to lib/modules/<ABI>/kernel/.
MODULES = [
    "drivers/usb/common/usb-common.ko",
    "drivers/usb/core/usbcore.ko",
    "drivers/usb/usbip/usbip-core.ko",
    "drivers/usb/usbip/vhci-hcd.ko",
    "drivers/hid/hid.ko",
    "drivers/hid/usbhid/usbhid.ko",
    "drivers/hid/hid-generic.ko",
    "drivers/input/evdev.ko",
    "drivers/virtio/virtio_ring.ko",
    "drivers/virtio/virtio.ko",
    "drivers/virtio/virtio_pci_legacy_dev.ko",
    "drivers/virtio/virtio_pci_modern_dev.ko",
    "drivers/virtio/virtio_pci.ko",
    "net/core/failover.ko",
    "drivers/net/net_failover.ko",
    "drivers/net/virtio_net.ko",
]
# What guest/init.sh calls.
APPLETS = ["sh", "mount", "insmod", "ip", "sleep", "usleep", "cat", "dmesg", "grep", "dd", "sed",
           "echo", "printf", "poweroff", "nc", "kill", "mkdir", "ln"]
GUEST_TIMEOUT_S = 80

# The expectations below (scale, button table, LED command) are the Spaceball 4000 FLX's; the
# server plays any family (--model).
MODEL = "4000flx"
# The checks that play the motion script, each its own recording segment on the server.
SCRIPTED_CHECKS = ["evdev", "monitor", "spacenavd", "reattach"]

# Wire-order Spaceball values (docs/protocols.md §1): every axis moves both ways, within the
# 4000's range, and the big-endian bytes (0D 11, F3 11, 13 5E, 05 11, FB 0D, 04 13) include 0D,
# 11, 13 and 5E, which the ball sends escaped.
MOTION = [0x0D11, -0x0CEF, 0x135E, 0x0511, -0x04F3, 0x0413]
# Buttons change one at a time, as evdev and spacenavd report each bit on its own.
BUTTONS = [0x001, 0x000, 0x040, 0x840, 0x800, 0x000]
# docs/bridge.md §4.3 and protocol/bridge_mapping.h, spacemouse-pro: serial button k -> usage.
PRO_BUTTON_USAGES = [13, 14, 15, 16, 23, 26, 24, 25, 1, 2, 3, 5, 6, 9, 27]
DEAD_ZONE = 4  # default_bridge_settings()
HID_RANGE = 350
SPNAV_RANGE = 500  # spacenavd rescales absolute axes to +-500 (docs/testing.md §6.10)


def motion_script():
    """2.2 s long; the readers in guest/init.sh run long enough to see all of it."""
    steps = [{"t": 0.2, "raw": MOTION}, {"t": 0.6, "raw": [-v for v in MOTION]},
             {"t": 1.0, "raw": [0] * 6}]
    steps += [{"t": 1.2 + 0.2 * i, "buttons": mask} for i, mask in enumerate(BUTTONS)]
    return "".join(json.dumps(step) + "\n" for step in steps)


class Failure(Exception):
    pass


class Results:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, name, ok, detail=""):
        print(f"{'PASS' if ok else 'FAIL'}: {name}" + (f": {detail}" if detail else ""))
        if ok:
            self.passed += 1
        else:
            self.failed += 1
        return ok


def run(command, **kwargs):
    return subprocess.run(command, check=True, capture_output=True, text=True, **kwargs)


# --- the kernel, from Debian, cached --------------------------------------------------------

def apt_options(cache):
    """The test's own package lists, once it has refreshed them: kept in its cache, so that a
    refresh touches neither the system's lists nor anything else apt knows."""
    lists = cache / "apt-lists"
    if not lists.is_dir():
        return []
    return ["-o", f"Dir::State::Lists={lists}", "-o", "Dir::Cache::pkgcache=",
            "-o", "Dir::Cache::srcpkgcache="]


def kernel_abi(cache):
    try:
        depends = run(["apt-cache", *apt_options(cache), "depends", "linux-image-amd64"]).stdout
    except (OSError, subprocess.CalledProcessError) as error:
        raise Failure(f"cannot ask apt which kernel linux-image-amd64 is: {error}")
    match = re.search(r"Depends: linux-image-(\S+-amd64)", depends)
    if not match:
        raise Failure("apt-cache depends linux-image-amd64 names no linux-image-*-amd64 "
                      "(run apt-get update)")
    return match.group(1)


def refresh_package_lists(cache):
    """Old kernel versions leave the mirror: stale package lists name one that is gone."""
    (cache / "apt-lists" / "partial").mkdir(parents=True, exist_ok=True)
    update = subprocess.run(["apt-get", *apt_options(cache), "update", "-qq"],
                            capture_output=True, text=True)
    if update.returncode != 0:
        print(f"apt-get update failed: {update.stderr.strip()}")


def download_package(package, cache):
    """The .deb of package in cache, downloaded if it is not there yet; None when the mirror
    does not have it."""
    debs = sorted(cache.glob(f"{package}_*.deb"))
    if not debs:
        download = subprocess.run(["apt-get", *apt_options(cache), "download", package],
                                  cwd=cache, capture_output=True, text=True)
        debs = sorted(cache.glob(f"{package}_*.deb"))
        if download.returncode != 0 or not debs:
            print(f"cannot download {package}: "
                  f"{download.stderr.strip() or download.stdout.strip()}")
            return None
    return debs[-1]


def fetch_kernel(cache, modules=MODULES, flavour=""):
    """vmlinuz and the modules of `modules` for the current Debian ABI, unpacked once into the
    cache (never installed) as ABI + flavour (one folder per guest's module set), reused from
    there. When the package lists name a kernel the mirror no longer has, the test refreshes its
    own lists once and asks again."""
    cache.mkdir(parents=True, exist_ok=True)
    for attempt in range(2):
        abi = kernel_abi(cache)
        unpacked = cache / (abi + flavour)
        if (unpacked / "vmlinuz").exists():
            print(f"kernel {abi}: cached in {unpacked}")
            return abi, unpacked
        started = time.monotonic()
        deb = download_package(f"linux-image-{abi}", cache)
        if deb is not None:
            break
        if attempt == 0:
            refresh_package_lists(cache)
    else:
        raise Failure("cannot download the kernel from Debian, even with fresh package lists")
    partial = pathlib.Path(tempfile.mkdtemp(prefix=f"{abi}.partial.", dir=cache))
    members = ["./boot/vmlinuz-" + abi] + [f"./lib/modules/{abi}/kernel/{m}" for m in modules]
    tar = subprocess.Popen(["tar", "-x", "-C", str(partial)] + members, stdin=subprocess.PIPE)
    extract = subprocess.run(["dpkg-deb", "--fsys-tarfile", str(deb)], stdout=tar.stdin)
    tar.stdin.close()
    if extract.returncode != 0 or tar.wait() != 0:
        raise Failure(f"cannot unpack {deb}")
    (partial / "boot" / f"vmlinuz-{abi}").rename(partial / "vmlinuz")
    try:
        partial.rename(unpacked)
    except OSError:  # a run beside this one unpacked it first
        shutil.rmtree(partial)
    print(f"kernel {abi}: fetched and unpacked in {time.monotonic() - started:.1f} s")
    return abi, unpacked


# --- the initramfs --------------------------------------------------------------------------

def copy_with_libraries(program, rootfs, destination):
    """A dynamic program, without its debug information, and every library ldd names, each
    library at its own absolute path (docs/testing.md §6.4)."""
    target = rootfs / destination.lstrip("/")
    target.parent.mkdir(parents=True, exist_ok=True)
    run(["strip", "--strip-debug", "-o", str(target), program])
    listing = subprocess.run(["ldd", program], capture_output=True, text=True).stdout
    for line in listing.splitlines():
        match = re.search(r"(/\S+) \(0x", line)
        if not match:
            continue
        library = rootfs / match.group(1).lstrip("/")
        library.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(os.path.realpath(match.group(1)), library)


def build_initramfs(args, kernel, abi, work):
    busybox = shutil.which("busybox")
    if busybox is None or subprocess.run(["ldd", busybox], capture_output=True).returncode == 0:
        raise Failure("no static busybox (busybox-static, scripts/setup.sh): the guest has no "
                      "C library of its own")
    spacenavd = shutil.which("spacenavd")
    if spacenavd is None:
        raise Failure("spacenavd is not installed (scripts/setup.sh)")
    rootfs = work / "rootfs"
    shutil.rmtree(rootfs, ignore_errors=True)
    for directory in ["bin", "dev", "proc", "sys", "tmp", "run", "var", "modules"]:
        (rootfs / directory).mkdir(parents=True)
    shutil.copy2(busybox, rootfs / "bin" / "busybox")
    for applet in APPLETS:
        (rootfs / "bin" / applet).symlink_to("busybox")
    shutil.copy2(args.attach, rootfs / "bin" / "usbip_attach")
    shutil.copy2(args.evdev_dump, rootfs / "bin" / "evdev_dump")
    copy_with_libraries(args.ballmouse, rootfs, "/bin/ballmouse")
    copy_with_libraries(args.spnav_client, rootfs, "/bin/spnav_client")
    copy_with_libraries(spacenavd, rootfs, "/bin/spacenavd")
    modules = kernel / "lib" / "modules" / abi / "kernel"
    for module in MODULES:
        shutil.copy2(modules / module, rootfs / "modules" / pathlib.Path(module).name)
    (rootfs / "modules" / "order").write_text(
        "".join(pathlib.Path(m).name + "\n" for m in MODULES))
    return pack_initramfs(rootfs, busybox, args.init, work)


def pack_initramfs(rootfs, busybox, init, work):
    """The rootfs with `init` as /init and the helpers it sources (guest/functions.sh), as
    a gzipped newc cpio archive."""
    shutil.copy2(init, rootfs / "init")
    (rootfs / "init").chmod(0o755)
    shutil.copy2(pathlib.Path(__file__).resolve().parent / "guest" / "functions.sh",
                 rootfs / "functions.sh")
    files = subprocess.run(["find", "."], cwd=rootfs, capture_output=True, check=True).stdout
    archive = subprocess.run([busybox, "cpio", "-o", "-H", "newc"], cwd=rootfs, input=files,
                             capture_output=True, check=True).stdout
    initramfs = work / "initramfs.cpio.gz"
    initramfs.write_bytes(gzip.compress(archive, compresslevel=6))
    return initramfs


# --- the guest's console --------------------------------------------------------------------

def console_sections(log):
    text = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]|\x1bc|\r", "", log)
    sections, current, notes = {}, None, []
    for line in text.splitlines():
        if line.startswith("@@begin "):
            current = line.split(" ", 1)[1].strip()
            sections[current] = []
        elif line.startswith("@@end "):
            current = None
        elif line.startswith("@@note "):
            notes.append(line[7:])
        elif current is not None:
            sections[current].append(line)
    return sections, notes, "@@done" in text


def json_lines(lines):
    events = []
    for line in lines:
        line = line.strip()
        if line.startswith("{"):
            try:
                events.append(json.loads(line))
            except json.JSONDecodeError:
                pass
    return events


# --- expectations from the ball's bytes -----------------------------------------------------

def decoded_events(ballmouse, recording):
    output = run([ballmouse, "decode", "--protocol", "spaceball", str(recording)]).stdout
    return [json.loads(line) for line in output.splitlines() if line.strip()]


def round_half_away(value):
    return int(value + 0.5) if value >= 0 else -int(-value + 0.5)


def bridge_scale(canonical):
    """protocol/bridge_mapping.h steps 1-3 for a Spaceball at the default settings: canonical
    axes in HID units (the canonical frame, before the HID frame swap)."""
    scaled = []
    for axis, value in enumerate(canonical):
        hid = round_half_away(value * 2867 / 65536 if axis < 3 else value * 7 / 32)
        if abs(hid) <= DEAD_ZONE:
            hid = 0
        scaled.append(max(-HID_RANGE, min(HID_RANGE, hid)))
    return scaled


def hid_frame(canonical):
    """docs/bridge.md §4.1: X = tx, Y = -tz, Z = -ty, Rx = rx, Ry = -rz, Rz = -ry."""
    tx, ty, tz, rx, ry, rz = canonical
    return [tx, -tz, -ty, rx, -rz, -ry]


def usage_mask(serial_mask):
    mask = 0
    for k, usage in enumerate(PRO_BUTTON_USAGES):
        if serial_mask & (1 << k):
            mask |= 1 << (usage - 1)
    return mask


def expected_motion(events):
    return [bridge_scale(e["axes"]) for e in events if e["type"] == "motion"]


def expected_buttons(events):
    return [e["mask"] for e in events if e["type"] == "buttons"]


def axis_runs(states, axis, tolerance):
    """The values one axis takes, in order, starting from rest: a value within `tolerance` of
    the one before counts as the same (the bridge's keep-alive moves an axis by one count)."""
    runs = [0]
    for state in states:
        if abs(state[axis] - runs[-1]) > tolerance:
            runs.append(state[axis])
    return runs


def compare_motion(results, name, expected, observed, tolerance):
    mismatches = []
    for axis in range(6):
        want = axis_runs(expected, axis, tolerance)
        got = axis_runs(observed, axis, tolerance)
        both_signs = any(v > 0 for v in want) and any(v < 0 for v in want)
        if not both_signs:
            raise Failure(f"{name}: the script does not move axis {axis} both ways: {want}")
        if len(want) != len(got) or any(abs(w - g) > tolerance for w, g in zip(want, got)):
            mismatches.append(f"axis {axis}: expected {want}, got {got}")
    results.check(f"{name}: motion on all six axes, both signs, within +-{tolerance}",
                  not mismatches, "; ".join(mismatches) or f"{len(observed)} samples")


def distinct(values):
    out = []
    for value in values:
        if not out or out[-1] != value:
            out.append(value)
    return out


# --- the checks -----------------------------------------------------------------------------

def check_identity(results, name, lines, vendor, product, manufacturer, product_name):
    """The USB device's sysfs attributes and the HID device's uevent, as the guest printed them
    ("usb idVendor 256f", "hid HID_ID=0003:0000256F:0000C631")."""
    found = dict(m.groups() for m in (re.match(r"usb (\w+) ?(.*)", l) for l in lines) if m)
    hid = dict(m.groups() for m in (re.match(r"hid (\w+)=(.*)", l) for l in lines) if m)
    ok = (found.get("idVendor") == vendor and found.get("idProduct") == product and
          found.get("manufacturer") == manufacturer and found.get("product") == product_name and
          found.get("serial", "").startswith("ballmouse-") and
          hid.get("HID_ID") == f"0003:0000{vendor.upper()}:0000{product.upper()}" and
          hid.get("HID_NAME") == f"{manufacturer} {product_name}")
    results.check(f"{name}: USB and HID identity {vendor}:{product} \"{manufacturer}\" "
                  f"\"{product_name}\"", ok, json.dumps(found | hid))


def enumeration_lines(dmesg):
    return [line for line in dmesg if re.search(
        r"usb 1-1|hid-generic|input: .*vhci_hcd|vhci_hcd.0: (devid|Device attached)|"
        r"vhci_hcd: (connection closed|disconnect device|vhci_device speed)", line)]


def check_enumeration(results, dmesg, vid_pid, label):
    bound = [line for line in dmesg if re.search(
        rf"hid-generic 0003:{vid_pid}\.\w+: input,hidraw\d: USB HID v1\.11 Multi-Axis "
        r"Controller \[.*\] on usb-vhci_hcd\.0-1/input0", line)]
    results.check(f"{label}: hid-generic binds {vid_pid} as a Multi-Axis Controller", bool(bound),
                  bound[0].split("]", 1)[-1].strip() if bound else "no such dmesg line")


# vhci-hcd logs this as an error for every port reset of a full-speed device, whatever the
# device: full speed has no port status bit, and the driver's switch lacks the case.
VHCI_FULL_SPEED_QUIRK = "vhci_hcd: vhci_device speed not set"


def check_kernel_quiet(results, dmesg):
    """No error or warning (printk level 0-4) from the USB or HID side of the kernel."""
    complaints = [line for line in dmesg
                  if re.match(r"<[0-4]>", line) and re.search(r"usb|hid|input|vhci", line, re.I)
                  and VHCI_FULL_SPEED_QUIRK not in line]
    results.check("kernel: no error or warning about the device, all run long", not complaints,
                  "; ".join(complaints))


def check_evdev(results, lines, events):
    ranges = {int(m.group(1)): (int(m.group(2)), int(m.group(3)))
              for m in (re.match(r"abs (\d+) (-?\d+) (-?\d+)", l) for l in lines) if m}
    want = {axis: (-HID_RANGE, HID_RANGE) for axis in range(6)}
    results.check("evdev: ABS_X..ABS_RZ with the range -350..350", ranges == want,
                  json.dumps(ranges))
    state, states, keys = [0] * 6, [], []
    for line in lines:
        parts = line.split()
        if parts[:1] == ["abs-event"] and int(parts[1]) < 6:
            state[int(parts[1])] = int(parts[2])
        elif parts[:1] == ["sync"]:
            states.append(list(state))
        elif parts[:1] == ["key"]:
            keys.append((int(parts[1]), int(parts[2])))
    compare_motion(results, "evdev", [hid_frame(s) for s in expected_motion(events)], states, 1)
    expected_keys, before = [], 0
    for mask in expected_buttons(events):
        changed = usage_mask(mask) ^ usage_mask(before)
        for bit in range(32):
            if changed & (1 << bit):
                # docs/hid-devices.md §1.1: Button usage n is evdev code BTN_MISC + n - 1.
                expected_keys.append((0x100 + bit, 1 if usage_mask(mask) & (1 << bit) else 0))
        before = mask
    results.check("evdev: the buttons arrive as their keys", bool(keys) and keys == expected_keys,
                  f"expected {expected_keys}, got {keys}")


def check_monitor(results, name, lines, events):
    got = json_lines(lines)
    motion = [e["axes"] for e in got if e.get("type") == "motion"]
    compare_motion(results, name, expected_motion(events), motion, 1)
    want = distinct([0] + [usage_mask(m) for m in expected_buttons(events)])
    buttons = distinct([0] + [e["mask"] for e in got if e.get("type") == "buttons"])
    results.check(f"{name}: the buttons as the bridge's SpaceMouse Pro usages", buttons == want,
                  f"expected {want}, got {buttons}")
    return got


def check_spacenavd(results, lines, events):
    log = [line[4:] for line in lines if line.startswith("log ")]
    print("spacenavd log:\n  " + "\n  ".join(log))
    using = [line for line in log if line.startswith("using device: ")]
    results.check("spacenavd: takes the bridge with no configuration", any(
        "3Dconnexion SpaceMouse Pro Wireless" in line for line in using), "; ".join(using))
    got = json_lines(lines)
    motion = [e["axes"] for e in got if e.get("type") == "motion"]
    expected = [[int(v * SPNAV_RANGE / HID_RANGE) for v in s] for s in expected_motion(events)]
    compare_motion(results, "spacenavd", expected, motion, 2)
    # docs/testing.md §6.10: HID Button usage n arrives as spacenavd button n - 1.
    want = distinct([0] + [usage_mask(m) for m in expected_buttons(events)])
    buttons = distinct([0] + [e["mask"] for e in got if e.get("type") == "buttons"])
    results.check("spacenavd: the buttons", buttons == want, f"expected {want}, got {buttons}")


def check_reattach(results, lines, events, server_log):
    unlinks = re.findall(r"unlink \d+: (?:dropped|already completed)", server_log)
    results.check("detach and re-attach: usbhid's unbind unlinks its interrupt URB, answered",
                  bool(unlinks), "; ".join(unlinks) or "the server saw no CMD_UNLINK")
    got = json_lines(lines)
    kinds = distinct([e["type"] for e in got if e["type"] in ("connected", "disconnected")])
    results.check("detach and re-attach: the device goes and comes back",
                  "hidraw0 gone" in lines and "hidraw0 back" in lines,
                  "; ".join(line for line in lines if not line.startswith("{")))
    reconnected = kinds[:3] == ["connected", "disconnected", "connected"]
    results.check("detach and re-attach: our HID source reconnects by itself", reconnected,
                  str(kinds))
    if reconnected:
        gone = next(i for i, e in enumerate(got) if e["type"] == "disconnected")
        check_monitor(results, "after re-attach", [json.dumps(e) for e in got[gone:]], events)


def run_guest(args, work, kernel, initramfs):
    """Boots the guest against a fresh bridge server; returns the console text and what became
    of QEMU and of the server."""
    command = [args.server, "--model", MODEL, "--record-dir", str(work / "recorded")]
    for name in SCRIPTED_CHECKS:
        script = work / f"{name}.jsonl"
        script.write_text(motion_script())
        command += ["--script", f"{name}={script}"]
    with open(work / "server.log", "w") as server_log:
        server = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=server_log, text=True)
        ports = re.match(r"usbip (\d+) control (\d+)", server.stdout.readline() or "")
        if not ports:
            server.kill()
            raise Failure(f"the bridge server did not start; see {work / 'server.log'}")
        qemu_command = [
            shutil.which("qemu-system-x86_64"), "-accel", "tcg", "-m", "512", "-smp", "1",
            "-nographic", "-no-reboot", "-kernel", str(kernel / "vmlinuz"),
            "-initrd", str(initramfs),
            "-append", f"console=ttyS0 quiet panic=-1 usbip_port={ports.group(1)} "
                       f"control_port={ports.group(2)}",
            "-netdev", "user,id=n0", "-device", "virtio-net-pci,netdev=n0,romfile="]
        boot = time.monotonic()
        try:
            with open(work / "guest.log", "w") as log:
                guest = subprocess.run(qemu_command, stdout=log, stderr=subprocess.STDOUT,
                                       stdin=subprocess.DEVNULL, timeout=GUEST_TIMEOUT_S)
            qemu_status = f"QEMU exited with status {guest.returncode}"
        except subprocess.TimeoutExpired:
            qemu_status = f"QEMU did not finish within {GUEST_TIMEOUT_S} s (killed)"
        except OSError as error:
            raise Failure(f"cannot run QEMU: {error}")
        finally:
            server.terminate()
            server_status = server.wait(timeout=10)
    print(f"guest ran {time.monotonic() - boot:.1f} s; {qemu_status}")
    return (work / "guest.log").read_text(errors="replace"), qemu_status, server_status


def check_guest(args, work, console, qemu_status, server_status):
    results = Results()
    sections, notes, done = console_sections(console)
    for note in notes:
        print(f"guest: {note}")
    server_log = (work / "server.log").read_text()
    if not results.check("the bridge server ran to the end", server_status == 0,
                         f"exit status {server_status}"):
        print(server_log[-2000:])
    if not results.check("the guest ran every check and powered off", done,
                         f"{qemu_status}; console in {work / 'guest.log'}"):
        print(console[-3000:])
    recorded = work / "recorded"

    dmesg = sections.get("dmesg", [])
    print("dmesg, enumeration:\n  " + "\n  ".join(enumeration_lines(dmesg)))
    check_identity(results, "enumeration", sections.get("identity-default", []), "256f", "c631",
                   "3Dconnexion", "SpaceMouse Pro Wireless")
    check_enumeration(results, dmesg, "256F:C631", "enumeration")
    check_kernel_quiet(results, dmesg)

    def section(name):
        if name not in sections:
            results.check(f"{name}: the guest printed its results", False, "section missing")
        return sections.get(name)

    def decoded(name):
        recording = recorded / f"{name}.device.bin"
        if not recording.exists():
            raise Failure(f"the server recorded nothing for {name} (see {work / 'server.log'})")
        return decoded_events(args.ballmouse, recording)

    if (lines := section("evdev")) is not None:
        events = decoded("evdev")
        escapes = set(re.findall(rb"\^[MQS^]", (recorded / "evdev.device.bin").read_bytes()))
        results.check("the ball's motion packets carry escaped 0D, 11, 13 and 5E bytes",
                      len(escapes) == 4, str(sorted(escapes)))
        check_evdev(results, lines, events)
    if (lines := section("monitor")) is not None:
        check_monitor(results, "monitor --hid", lines, decoded("monitor"))
    if (lines := section("spacenavd")) is not None:
        check_spacenavd(results, lines, decoded("spacenavd"))
    if (lines := section("led")) is not None:
        sent = (recorded / "led.bridge.bin").read_bytes()
        # docs/bridge.md §4.4, docs/protocols.md §1.6: on a 4000 the LED going on is one beep,
        # the command S and its CR, sent once as a command of its own.
        commands = [command + b"\r" for command in sent.split(b"\r")[:-1]]
        results.check("LED report: the emulated ball receives the beep command S<CR>",
                      commands.count(b"S\r") == 1 and "written 04 01" in lines,
                      f"the bridge sent {sent!r} after the report")
    if (lines := section("reattach")) is not None:
        check_reattach(results, lines, decoded("reattach"), server_log)
    if (lines := section("generic")) is not None:
        results.check("generic: `ballmouse bridge set personality generic` re-enumerates",
                      "hidraw0 gone" in lines and "hidraw0 back" in lines, "; ".join(lines))
        check_identity(results, "generic", sections.get("identity-generic", []), "1209", "0001",
                       "ballmouse", "ballmouse bridge (test ID)")
        check_enumeration(results, dmesg, "1209:0001", "generic")
    return results


def guest_test(description, options, modules, flavour, build, boot, check):
    """What every guest test does around its own steps: its options (each required) and the
    kernel cache's, QEMU and the kernel with `modules` (fetch_kernel), the initramfs that `build`
    makes, the guest that `boot` runs and what `check` makes of it. Returns the exit status."""
    parser = argparse.ArgumentParser(description=description)
    for option in options:
        parser.add_argument(option, required=True)
    parser.add_argument("--cache", default=os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "ballmouse",
        "linux-usb"))
    args = parser.parse_args()
    started = time.monotonic()
    try:
        if shutil.which("qemu-system-x86_64") is None:
            raise Failure("qemu-system-x86_64 is not installed (qemu-system-x86, "
                          "scripts/setup.sh)")
        work = pathlib.Path(args.workdir).resolve()
        shutil.rmtree(work, ignore_errors=True)
        work.mkdir(parents=True)

        abi, kernel = fetch_kernel(pathlib.Path(args.cache), modules, flavour)
        initramfs = build(args, kernel, abi, work)
        print(f"prepared in {time.monotonic() - started:.1f} s")
        results = check(args, work, *boot(args, work, kernel, initramfs))
    except Failure as failure:
        print(f"FAIL: {failure}")
        return 1
    print(f"{results.passed} passed, {results.failed} failed, "
          f"in {time.monotonic() - started:.1f} s")
    return 0 if results.failed == 0 and results.passed > 0 else 1


def main():
    return guest_test(__doc__, ["--server", "--attach", "--evdev-dump", "--ballmouse",
                                "--spnav-client", "--init", "--workdir"],
                      MODULES, "", build_initramfs, run_guest, check_guest)


if __name__ == "__main__":
    sys.exit(main())
