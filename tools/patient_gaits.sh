#!/usr/bin/env bash
# Reflex sets of the seven patient conditions (gait issue, DESIGN §3): a condition keeps the healthy
# gains if it walks 20 s with them (under small initial-state noise too); otherwise it is
# re-optimized from them with the patient objective (walk at all, keep the impairment's shape) and
# that set is committed as params/reflex/<condition>.yaml. Run from the repository root.
set -euo pipefail
BIN=${BIN:-.venv/bin}
GENERATIONS=${GENERATIONS:-40}
CONDITIONS=${*:-short_hamstring weak_hamstring weak_iliopsoas short_hamstring_0.9 weak_hamstring_0.4 weak_hamstring_0.8+short_hamstring_0.9 short_iliopsoas_0.7}
mkdir -p runs/reflex
walks_20s() {  # $1 condition, $2 reflex file: exit 0 when every seed walks 20 s
  for seed in none 1 2; do
    args=(--condition "$1" --reflex "$2" --duration 20 --json)
    [ "$seed" != none ] && args+=(--seed "$seed")
    "$BIN/exo-gait" walk "${args[@]}" | grep -q '"fell": false' || return 1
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
    --generations "$GENERATIONS" --popsize 16 --seed 1 --duration 20 --rel-std 0.05 --out "runs/reflex/$c.yaml"
  cp "runs/reflex/$c.yaml" "params/reflex/$c.yaml"
  walks_20s "$c" "params/reflex/$c.yaml" && echo "$c: re-optimized set walks 20 s" || echo "$c: STILL FALLS after $GENERATIONS generations"
done
