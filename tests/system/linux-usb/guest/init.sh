#!/bin/sh
# /init of the test guest (docs/testing.md §6.3): loads the USB/IP, HID and network modules,
# attaches the simulated bridge through vhci-hcd and runs each check's programs. It judges
# nothing: every check's output goes to the console between "@@begin NAME" and "@@end NAME",
# and the host compares it with what the emulated ball sent. The kernel command line gives
# usbip_port= and control_port=, the server's ports on the host (10.0.2.2).
export PATH=/bin:/usr/bin:/usr/sbin HOME=/
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev

HOST=10.0.2.2
VHCI=/sys/devices/platform/vhci_hcd.0
for word in $(cat /proc/cmdline); do
  case "$word" in
    usbip_port=*) USBIP_PORT=${word#usbip_port=} ;;
    control_port=*) CONTROL_PORT=${word#control_port=} ;;
  esac
done

. /functions.sh

server() {
  reply=$(echo "$*" | nc -w 5 $HOST "$CONTROL_PORT")
  note "server: $* -> $reply"
}

# Imports the bridge on vhci port 0, retrying while the server or the port is not ready.
attach() {
  i=0
  while [ $i -lt 20 ]; do
    usbip_attach $HOST "$USBIP_PORT" 1-1 0 && return 0
    usleep 250000
    i=$((i + 1))
  done
  return 1
}

# The identity the kernel sees: the USB device's sysfs attributes and hidraw0's HID uevent.
identity() {
  begin "$1"
  for attribute in idVendor idProduct manufacturer product serial; do
    echo "usb $attribute $(cat /sys/bus/usb/devices/1-1/$attribute 2>/dev/null)"
  done
  grep -E '^HID_(ID|NAME)=' /sys/class/hidraw/hidraw0/device/uevent | sed 's/^/hid /'
  end "$1"
}

while read -r module; do
  insmod "/modules/$module" || note "insmod $module failed"
done < /modules/order
ip link set lo up
ip link set eth0 up
ip addr add 10.0.2.15/24 dev eth0
ip route add default via $HOST
wait_for_text /sys/class/net/eth0/carrier 5 1 || note "eth0 has no carrier"
mkdir -p /run /tmp
ln -s ../run /var/run

# 1. Enumeration.
attach || note "attach failed"
if wait_for /dev/hidraw0 30; then note "hidraw0 present"; else note "no hidraw0"; fi
identity identity-default

# 2. evdev: ranges, the scripted motion and the buttons. Each script lasts 2.2 s.
begin evdev
evdev_dump "SpaceMouse" 4 > /tmp/evdev.txt &
wait_for_text /tmp/evdev.txt 5 ready
server play evdev
wait
cat /tmp/evdev.txt
end evdev

# 3. Our HID reader through hidapi's hidraw backend. It stops by --duration, not by a signal: a
# signal during its read would look like an unplug.
begin monitor
ballmouse monitor --hid /dev/hidraw0 --json --duration 6 > /tmp/monitor.txt 2>&1 &
wait_for_text /tmp/monitor.txt 5 '"type":"connected"'
server play monitor
wait
cat /tmp/monitor.txt
end monitor

# 4. spacenavd with no configuration, and a libspnav client. The ball stays still until the
# client has connected (libspnav's connect race, docs/testing.md §6.10).
begin spacenavd
(cd / && exec spacenavd -d -v -l /tmp/spacenavd.log) &
daemon=$!
wait_for /run/spnav.sock 10 || note "spacenavd did not open its socket"
spnav_client 5 > /tmp/spnav.txt 2>&1 &
client=$!
sleep 1
server play spacenavd
wait $client
kill $daemon
wait $daemon
cat /tmp/spnav.txt
sed 's/^/log /' /tmp/spacenavd.log
end spacenavd

# 5. The LED output report, written through hidraw: off (spacenavd may have left it on), then on.
begin led
printf '\004\000' | dd of=/dev/hidraw0 bs=2 count=1 2>/dev/null
usleep 300000
server mark led
printf '\004\001' | dd of=/dev/hidraw0 bs=2 count=1 2>/dev/null && echo "written 04 01"
usleep 500000
server mark after-led
end led

# 6. Unplug and replug through vhci-hcd: our HID source must find the device again by itself.
# usbhid is unbound first, which unlinks its pending interrupt URB.
begin reattach
ballmouse monitor --hid /dev/hidraw0 --json --duration 10 > /tmp/reattach.txt 2>&1 &
wait_for_text /tmp/reattach.txt 5 '"type":"connected"'
echo 1-1:1.0 > /sys/bus/usb/drivers/usbhid/unbind
if wait_for /dev/hidraw0 10 gone; then echo "hidraw0 gone"; fi
echo 0 > $VHCI/detach
wait_for_text /tmp/reattach.txt 5 '"type":"disconnected"'
attach && echo "attached again"
wait_for /dev/hidraw0 30 && echo "hidraw0 back"
wait_for_text /tmp/reattach.txt 10 '"type":"connected"' 2
server play reattach
wait
cat /tmp/reattach.txt
end reattach

# 7. The generic personality, set through the feature report: the bridge re-enumerates.
begin generic
ballmouse bridge set personality generic 2>&1
if wait_for /dev/hidraw0 10 gone; then echo "hidraw0 gone"; fi
attach && echo "attached again"
wait_for /dev/hidraw0 30 && echo "hidraw0 back"
end generic
identity identity-generic

begin dmesg
dmesg -r
end dmesg
echo "@@done"
poweroff -f
