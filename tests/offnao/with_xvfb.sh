#!/bin/sh
# with_xvfb.sh COMMAND [ARG...]: runs COMMAND on an X server of its own, Xvfb on a free display
# number (Xvfb -displayfd picks one and says which), unix socket only, then stops the server.
# Exits with COMMAND's status; 125 if Xvfb would not start. (xvfb-run -a does the same but once
# failed here with "problem while cleaning up temporary directory", exit 5, under load.)
set -u
dir=$(mktemp -d "${TMPDIR:-/tmp}/offnao-xvfb.XXXXXX") || exit 125
Xvfb -displayfd 3 -nolisten tcp -screen 0 1280x1024x24 3>"$dir/display" 2>"$dir/log" &
server=$!
i=0
while [ ! -s "$dir/display" ] && [ $i -lt 200 ] && kill -0 $server 2>/dev/null; do
  sleep 0.05
  i=$((i + 1))
done
if [ ! -s "$dir/display" ]; then
  echo "with_xvfb.sh: Xvfb did not start:" >&2
  cat "$dir/log" >&2
  kill $server 2>/dev/null
  rm -rf "$dir"
  exit 125
fi
DISPLAY=":$(head -n 1 "$dir/display")" "$@"
rc=$?
kill $server 2>/dev/null
wait $server 2>/dev/null
rm -rf "$dir"
exit $rc
