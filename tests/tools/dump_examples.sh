#!/usr/bin/env bash
# Bit-for-bit dump of what the CLI computes on every example (issue 21: a refactor of the belt
# evaluation kernel must leave these unchanged). Usage:
#   tests/tools/dump_examples.sh CLI OUT_DIR     then   cmp -r OUT_A OUT_B  (or diff -r)
# Writes, per example: belt and arm reports (JSON) and their --csv series, and the tune,
# robustness and compare-shapers JSON reports, each with its exit status. Timing keys
# (compute_seconds and other *_seconds of wall time) are removed; everything else is kept as
# printed (%.17g), so any change of a computed value shows.
set -u
cli=${1:?usage: dump_examples.sh CLI OUT_DIR}
out=${2:?usage: dump_examples.sh CLI OUT_DIR}
here=$(cd "$(dirname "$0")" && pwd)
examples=${EXAMPLES:-$here/../../resources/examples}
mkdir -p "$out"
strip() {  # drop wall-time keys from a JSON document (other text passes unchanged)
  python3 -c '
import json, sys
text = sys.stdin.read()
try:
    doc = json.loads(text)
except ValueError:
    sys.stdout.write(text); sys.exit(0)
def walk(x):
    if isinstance(x, dict):
        return {k: walk(v) for k, v in x.items()
                if k not in ("compute_seconds", "elapsed_seconds", "wall_seconds")}
    if isinstance(x, list):
        return [walk(v) for v in x]
    return x
# repr of floats is the shortest round trip: equal text iff equal doubles.
json.dump(walk(doc), sys.stdout, indent=1, sort_keys=True)
sys.stdout.write("\n")'
}
run() {  # name, then the command line
  local name=$1
  shift
  "$@" >"$out/$name.json.raw" 2>"$out/$name.stderr"
  echo $? >"$out/$name.rc"
  strip <"$out/$name.json.raw" >"$out/$name.json"
  rm -f "$out/$name.json.raw"
  # stderr may carry timings (progress): keep only its lines without digits-with-"s" timing
  sed -i -E '/[0-9] ?s\b.*(elapsed|took)/d' "$out/$name.stderr"
}
for f in "$examples"/*.json; do
  b=$(basename "$f" .json)
  run "$b.belt" "$cli" belt "$f" --csv "$out/$b.belt.csv"
  for m in zoh none; do
    run "$b.belt-$m" "$cli" belt "$f" --compensation "$m" --csv "$out/$b.belt-$m.csv"
  done
  run "$b.belt-nocsv" "$cli" belt "$f"
  run "$b.arm" "$cli" arm "$f" --csv "$out/$b.arm.csv"
  run "$b.tune" "$cli" tune "$f" --json --points 9 --max-limits --threads 1
  run "$b.robustness" "$cli" robustness "$f" --points 11 --monte-carlo 8 --threads 1
  run "$b.robustness2" "$cli" robustness "$f" --param K_L --param J_L --points 5 --threads 1
  run "$b.compare-shapers" "$cli" compare-shapers "$f" --points 11
  # Multi-axis projects: the studies of each axis (as the multi run runs it).
  for a in $(python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))
print(" ".join(x.get("name","") for x in d.get("axes",[])))' "$f"); do
    run "$b.$a.tune" "$cli" tune "$f" --axis "$a" --json --points 9 --threads 1
    run "$b.$a.robustness" "$cli" robustness "$f" --axis "$a" --points 11 --threads 1
  done
done
