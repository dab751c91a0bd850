#!/usr/bin/env bash
# Reflex sets of the patient conditions (gait issue, DESIGN §3). A condition keeps the healthy gains
# if it walks 20 s with them (exact initial state and two noise seeds); otherwise it is
# re-optimized from them with the patient objective (walk at all, keep the impairment's shape):
#   A. search: 10 s walks, nominal initial state only, wide steps (25 % of each gain);
#   B. robustness: 20 s walks, two variants (nominal + a perturbed initial state), small steps;
# and that set is committed as params/reflex/<condition>.yaml.
# Usage (from the repository root): tools/patient_gaits.sh [CONDITION ...]   (NTHREAD=1 to run two at once)
set -euo pipefail
BIN=${BIN:-.venv/bin}
NTHREAD=${NTHREAD:-2}
CONDITIONS=${*:-short_hamstring weak_hamstring weak_iliopsoas short_hamstring_0.9 weak_hamstring_0.4 weak_hamstring_0.8+short_hamstring_0.9 short_iliopsoas_0.7}
OUT=runs/reflex/patients
mkdir -p "$OUT"
walks_20s() {  # $1 condition, $2 reflex file: exit 0 when every seed walks 20 s
  for seed in none 1 2; do
    args=(--condition "$1" --reflex "$2" --duration 20 --json)
    [ "$seed" != none ] && args+=(--seed "$seed")
    result=$("$BIN/exo-gait" walk "${args[@]}")  # (not piped into grep -q: pipefail + SIGPIPE)
    [[ $result == *'"fell": false'* ]] || return 1
  done
}
for c in $CONDITIONS; do
  if walks_20s "$c" params/reflex/healthy.yaml; then
    echo "$c: walks 20 s with the healthy gains"
    rm -f "params/reflex/$c.yaml"
    continue
  fi
  echo "$c: falls with the healthy gains; re-optimizing from them"
  "$BIN/exo-gait" optimize-reflex --condition "$c" --objective patient --init params/reflex/healthy.yaml \
    --generations 60 --popsize 24 --seed 1 --duration 10 --variants 1 --rel-std 0.25 --nthread "$NTHREAD" \
    --out "$OUT/$c.search.yaml"
  "$BIN/exo-gait" optimize-reflex --condition "$c" --objective patient --init "$OUT/$c.search.yaml" \
    --generations 20 --popsize 16 --seed 2 --duration 20 --variants 2 --rel-std 0.05 --nthread "$NTHREAD" \
    --out "$OUT/$c.yaml"
  cp "$OUT/$c.yaml" "params/reflex/$c.yaml"
  if walks_20s "$c" "params/reflex/$c.yaml"; then echo "$c: re-optimized set walks 20 s"; else echo "$c: STILL FALLS"; fi
done
