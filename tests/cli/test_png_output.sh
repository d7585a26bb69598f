# --png-every N --png-dir DIR draws the assembly at step 0 and every N-th step (cairo,
# platform/outputs/png_output.cpp). A PNG decoder in python3 (zlib and struct only) reads the images back
# and the checks are on what they show: the domain's longer side is --png-size pixels; at every
# disc's centre (the VTK output of the same step) the pixel has the disc's speed colour on the
# viridis scale, and far from every disc the domain is white; the column boundaries are where the
# final state (--state-out) puts them; the header and the legend carry text; two runs give the
# same bytes; the debugger draws the float reference beside the hardware; several boards mark the
# board boundary; bad options and outputs fail and leave no file.
source "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null || { echo "python3 missing: skipped"; exit 77; }
CFG=(--config "$SRC/configs/small.ini" --set run.steps=10 --no-software -q)

cat > "$WORK/png.py" <<'PY'
import struct, sys, zlib
def decode(path):
    b = open(path, "rb").read()
    assert b[:8] == b"\x89PNG\r\n\x1a\n", "no PNG signature"
    pos, idat, ihdr, types = 8, b"", None, []
    while pos < len(b):
        n, t = struct.unpack(">I4s", b[pos:pos + 8])
        data = b[pos + 8:pos + 8 + n]
        crc, = struct.unpack(">I", b[pos + 8 + n:pos + 12 + n])
        assert crc == zlib.crc32(t + data), "bad CRC in " + t.decode()
        types.append(t)
        if t == b"IHDR": ihdr = struct.unpack(">IIBBBBB", data)
        if t == b"IDAT": idat += data
        pos += 12 + n
    assert types[0] == b"IHDR" and types[-1] == b"IEND", types
    w, h, depth, colour, comp, filt, inter = ihdr
    assert (depth, colour, comp, filt, inter) == (8, 2, 0, 0, 0), ihdr
    raw = zlib.decompress(idat)   # checks the Adler-32
    stride = 3 * w
    assert len(raw) == h * (stride + 1), "IDAT holds %d bytes, want %d" % (len(raw), h * (stride + 1))
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            c = prev[i - 3] if i >= 3 else 0
            p = a + prev[i] - c
            pred = [0, a, prev[i], (a + prev[i]) // 2,
                    min((a, prev[i], c), key=lambda v: abs(p - v))][f]
            line[i] = (line[i] + pred) & 255
        rows.append([tuple(line[3 * x:3 * x + 3]) for x in range(w)])
        prev = line
    return w, h, rows
BLACK, WHITE, RED, DARK = (0, 0, 0), (255, 255, 255), (230, 30, 30), (120, 0, 0)
STOPS = [(68, 1, 84), (72, 40, 120), (62, 73, 137), (49, 104, 142), (38, 130, 142), (31, 158, 137),
         (53, 183, 121), (110, 206, 88), (253, 231, 37)]  # matplotlib's viridis at 0, 1/8, .., 1
def viridis(t):
    t = min(max(t, 0.0), 1.0) * 8
    i = min(7, int(t)); f = t - i
    return tuple(a + (b - a) * f for a, b in zip(STOPS[i], STOPS[i + 1]))
def dark(p): return sum(p) < 3 * 110  # text ink, anti-aliased
def frames(rows):
    """The domain frames, (x0, y0, x1, y1) of each black rectangle at least 32 x 16 pixels
    (the legend's bar is lower); the domain is inside, [x0 + 1, x1) x [y0 + 1, y1)."""
    h, w, out = len(rows), len(rows[0]), []
    for y in range(h - 1):
        x = 0
        while x < w:
            e = x
            while e < w and rows[y][e] == BLACK: e += 1
            if e - x >= 32 and rows[y + 1][x + 1] != BLACK:  # a top edge
                y1 = y + 1
                while y1 < h and rows[y1][x] == BLACK and rows[y1][e - 1] == BLACK and rows[y1][x + 1] != BLACK:
                    y1 += 1
                if y1 < h and y1 - y > 16 and all(rows[y1][i] == BLACK for i in range(x, e)):
                    out.append((x, y, e - 1, y1))
            x = max(e, x + 1)
    return out
PY

"$PLATFORM" "${CFG[@]}" --png-every 5 --png-dir "$WORK/png" --png-size 400 --png-speed-max 1.5 \
  --state-out "$WORK/s.txt" --vtk-every 10 --vtk-dir "$WORK/vtk" --report "$WORK/r.json" \
  2> "$WORK/log" || fail "run with --png-every failed: $(tail -3 "$WORK/log")"
for s in 0 5 10; do [ -f "$(printf "$WORK/png/step_%08d.png" $s)" ] || fail "no image of step $s"; done
[ "$(ls "$WORK/png" | wc -l)" -eq 3 ] || fail "files other than steps 0, 5, 10: $(ls "$WORK/png")"
bounds=$(sed -n 's/^boundaries //p' "$WORK/s.txt")
python3 - "$WORK/png.py" "$WORK/png/step_00000010.png" "$bounds" "$WORK/vtk/step_00000010.vtk" "$WORK/r.json" \
  <<'PY' || fail "the image of step 10 is wrong (above)"
