#!/usr/bin/awk -f
# Condenses ninja's "[n/N] ..." lines (make build off a terminal) to "building (n/N)" at the
# first step, every tenth of the build and the last; everything else (warnings, errors) passes.
/^\[[0-9]+\/[0-9]+\] / {
  split(substr($1, 2, length($1) - 2), f, "/")
  n = f[1] + 0; total = f[2] + 0
  if (n == 0) next  # ninja re-checking its globs, before any work
  tenth = int(total / 10); if (tenth < 1) tenth = 1
  if (n == 1 || n == total || n % tenth == 0) { printf "building (%d/%d)\n", n, total; fflush() }
  next
}
/^ninja: no work to do/ { next }
{ print; fflush() }
