# What the guests' /init scripts share (init.sh, uhid_init.sh), sourced from /functions.sh:
# the console markers the host reads, and waits that poll instead of sleeping a fixed time.
note() { echo "@@note $*"; }
begin() { echo "@@begin $1"; }
end() { echo "@@end $1"; }

# Waits up to $2 seconds for path $1 to exist (or, with a third argument, to be gone).
wait_for() {
  i=0
  while [ $i -lt $(($2 * 10)) ]; do
    if [ -z "$3" ]; then [ -e "$1" ] && return 0; else [ -e "$1" ] || return 0; fi
    usleep 100000
    i=$((i + 1))
  done
  return 1
}

# Waits up to $2 seconds for file $1 to contain the text $3 (on at least $4 lines, default 1).
wait_for_text() {
  i=0
  while [ $i -lt $(($2 * 10)) ]; do
    [ "$(grep -c "$3" "$1" 2>/dev/null)" -ge "${4:-1}" ] && return 0
    usleep 100000
    i=$((i + 1))
  done
  return 1
}