import json, math, re, sys
exec(open(sys.argv[1]).read())
w, h, rows = decode(sys.argv[2])
f = frames(rows)
assert len(f) == 1, "want one domain frame, found %s" % f
x0, y0, x1, y1 = f[0]
wd, hd = x1 - x0 - 1, y1 - y0 - 1
print("image %dx%d, domain %dx%d px at (%d, %d)" % (w, h, wd, hd, x0 + 1, y0 + 1))
assert max(wd, hd) == 400, "the domain's longer side is %d px, not --png-size 400" % max(wd, hd)
inner = [rows[y][x] for y in range(y0 + 1, y1) for x in range(x0 + 1, x1)]
discs = [p for p in inner if p not in (WHITE, RED, DARK, BLACK)]
colours = set(discs)
print("%d of %d pixels disc-coloured, %d colours" % (len(discs), len(inner), len(colours)))
assert len(discs) > 0.4 * len(inner), "too few disc pixels"
assert len(colours) >= 3, "the discs do not show different speeds"
assert all(abs(p[0] - p[2]) > 20 or p[1] > 100 for p in colours), "a disc colour is grey"
# Column boundaries: the state's boundaries (pos raw, the last one the domain's width) scaled to
# the frame, against the red pixels of a row in the middle.
b = [int(v) for v in sys.argv[3].split()]
want = [int(v / b[-1] * wd) for v in b[1:-1]]
y = (y0 + y1) // 2
red = [x - x0 - 1 for x in range(x0 + 1, x1) if rows[y][x] == RED]
print("%d boundaries, red at %s" % (len(want), red))
assert all(any(abs(r - x) <= 1 for r in red) for x in want), "a boundary without a red line"
assert all(any(abs(r - x) <= 1 for x in want) for r in red), "a red line without a boundary"
# The red lines run the whole height of the domain.
for x in red: assert all(rows[yy][x0 + 1 + x] == RED for yy in range(y0 + 1, y1)), "broken line at %d" % x
# The discs where the particles are: the VTK file of step 10 gives their centres (m) and speeds;
# the scale is the domain's width in pixels over its width in m (the last boundary, in position
# LSB of the configuration's pos_frac_bits, of diameters of twice its radius).
cfg = json.load(open(sys.argv[5]))["config"]
frac = int(re.search(r"^pos_frac_bits = (\d+)$", cfg, re.M).group(1))
radius = float(re.search(r"^radius = (\S+)$", cfg, re.M).group(1))
s = wd / (b[-1] * 2.0 ** -frac * 2 * radius)
vtk = open(sys.argv[4]).read().split("\n")
n = int(vtk[4].split()[1])
xy = [tuple(map(float, l.split()[:2])) for l in vtk[5:5 + n]]
k = vtk.index("SCALARS speed double 1") + 2
speed = [float(v) for v in vtk[k:k + n]]
height_m = hd / s
centres = [((x0 + 1) + x * s, (y0 + 1) + (height_m - y) * s) for x, y in xy]
r_px = radius * s
print("%d discs of radius %.2f px" % (n, r_px))
assert r_px > 2, "discs too small to check"
good = checked = 0
for (cx, cy), v in zip(centres, speed):
    px, py = int(cx), int(cy)
    if not (x0 < px < x1 and y0 < py < y1) or rows[py][px] in (RED, DARK): continue
    checked += 1
    good += max(abs(a - c) for a, c in zip(rows[py][px], viridis(v / 1.5))) <= 6
