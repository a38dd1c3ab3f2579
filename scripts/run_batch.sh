#!/usr/bin/env bash
# Scenarios x controllers on all cores, one metrics table (markdown + CSV).
#   scripts/run_batch.sh [--out DIR] [--gains SET] [--controllers smc,eso_smc,feso_smc] SCENARIO...
# Default scenarios: the three paper scenarios. Calls scripts/tune_study.py batch.
# Not on the campaign's Dask runner (issue 24, left): a batch is scenarios x controllers with each
# scenario's own gains and a per-scenario metrics table; the runner takes a spec (families, gain
# sets, windows) and writes results.parquet + report.md. Moving it means a spec built here and
# tune_study.py's batch table read from the parquet table: after issue 22 (tune_study.py's owner).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck disable=SC1091
. "$ROOT/scripts/env.sh"
exec python "$ROOT/scripts/tune_study.py" batch "$@"
