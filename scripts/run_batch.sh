#!/usr/bin/env bash
# Scenarios x controllers on the campaign's Dask runner, one metrics table (markdown + CSV).
#   scripts/run_batch.sh [--out DIR] [--gains SET] [--controllers smc,eso_smc,feso_smc]
#                        [--scheduler tcp://HOST:PORT] [--workers N] SCENARIO...
# Default scenarios: the three paper scenarios, each flown as its file says (its seed, gains,
# profile). Writes DIR/results.parquet (a campaign table, resumable: the same command again skips
# the runs already in it), DIR/metrics.csv and DIR/metrics.md. docs/campaigns.md, "Batches".
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ -f "$ROOT/install/.heli_build_stamp" ] || "$ROOT/scripts/setup.sh" >&2
# shellcheck disable=SC1091
. "$ROOT/scripts/env.sh"
exec python -m heli_sim_pkg.campaign.cli batch "$@"
