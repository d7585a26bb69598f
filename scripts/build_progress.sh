#!/usr/bin/env bash
# Condenses ninja's "[n/N] ..." lines (make build off a terminal) to "building (n/N)" at the
# first step, every tenth of the build and the last; everything else (warnings, errors) passes.
# Bash reads a pipe line by line, so each line is printed as the build reaches it (an awk filter
# such as Debian's mawk reads its input in blocks and would print in bursts).
re='^\[([0-9]+)/([0-9]+)\] '
while IFS= read -r line; do
  if [[ $line =~ $re ]]; then
    n=${BASH_REMATCH[1]} total=${BASH_REMATCH[2]}
    (( n == 0 )) && continue  # ninja re-checking its globs, before any work
    tenth=$(( total / 10 )); (( tenth < 1 )) && tenth=1
    if (( n == 1 || n == total || n % tenth == 0 )); then echo "building ($n/$total)"; fi
  elif [[ $line != "ninja: no work to do." ]]; then
    printf '%s\n' "$line"
  fi
done
