# Flattens a demvp JSON report (one member per line, as platform/outputs/json.cpp prints it) into
# "path value" lines for numbers and strings, skipping the configuration (its text and its object), wall times and
# the run object (version, commit, command line, date, host, threads, folder: they differ run to run).
function path(   i, p) { p = ""; for (i = 1; i <= depth; i++) p = p (p == "" ? "" : ".") stack[i]; return p }
{
  line = $0
  sub(/^[ \t]+/, "", line)
  if (line ~ /^[}\]],?$/) { depth--; next }
  key = ""
  if (match(line, /^"[^"]*": /)) { key = substr(line, 2, RLENGTH - 4); line = substr(line, RLENGTH + 1) }
  else if (depth > 0 && isarr[depth]) { key = idx[depth]++ }
  if (line ~ /^[{\[]$/) {
    depth++; stack[depth] = key; isarr[depth] = (line == "["); idx[depth] = 0; next
  }
  sub(/,$/, "", line)
  p = path(); full = (p == "" ? key : p "." key)
  if (full == "config" || full ~ /^configuration\./ || full ~ /wall_time_s$/ || full ~ /^run\./) next
  print full, line
}
