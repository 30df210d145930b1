#!/usr/bin/env bash
# The README's main job: installs what is missing, builds the Release binary and runs the
# paper's skew-angle study on the reference long bridge (examples/skew-study): by default the
# small variant (3 angles x 2 records, about a minute), with --full the whole study (19 angles x
# 10 records of 600-s wind; see docs/performance.md for its time and ~34 GB of wind fields).
# Prints the per-angle risk table, where every result went and where the report page is.
#   scripts/main-job.sh [--full]
set -euo pipefail
cd "$(dirname "$0")/.."

study=examples/skew-study/small.yaml
case "${1:-}" in
  "") ;;
  --full) study=examples/skew-study/pipeline.yaml ;;
  *) echo "usage: scripts/main-job.sh [--full]" >&2; exit 2 ;;
esac

scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target wvbi
wvbi=build/release/bin/wvbi
name=$(basename "$study" .yaml)
out=out/$name
mkdir -p "$out"

"$wvbi" --version
echo
echo "== the skew-angle study $study (cached tasks are not re-run)"
"$wvbi" run "$study"
echo
echo "== results"
"$wvbi" status "$study" --paths
"$wvbi" regress "$study" --csv "$out"
echo
for csv in "$out"/risk*.csv; do
  echo "== peak risk ratios per beta (mean, std, max over records; paper Fig. 16): $csv"
  column -s, -t < "$csv" 2>/dev/null || cat "$csv"
done
# The report pages (one per vehicle case), copied out of the store beside the CSV files.
pages=()
while read -r id path; do
  stem=$(printf '%s' "$id" | tr -d ']' | tr '[,' '__')
  cp "$path" "$out/$stem.html"
  pages+=("$out/$stem.html")
done < <("$wvbi" status "$study" --paths | awk '$1 ~ /^page(\[|$)/ && $2 ~ /\.html$/ {print $1, $2}')
if [ ${#pages[@]} -eq 0 ]; then
  echo "main job: no report page in the store (the page step did not run?)" >&2
  exit 1
fi
echo
echo "main job: study outputs listed above (store examples/skew-study/.wvbi/, lock file"
echo "          examples/skew-study/$name.lock); per-beta risk table and key figures in $out/;"
echo "          formats in docs/formats.md, what the study finds in docs/study.md"
for page in "${pages[@]}"; do
  echo "main job: the report (self-contained HTML, open it in a browser): $page"
done
