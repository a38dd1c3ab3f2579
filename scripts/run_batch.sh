#!/usr/bin/env bash
# Scenarios x controllers on all cores, one metrics table (markdown + CSV).
#   scripts/run_batch.sh [--out DIR] [--gains SET] [--controllers smc,eso_smc,feso_smc] SCENARIO...
# Default scenarios: the three paper scenarios. Calls scripts/tune_study.py batch.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck disable=SC1091
. "$ROOT/scripts/env.sh"
exec python "$ROOT/scripts/tune_study.py" batch "$@"
