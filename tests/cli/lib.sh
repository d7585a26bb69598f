# Shared helpers for the command-line tests. Each test script gets the build dir and the source
# dir as arguments and exits non-zero on the first failure, saying why.
set -euo pipefail
BUILD=$(cd "${1:?build dir}" && pwd)
SRC=$(cd "${2:?source dir}" && pwd)
PLATFORM="$BUILD/platform/dem_platform"
FUNCTIONAL="$BUILD/platform/dem_functional"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/demvp-test.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
# dem_platform's default run folders (runs/NNNN) go under the current directory: the test's own.
cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { echo "ok: $*"; }
# First top-level-looking occurrence of a numeric JSON key in a report.
json_num() { grep -m1 "\"$2\":" "$1" | sed 's/.*: //; s/,$//'; }
# A key inside a named object (e.g. json_in report.json movement_update_unit busy_s).
# (The object is the first member of that name that opens an object: "configuration" has members
# such as "exchange": "host" that are not objects.)
json_in() { awk -v obj="\"$2\":" -v key="\"$3\":" '$1 == obj && $2 == "{" {f=1} f && $1 == key {v=$2; sub(/,$/, "", v); print v; exit}' "$1"; }
# A report without what differs from run to run: the run object (command line, date, host,
# threads, folder) and the wall times.
report_body() { sed '/^  "run": {/,/^  },/d' "$1" | grep -v '"wall_time_s"'; }
# awk-based float comparison: lt A B, le A B
lt() { awk -v a="$1" -v b="$2" 'BEGIN {exit !(a < b)}'; }
le() { awk -v a="$1" -v b="$2" 'BEGIN {exit !(a <= b)}'; }