print("%d of %d disc centres in their speed colour" % (good, checked))
assert checked > 0.9 * n and good >= 0.99 * checked, "discs not drawn where the particles are"
# Far from every disc (one pixel beyond its edge) the domain is white, but on the red lines.
cell = int(2 * r_px) + 2
grid = {}
for cx, cy in centres: grid.setdefault((int(cx) // cell, int(cy) // cell), []).append((cx, cy))
empty = bad = 0
for y in range(y0 + 1, y1):
    for x in range(x0 + 1, x1):
        near = [c for i in (-1, 0, 1) for j in (-1, 0, 1) for c in grid.get((x // cell + i, y // cell + j), [])]
        if all(math.hypot(x + 0.5 - cx, y + 0.5 - cy) > r_px + 1 for cx, cy in near):
            empty += 1
            bad += rows[y][x] not in (WHITE, RED)
print("%d pixels away from every disc, %d of them not white" % (empty, bad))
assert empty > 1000 and bad == 0, "paint away from the discs"
# Text: the header above the frame and the legend's labels right of the colour bar.
head = sum(dark(rows[y][x]) for y in range(0, y0) for x in range(w))
legend = [y for y in range(y1 + 2, h) if any(p not in (WHITE, BLACK) and abs(p[0] - p[2]) > 40 for p in rows[y])]
bar_end = max(x for y in legend for x in range(w) if abs(rows[y][x][0] - rows[y][x][2]) > 40 and rows[y][x] != RED)
labels = sum(dark(rows[y][x]) for y in range(y1 + 2, h) for x in range(bar_end + 3, w))
print("text pixels: header %d, legend labels %d" % (head, labels))
assert head > 100 and labels > 100, "no header or legend text"
PY
pass "step 10: $(python3 -c "
import sys; exec(open('$WORK/png.py').read()); w, h, r = decode('$WORK/png/step_00000010.png'); print('%dx%d' % (w, h))"), discs coloured, boundaries where the state has them"

"$PLATFORM" "${CFG[@]}" --png-every 5 --png-dir "$WORK/png2" --png-size 400 --png-speed-max 1.5 2>/dev/null || fail "second run failed"
for s in 0 5 10; do
  n=$(printf "step_%08d.png" $s)
  cmp -s "$WORK/png/$n" "$WORK/png2/$n" || fail "two runs gave different bytes for $n"
done
pass "two runs give identical images"

# The debugger: hardware (with boundaries) left, reference (without) right, same size.
"$PLATFORM" "${CFG[@]}" --png-every 10 --png-dir "$WORK/dbg" --png-size 300 --debugger "$WORK/d.csv" \
  2>/dev/null || fail "debugger run failed"
python3 - "$WORK/png.py" "$WORK/dbg/step_00000010.png" <<'PY' || fail "the debugger image is wrong"
import sys
exec(open(sys.argv[1]).read())
w, h, rows = decode(sys.argv[2])
f = sorted(frames(rows))
assert len(f) == 2, "want two frames, found %s" % f
(a, b) = f
assert (a[2] - a[0], a[3] - a[1]) == (b[2] - b[0], b[3] - b[1]) and a[1] == b[1], "panels differ: %s" % f
def count(fr, colour):
    return sum(rows[y][x] == colour for y in range(fr[1] + 1, fr[3]) for x in range(fr[0] + 1, fr[2]))
print("hardware red %d, reference red %d" % (count(a, RED), count(b, RED)))
assert count(a, RED) > 0 and count(b, RED) == 0, "boundaries belong to the hardware panel only"
assert sum(rows[y][x] not in (WHITE, BLACK) for y in range(b[1] + 1, b[3]) for x in range(b[0] + 1, b[2])) > 0, "empty reference"
PY
pass "--debugger: hardware and reference side by side"

# Several boards: images at the same steps, the board boundary drawn.
"$PLATFORM" "${CFG[@]}" --set platform.boards=2 --png-every 10 --png-dir "$WORK/mb" --png-size 300 \
  2>/dev/null || fail "2-board run failed"
[ -f "$WORK/mb/step_00000010.png" ] && [ -f "$WORK/mb/step_00000000.png" ] || fail "2 boards: images missing"
python3 - "$WORK/png.py" "$WORK/mb/step_00000010.png" <<'PY' || fail "no board boundary"
import sys
exec(open(sys.argv[1]).read())
w, h, rows = decode(sys.argv[2])
x0, y0, x1, y1 = frames(rows)[0]
assert sum(rows[(y0 + y1) // 2][x] == DARK for x in range(x0, x1)) == 3, "want one 3-pixel board boundary"
PY
pass "two boards: images of steps 0 and 10 with the board boundary"

# Bad options: exit 2, a message naming the option and the allowed values, no directory made.
bad() {  # bad "expected text" args...
  local want=$1; shift
  set +e
  local out; out=$("$PLATFORM" "${CFG[@]}" "$@" 2>&1); local rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$*: exit $rc, want 2"
  echo "$out" | grep -qF -- "$want" || fail "$*: message lacks '$want': $out"
  pass "$* refused: $(echo "$out" | grep -m1 dem_platform | cut -c1-120)"
}
bad "--png-every '0': allowed: 1 .. " --png-every 0 --png-dir "$WORK/no1"
bad "--png-every '-3': allowed: 1 .. " --png-every -3 --png-dir "$WORK/no1"
bad "--png-every needs --png-dir DIR" --png-every 5
bad "--png-dir needs --png-every N (N >= 1)" --png-dir "$WORK/no1"
bad "--png-size '16': allowed: 32 .. 8192" --png-every 5 --png-dir "$WORK/no1" --png-size 16
bad "--png-speed-max '-1': allowed: 0 .. " --png-every 5 --png-dir "$WORK/no1" --png-speed-max -1
[ ! -e "$WORK/no1" ] || fail "a refused run created the directory"
touch "$WORK/file"
bad "--png-dir '$WORK/file/png'" --png-every 5 --png-dir "$WORK/file/png"

# A full disk: the first image does not fit; no step_*.png and no .tmp remain.
mkdir "$WORK/full"
set +e
out=$( (trap '' XFSZ; ulimit -f 20; exec "$PLATFORM" "${CFG[@]}" --png-every 5 --png-dir "$WORK/full") 2>&1); rc=$?
set -e
[ $rc -ne 0 ] || fail "full disk: exit code 0"
echo "$out" | grep -qF "File too large" || fail "full disk: unclear message: $out"
[ -z "$(ls "$WORK/full")" ] || fail "full disk: left $(ls "$WORK/full")"
pass "full disk (exit $rc): $(echo "$out" | grep -m1 dem_platform | cut -c1-120)"
