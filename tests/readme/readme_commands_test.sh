#!/usr/bin/env bash
# Every `build/bin/sensepath` command of README.md, as written, from a folder laid out like the
# repository root (build/bin, experiments/ with its examples), and the Slurm script the README
# prints equal to experiments/examples/sweep.sh. The README is the source: commands are read
# from its indented code blocks (a trailing backslash continues a line, "  # ..." is a
# comment). The figure databases that commands read after `make figures` are made first by the
# reduced figure configs, one scenario each.
#   readme_commands_test.sh SOURCE_DIR SENSEPATH_BIN WORK_DIR
set -euo pipefail
src=$1 bin=$2 work=$3
rm -rf "$work"
mkdir -p "$work/build/figures/data"
ln -s "$(dirname "$bin")" "$work/build/bin"
ln -s "$src/experiments" "$work/experiments"
cd "$work"

# The Slurm script of the README is the shipped one.
awk '/^```bash$/{on=1; next} /^```$/{on=0} on' "$src/README.md" > readme-sweep.sh
diff readme-sweep.sh "$src/experiments/examples/sweep.sh" \
  || { echo "README's Slurm script differs from experiments/examples/sweep.sh" >&2; exit 1; }

for name in comparison step-size validation-narrow target-count continuum; do
  build/bin/sensepath experiment "experiments/configs/figures/quick/$name.yaml" --jobs 2 \
    --max-scenarios 1 --time-limit 0.2 --db "build/figures/data/$name.sqlite" 2> /dev/null
done

mapfile -t commands < <(awk '
  /^    / {
    line = substr($0, 5)
    if (cont != "") { cmd = cmd " " line } else if (line ~ /(^|\| )build\/bin\/sensepath /) { cmd = line } else { next }
    if (cmd ~ /\\$/) { sub(/\\$/, "", cmd); cont = 1; next }
    cont = ""
    sub(/  +#.*$/, "", cmd)
    print cmd
    next
  }
  { cont = "" }' "$src/README.md")
[[ ${#commands[@]} -ge 20 ]] || { echo "found only ${#commands[@]} README commands" >&2; exit 1; }
failed=0
for cmd in "${commands[@]}"; do
  if ! timeout 300 bash -c "$cmd" > out.txt 2> err.txt; then
    echo "README command failed: $cmd" >&2
    head -5 err.txt >&2
    failed=$((failed + 1))
  fi
done
echo "$((${#commands[@]} - failed)) passed, $failed failed"
[[ $failed -eq 0 ]]
