#!/usr/bin/env bash
# The paper's generated inputs after a quick figure run: every figure, caption and table that
# paper/paper.tex reads is produced and current (no TeX needed). Args: SOURCE_DIR SENSEPATH_BIN.
set -euo pipefail
src=$1
bin=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$src/experiments/plots/make-figures" --quick --bin "$bin" --out "$tmp/figs" --max-scenarios 1 \
  --time-limit 0.2 > "$tmp/figs.log" 2>&1 || { cat "$tmp/figs.log"; exit 1; }
"$src/paper/make-inputs" --figures "$tmp/figs" --quick --bin "$bin" --out "$tmp/generated"
"$src/paper/check-inputs" --dir "$tmp/generated" --figures "$tmp/figs"
