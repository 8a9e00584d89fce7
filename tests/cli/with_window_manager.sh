#!/usr/bin/env bash
# with_window_manager.sh COMMAND...: runs COMMAND on the current X display with twm managing its
# windows (Xvfb alone has no window manager, and without one a window cannot be minimised).
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
LANG=C twm -f "$here/twmrc" 2>/dev/null &
manager=$!
# twm makes its own windows on the root once it manages the display; a window opened before that
# would stay unmanaged.
for _ in $(seq 100); do
  children=$(xwininfo -root -children 2>/dev/null | sed -n 's/^ *\([0-9]*\) child.*/\1/p')
  [[ ${children:-0} -gt 0 ]] && break
  sleep 0.05
done
"$@"
status=$?
kill "$manager" 2>/dev/null
wait "$manager" 2>/dev/null
exit $status
