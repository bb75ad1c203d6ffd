#!/usr/bin/env bash
# The paper's generated inputs after a quick figure run: every figure, caption and table that
# paper/paper.tex reads is produced and current (no TeX needed), without and with the DTSPN
# table (on the four oracle instances of tests/data/dtspn), and check-inputs refuses inputs
# that break its rules. Args: SOURCE_DIR SENSEPATH_BIN.
set -euo pipefail
src=$1
bin=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$src/experiments/plots/make-figures" --quick --bin "$bin" --out "$tmp/figs" --max-scenarios 1 \
  --time-limit 0.2 > "$tmp/figs.log" 2>&1 || { cat "$tmp/figs.log"; exit 1; }
gen=$tmp/generated
"$src/paper/make-inputs" --figures "$tmp/figs" --quick --bin "$bin" --out "$gen"
"$src/paper/check-inputs" --dir "$gen" --figures "$tmp/figs"
fail() { echo "paper_inputs_test: $*" >&2; exit 1; }
grep -q 'spDtspntrue' "$gen/numbers.tex" && fail "DTSPN table announced without --dtspn"
[[ -e $gen/dtspn.json ]] && fail "dtspn.json written without --dtspn"
grep -q "touring's mean length" "$tmp/figs/fig4_7.txt" || fail "fig4_7 lacks the continuum's limit"

# With the DTSPN folder: one table row per number of regions (the oracle folder has n = 6 and 8).
"$src/paper/make-inputs" --figures "$tmp/figs" --quick --bin "$bin" --out "$gen" \
  --dtspn "$src/tests/data/dtspn/instances" --dtspn-per-n 1 --dtspn-time-limit 2
"$src/paper/check-inputs" --dir "$gen" --figures "$tmp/figs"
grep -q 'spDtspntrue' "$gen/numbers.tex" || fail "no DTSPN table announced with --dtspn"
[[ $(grep -cE '^[0-9]+ & ' "$gen/dtspn.tex") == 2 ]] || fail "dtspn.tex: not one row for each of n = 6, 8"
grep -q 'spDtspnInstances}{2}' "$gen/numbers.tex" || fail "not 2 instances with --dtspn-per-n 1"

# A folder that is not there, or has no reference.csv: one line, exit 2.
for dir in "$tmp/none" "$tmp/figs"; do
  status=0
  "$src/paper/make-inputs" --figures "$tmp/figs" --quick --bin "$bin" --out "$tmp/other" \
    --dtspn "$dir" 2> "$tmp/err" || status=$?
  [[ $status == 2 && $(wc -l < "$tmp/err") -le 2 ]] || fail "--dtspn $dir: exit $status, $(cat "$tmp/err")"
done

# check-inputs refuses: a table row missing, a macro the text uses undefined, a stale dtspn.json.
bad=$tmp/bad
refused() { ! "$src/paper/check-inputs" --dir "$bad" > /dev/null 2>&1 || fail "check-inputs accepted $1"; }
cp -r "$gen" "$bad" && sed -i '0,/^6 & /{/^6 & /d}' "$bad/dtspn.tex" && refused "a missing DTSPN row"
rm -rf "$bad"; cp -r "$gen" "$bad" && sed -i '/spContinuumMean/d' "$bad/numbers.tex" && refused "an undefined macro"
rm -rf "$bad"; cp -r "$gen" "$bad" && sed -i '/spDtspntrue/d' "$bad/numbers.tex" && refused "a stale dtspn.json"
rm -rf "$bad"; cp -r "$gen" "$bad" && "$src/paper/check-inputs" --dir "$bad" > /dev/null || fail "copy refused"
