#!/bin/sh
# Frames per second of the window, for comparing picture settings or builds in one run:
#   xvfb-run -a -s '-screen 0 1024x768x24' bench/window_fps.sh ROUNDS 'LABEL|COMMAND' ...
# Each COMMAND (an a3 command line without --quit-after) runs for 60 and then 660 frames, in
# turns with the others, ROUNDS times; the rate is 600 frames over the difference of the two
# wall times, so that starting the program and building its scene do not count.
rounds=$1
shift
now() { date +%s.%N; }
i=1
while [ "$i" -le "$rounds" ]; do
  for candidate in "$@"; do
    label=${candidate%%|*}
    command=${candidate#*|}
    t0=$(now)
    sh -c "$command --quit-after 60" >/dev/null 2>&1
    t1=$(now)
    sh -c "$command --quit-after 660" >/dev/null 2>&1
    t2=$(now)
    awk -v l="$label" -v r="$i" -v a="$t0" -v b="$t1" -v c="$t2" \
      'BEGIN { printf "%-12s round %d: %.0f fps\n", l, r, 600 / ((c - b) - (b - a)) }'
  done
  i=$((i + 1))
done
