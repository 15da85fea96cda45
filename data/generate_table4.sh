#!/usr/bin/env bash
# Regenerates data/table4_amdm.csv: amdm's own certified values for the paper's
# Table 4 (α read as the printed "β", docs/paper-errata.md §4 and §6), both thrust models.
set -euo pipefail
bin=${AMDM:-target/release/amdm}
echo "alpha,beta,lambda2,mode,model,omega,omega_lower,omega_upper,certified"
for alpha in 0.05 0.25 0.65; do
  for l2 in 0 1 2 3; do
    for model in eq17 paper-eq18; do
      "$bin" solve --alpha "$alpha" --thrust "$l2" --model "$model" --digits 8 --json \
        | python3 -c '
import json, sys
d = json.load(sys.stdin)
i = d["input"]
for m in d["modes"]:
    print(",".join([sys.argv[1], i["beta"], i["thrust_lambda2"], str(m["index"]), i["model"], m["omega"], m["omega_lower"], m["omega_upper"], str(m["certified"]).lower()]))
' "$alpha"
    done
  done
done
