#!/usr/bin/env bash
# Reflex sets of the patient conditions (gait issue, DESIGN §3). The thesis's patients keep the
# healthy low-level controller, so a condition keeps params/reflex/healthy.yaml when it walks with
# it robustly (30 s from the exact start and for noise seeds 1-20 at 0.02 rad). Otherwise it is
# re-optimized from the healthy gains with the patient objective (walk at all, keep the
# impairment's shape) plus a proximity term that keeps every gain close to the healthy one:
#   A. search: 8 s walks, exact start + one perturbed start, delay jitter, wide steps (25 %);
#   B. robustness: 8 s walks, 9 perturbed walks per candidate (initial noise 0.025 rad drawn anew
#      each generation, ±2 ms delay jitter, ±5 N·s pushes), scored by their 75th percentile;
# and that set is committed as params/reflex/<condition>.yaml.
# Usage (from the repository root): tools/patient_gaits.sh [CONDITION ...]   (NTHREAD=1 to run two at once)
set -euo pipefail
BIN=${BIN:-.venv/bin}
NTHREAD=${NTHREAD:-2}
CONDITIONS=${*:-short_hamstring weak_hamstring weak_iliopsoas short_hamstring_0.9 weak_hamstring_0.4 weak_hamstring_0.8+short_hamstring_0.9 short_iliopsoas_0.7}
OUT=runs/reflex/patients
HEALTHY=params/reflex/healthy.yaml
mkdir -p "$OUT"
robust() {  # $1 condition, $2 reflex file: exit 0 when the exact start and seeds 1-20 at 0.02 walk 30 s
  local exact noisy
  exact=$("$BIN/exo-gait" walk --condition "$1" --reflex "$2" --duration 30 --json)
  noisy=$("$BIN/exo-gait" robustness --condition "$1" --reflex "$2" --seeds 1-20 --noise 0.02 --duration 30 --json)
  echo "$1 with $2: $(echo "$noisy" | tr -d '\n ' | grep -o '"falls":[0-9]*') of 20 noisy walks fall"
  [[ $exact == *'"fell": false'* && $noisy == *'"falls": 0,'* ]]
}
for c in $CONDITIONS; do
  if robust "$c" "$HEALTHY"; then
    echo "$c: walks with the healthy gains"
    rm -f "params/reflex/$c.yaml"
    continue
  fi
  echo "$c: falls with the healthy gains; re-optimizing from them"
  "$BIN/exo-gait" optimize-reflex --condition "$c" --objective patient --init "$HEALTHY" \
    --proximity 10 --proximity-to "$HEALTHY" \
    --generations 25 --popsize 16 --seed 1 --duration 8 --variants 2 --init-noise 0.02 --delay-jitter 0.002 \
    --rel-std 0.25 --nthread "$NTHREAD" --out "$OUT/$c.search.yaml"
  "$BIN/exo-gait" optimize-reflex --condition "$c" --objective patient --init "$OUT/$c.search.yaml" \
    --proximity 10 --proximity-to "$HEALTHY" \
    --generations 20 --popsize 12 --seed 2 --duration 8 --variants 9 --init-noise 0.025 --delay-jitter 0.002 \
    --push 5 --aggregate q75 --resample --rel-std 0.05 --nthread "$NTHREAD" --out "$OUT/$c.yaml"
  # the distribution mean often generalizes better than the best sample; commit only a robust set
  if robust "$c" "$OUT/$c.mean.yaml"; then best="$OUT/$c.mean.yaml"
  elif robust "$c" "$OUT/$c.yaml"; then best="$OUT/$c.yaml"
  else echo "$c: STILL FALLS; params/reflex/$c.yaml left as it was"; continue; fi
  cp "$best" "params/reflex/$c.yaml"
  echo "$c: re-optimized set ($best) is robust"
done
