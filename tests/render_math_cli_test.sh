#!/usr/bin/env bash
# render --math end to end on a tiny cbox: --help lists it, a bad mode is a usage error (exit 2)
# that names the valid modes, --math highway is bitwise the default image, and exact and approx
# do change it, by far less than noise: relMSE under 1e-3 against the default (two seeds differ by
# ~3e-2 at this size; the maths alone by ~1e-13, or ~1e-4 per path whose branch it flips).
# Usage: render_math_cli_test.sh RENDER_BINARY IMGDIFF_BINARY PROJECT_DATA_DIR
set -uo pipefail
render=$1
imgdiff=$2
data=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
small=(--resolution 32x24 --spp 4 -q)
cbox=$data/scenes/cbox/cbox.xml

"$render" --help | grep -q -- '--math' || fail "--help does not describe --math"
"$render" "$cbox" "${small[@]}" --math fast --output "$tmp/bad.exr" 2>"$tmp/err.txt" >/dev/null
rc=$?
[ "$rc" = 2 ] || fail "--math fast exited $rc, expected 2"
grep -q 'exact, highway, approx' "$tmp/err.txt" || fail "the error does not name the modes: $(cat "$tmp/err.txt")"
[ -e "$tmp/bad.exr" ] && fail "a usage error wrote an image"

"$render" "$cbox" "${small[@]}" --output "$tmp/default.exr" >/dev/null || fail "default render failed"
for m in exact highway approx; do
  "$render" "$cbox" "${small[@]}" --math "$m" --output "$tmp/$m.exr" >/dev/null || fail "--math $m failed"
done
# MSE, max error and relMSE over all channels, against the default image.
metrics() { "$imgdiff" "$tmp/$1.exr" "$tmp/default.exr" | awk '$1=="all"{print $2, $6, $4}'; }
read -r mse max rel <<<"$(metrics highway)"
{ [ "$mse" = 0 ] && [ "$max" = 0 ]; } || fail "--math highway differs from the default (MSE $mse, max $max)"
for m in exact approx; do
  read -r mse max rel <<<"$(metrics "$m")"
  awk -v m="$mse" -v r="$rel" 'BEGIN { exit !(m > 0 && r < 1e-3) }' ||
    fail "--math $m: MSE $mse, relMSE $rel to the default: expected nonzero and under 1e-3"
done
echo "render_math_cli_test: ok"
