#!/usr/bin/env bash
# The project's lint step: ruff (pinned in scripts/requirements-jazzy.txt) with the rules of
# ruff.toml, on the whole tree or on the paths given. scripts/test.sh runs it before pytest.
#
#   scripts/lint.sh              # the tree (what test.sh checks)
#   scripts/lint.sh PATH...      # these files or folders, with the tree's rules
#   scripts/lint.sh --fix        # also fix what ruff can (unused imports, ...); any ruff option passes
#
# Exit 0 when clean; 1 with every finding listed (file:line:col code message) and one line
# saying what failed; 2 when ruff itself is missing (run scripts/setup.sh).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PY="${ROOT}/.venv/bin/python"
[ -x "$PY" ] || PY=python3
if ! "$PY" -m ruff --version >/dev/null 2>&1; then
  echo "lint.sh: ruff is not installed in $ROOT/.venv: run scripts/setup.sh (it installs the pinned ruff)" >&2
  exit 2
fi
paths=()
opts=()
for arg in "$@"; do
  case "$arg" in -*) opts+=("$arg") ;; *) paths+=("$arg") ;; esac
done
[ "${#paths[@]}" -gt 0 ] || paths=("$ROOT")
if ! "$PY" -m ruff check --config "$ROOT/ruff.toml" --output-format concise --quiet "${opts[@]}" "${paths[@]}"; then
  echo "lint failed: ruff found the problems above (rules: ruff.toml, docs/testing.md \"Lint\"; 'scripts/lint.sh --fix' fixes those marked [*])" >&2
  exit 1
fi
