#!/bin/sh
# /init of the uhid test guest (docs/testing.md §6.11): loads uhid and the HID modules, runs
# `ballmouse serve` on ttyS1, the 16550 UART whose other end is the host's emulated ball, and
# runs each check's programs. Like init.sh it judges nothing: output goes to the console
# between "@@begin NAME" and "@@end NAME". "@@play NAME" asks the host to start the ball's
# script NAME (a fresh `ballmouse emulate`), "@@mark NAME" to record what the ball receives from
# then on as NAME, "@@unplug" to close the serial line's chardev.
export PATH=/bin:/usr/bin:/usr/sbin HOME=/
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev

. /functions.sh

# Asks the host to play script $1 on a fresh ball, and waits until serve has initialised it.
found=0
play() {
  echo "@@play $1"
  found_again "$1"
}
found_again() {
  found=$((found + 1))
  if wait_for_text /tmp/serve.txt 20 "initialised" $found; then
    note "found $1"
  else
    note "serve did not find the ball ($1)"
  fi
}

while read -r module; do
  insmod "/modules/$module" || note "insmod $module failed"
done < /modules/order
mkdir -p /run /tmp
ln -s ../run /var/run

# 1. serve creates the device; hid-generic binds it.
ballmouse serve --serial /dev/ttyS1 --config /tmp/serve.conf 2> /tmp/serve.txt &
serve=$!
if wait_for /dev/hidraw0 10; then note "hidraw0 present"; else note "no hidraw0"; fi
begin identity
grep -E '^HID_(ID|NAME|UNIQ|PHYS)=' /sys/class/hidraw/hidraw0/device/uevent
end identity

# 2. evdev and our HID reader, at once, on the same script (motion from 3.5 s, for 2.4 s).
begin evdev
evdev_dump "SpaceMouse" 10 > /tmp/evdev.txt &
dump=$!
ballmouse monitor --hid /dev/hidraw0 --json --duration 10 > /tmp/monitor.txt 2>&1 &
monitor=$!
wait_for_text /tmp/evdev.txt 5 ready
wait_for_text /tmp/monitor.txt 5 '"type":"connected"'
play evdev
wait $dump $monitor
cat /tmp/evdev.txt
end evdev
begin monitor
cat /tmp/monitor.txt
end monitor

# 3. A setting through feature report 0x42, and what it does to the reports.
begin settings
ballmouse bridge set sensitivity 0.5 2>&1 && echo "set done"
ballmouse bridge get 2>&1 | sed 's/^/get /'
ballmouse monitor --hid /dev/hidraw0 --json --duration 9 > /tmp/settings.txt 2>&1 &
wait_for_text /tmp/settings.txt 5 '"type":"connected"'
play settings
# The LED output report through hidraw: the ball is to hear a beep.
echo "@@mark led"
usleep 300000
printf '\004\001' | dd of=/dev/hidraw0 bs=2 count=1 2>/dev/null && echo "written 04 01"
usleep 500000
echo "@@mark after-led"
printf '\004\000' | dd of=/dev/hidraw0 bs=2 count=1 2>/dev/null
wait $!
cat /tmp/settings.txt
sed 's/^/file /' /tmp/serve.conf
ballmouse bridge reset 2>&1 && echo "reset done"
end settings

# 4. The serial line's chardev closed for 4 s and restored while the ball plays on: serve
# counts it gone, then finds it again by itself; the script's motion comes after that. Our HID
# reader (through hidraw) and spacenavd with no configuration (through evdev, which it grabs)
# with a libspnav client read it at once.
begin reattach
(cd / && exec spacenavd -d -v -l /tmp/spacenavd.log) &
daemon=$!
wait_for /run/spnav.sock 10 || note "spacenavd did not open its socket"
spnav_client 21 > /tmp/spnav.txt 2>&1 &
client=$!
ballmouse monitor --hid /dev/hidraw0 --json --duration 21 > /tmp/reattach.txt 2>&1 &
monitor=$!
wait_for_text /tmp/reattach.txt 5 '"type":"connected"'
play reattach
echo "@@unplug"
found_again reattach
wait $client $monitor
kill $daemon
wait $daemon
cat /tmp/reattach.txt
kill -0 $serve && echo "serve still running"
end reattach
begin spacenavd
cat /tmp/spnav.txt
sed 's/^/log /' /tmp/spacenavd.log
end spacenavd

begin serve
kill $serve
wait $serve
echo "serve exit $?"
cat /tmp/serve.txt
end serve
begin dmesg
dmesg -r
end dmesg
echo "@@done"
poweroff -f
