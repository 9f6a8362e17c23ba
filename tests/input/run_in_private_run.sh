#!/bin/sh
# Runs a program in a private mount namespace with a tmpfs over /run, so that a spacenavd it
# starts can bind its fixed /run/spnav.sock without touching the machine's (docs/testing.md §7.1).
# Root needs only a mount namespace; anyone else gets a user namespace around it.
set -e
if [ "$(id -u)" -eq 0 ]; then
  namespace="-m"
else
  namespace="-Urm"
fi
exec unshare $namespace --propagation private sh -c 'mount -t tmpfs tmpfs /run && exec "$@"' sh "$@"
