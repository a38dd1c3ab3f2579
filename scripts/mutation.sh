#!/usr/bin/env bash
# Mutation testing of the pure cores with mutmut (pinned: mutmut 3.8.1 in the venv).
#
#   scripts/mutation.sh plant            # heli_sim_pkg/heli_sim_pkg/plant/, with heli_sim_pkg/test/test_plant_*.py
#   scripts/mutation.sh core             # feso_smc_controller_pkg/feso_smc_controller_pkg/core/, with
#                                        #   feso_smc_controller_pkg/test/test_core_*.py
#   scripts/mutation.sh loop             # heli_sim_pkg/heli_sim_pkg/run/closed_loop.py (the runner's compiled
#                                        #   loop), with test/test_closed_loop_compiled.py
#   scripts/mutation.sh analysis         # the verdict path's metrics: heli_sim_pkg/analysis/tracking.py
#                                        #   (tracking errors, window statistics) and activity.py (command
#                                        #   activity), with heli_sim_pkg/test/test_analysis_{tracking,activity}.py
#   scripts/mutation.sh stats            # the campaign statistics: bootstrap_median_ci, paired_comparison
#                                        #   (pairing, win rate) and headline_error of campaign/report.py (the
#                                        #   rest of report.py writes tables and figures), with
#                                        #   heli_sim_pkg/test/test_campaign_stats.py
#   scripts/mutation.sh aircraft         # heli_sim_pkg/aircraft/{sensors,servos,estimator}.py, with
#                                        #   heli_sim_pkg/test/test_aircraft_{sensors,servos,estimator}.py
#   scripts/mutation.sh spec             # the campaign spec: heli_sim_pkg/campaign/spec.py (load_spec,
#                                        #   its validation and expansion), with
#                                        #   heli_sim_pkg/test/test_campaign_spec.py
#   scripts/mutation.sh all              # plant, core and loop, one after the other
#   scripts/mutation.sh verdict          # analysis, stats, aircraft and spec
#   MUTATION_JOBS=2 scripts/mutation.sh plant     # parallel mutant workers (default 1)
#   MUTATION_KEEP=1 scripts/mutation.sh plant     # keep the work dir (then `cd DIR && mutmut show NAME`)
#   MUTATION_TIMEOUT_S=1800 scripts/mutation.sh core   # stop after 30 min: the score then says how
#                                                      # many mutants were not checked
#   MUTATION_TESTS="a/test_x.py b/test_y.py" scripts/mutation.sh stats   # other test files
#   MUTATION_SAMPLE=150 scripts/mutation.sh aircraft   # check a seeded random sample of 150 mutants
#                                                      # (MUTATION_SEED, default 0); the score is then
#                                                      # that of the sample, and says so
#
# Prints, per target, the score (killed / total, %) and every surviving mutant with its diff.
# Exit status: 0 when the run completed (whatever the score), non-zero when mutmut failed.
#
# Not part of scripts/test.sh: it reruns the fast unit tests once per mutant. Measured on this
# 2-core machine (shared, nice 10, 1 worker): plant ~25 min (2467 mutants), core see docs/testing.md.
# The plant target runs with NUMBA_DISABLE_JIT=1: the numba kernel runs as plain Python.
#
# How the mutated code reaches the tests (the workspace is colcon-built with --symlink-install:
# install/ and build/ point at the real source files, so mutating in place would need a restore):
# the source tree is never touched. The package (whole, so that `import heli_sim_pkg` resolves to
# the copy and not to a namespace portion), its config/ directory and the unit tests are copied
# into a temporary directory with a generated setup.cfg; mutmut writes its mutants into
# DIR/mutants/ and puts that directory first on sys.path of the test process. Before mutmut runs,
# the script checks that the tests import the copy (a python -c in DIR/mutants/), and mutmut
# itself refuses to run when no test reaches a mutated function. The directory is deleted on exit
# (trap), also on failure or Ctrl-C, unless MUTATION_KEEP=1.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck disable=SC1091
. "$ROOT/scripts/env.sh"
export MPLBACKEND=Agg
JOBS="${MUTATION_JOBS:-1}"
targets=("${@:-plant}")
[ "${targets[0]}" = all ] && targets=(plant core loop)
[ "${targets[0]}" = verdict ] && targets=(analysis stats aircraft spec)

WORKDIRS=()
cleanup() {
  if [ "${MUTATION_KEEP:-0}" = 1 ]; then
    for d in "${WORKDIRS[@]}"; do echo "mutation.sh: kept $d" >&2; done
  else
    for d in "${WORKDIRS[@]}"; do rm -rf -- "$d"; done
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

run_target() {
  local target="$1" pkg_root pkg module tests only deselect="" names=() extra_data=()
  case "$target" in
    plant) pkg_root=heli_sim_pkg; pkg=heli_sim_pkg; module=heli_sim_pkg.plant
           only="heli_sim_pkg/plant/*"; tests=("$ROOT"/heli_sim_pkg/test/test_plant_*.py) ;;
    core)  pkg_root=feso_smc_controller_pkg; pkg=feso_smc_controller_pkg
           module=feso_smc_controller_pkg.core; only="feso_smc_controller_pkg/core/*"
           tests=("$ROOT"/feso_smc_controller_pkg/test/test_core_*.py)
           # 33 s per run (scikit-fuzzy's centroid over a fine universe, an external cross-check of
           # the tuner): rerun per tuner mutant it would dominate; the pinned tests cover the tuner
           deselect="--deselect=tests/test_core_feso.py::test_tuner_centroid_against_skfuzzy_mamdani" ;;
    loop)  pkg_root=heli_sim_pkg; pkg=heli_sim_pkg; module=heli_sim_pkg.run.closed_loop
           only="heli_sim_pkg/run/closed_loop.py"; tests=("$ROOT"/test/test_closed_loop_compiled.py) ;;
    analysis) pkg_root=heli_sim_pkg; pkg=heli_sim_pkg; module=heli_sim_pkg.analysis.tracking
           only="heli_sim_pkg/analysis/tracking.py heli_sim_pkg/analysis/activity.py"
           tests=("$ROOT"/heli_sim_pkg/test/test_analysis_tracking.py
                  "$ROOT"/heli_sim_pkg/test/test_analysis_activity.py) ;;
    stats) pkg_root=heli_sim_pkg; pkg=heli_sim_pkg; module=heli_sim_pkg.campaign.report
           only="heli_sim_pkg/campaign/report.py"
           # mutant names: module.x_function__mutmut_N (mutmut 3)
           names=('heli_sim_pkg.campaign.report.x_bootstrap_median_ci__mutmut_*'
                  'heli_sim_pkg.campaign.report.x_paired_comparison__mutmut_*'
                  'heli_sim_pkg.campaign.report.x_headline_error__mutmut_*')
           tests=("$ROOT"/heli_sim_pkg/test/test_campaign_stats.py) ;;
    aircraft) pkg_root=heli_sim_pkg; pkg=heli_sim_pkg; module=heli_sim_pkg.aircraft.sensors
           only="heli_sim_pkg/aircraft/sensors.py heli_sim_pkg/aircraft/servos.py heli_sim_pkg/aircraft/estimator.py"
           tests=("$ROOT"/heli_sim_pkg/test/test_aircraft_sensors.py
                  "$ROOT"/heli_sim_pkg/test/test_aircraft_servos.py
                  "$ROOT"/heli_sim_pkg/test/test_aircraft_estimator.py) ;;
    spec) pkg_root=heli_sim_pkg; pkg=heli_sim_pkg; module=heli_sim_pkg.campaign.spec
           only="heli_sim_pkg/campaign/spec.py"
           # the shipped specs and scenarios the tests load (data the code finds at ../campaigns)
           extra_data=(campaigns scenarios)
           tests=("$ROOT"/heli_sim_pkg/test/test_campaign_spec.py) ;;
    *) echo "mutation.sh: unknown target '$target' (plant, core, loop, analysis, stats, aircraft, spec, all, verdict)" >&2
       return 2 ;;
  esac
  # MUTATION_TESTS: other test files for the target (space-separated paths; e.g. an older
  # version of a test file, for a before/after score on the same mutants)
  if [ -n "${MUTATION_TESTS:-}" ]; then
    read -r -a tests <<< "$MUTATION_TESTS"
  fi
  # The plant's hot path is a numba kernel (heli_sim_pkg/plant/kernel.py): mutants run as Python
  # (the same source; compiling every mutant would take longer than the tests). mutmut does not
  # mutate decorated functions, hence the kernel is compiled by a call, not a decorator.
  local -x NUMBA_DISABLE_JIT=1     # every target is numba-compiled: mutants run as Python
  local work
  work="$(mktemp -d "${TMPDIR:-/tmp}/heli_mutation_${target}.XXXXXX")"
  WORKDIRS+=("$work")
  # the package (python sources only), its config (data the code finds at ../config), the tests
  cp -a "$ROOT/$pkg_root/$pkg" "$work/$pkg"
  find "$work/$pkg" -name __pycache__ -prune -exec rm -rf {} +
  [ -d "$ROOT/$pkg_root/config" ] && cp -a "$ROOT/$pkg_root/config" "$work/config"
  local d
  for d in "${extra_data[@]}"; do cp -a "$ROOT/$pkg_root/$d" "$work/$d"; done
  mkdir -p "$work/tests"
  cp "${tests[@]}" "$work/tests/"
  cat > "$work/setup.cfg" <<EOF
[mutmut]
source_paths = $pkg
only_mutate =
$(printf '    %s\n' $only)
also_copy =
$(printf '    %s\n' config "${extra_data[@]}")
pytest_add_cli_args =
$(printf '    %s\n' -p no:cacheprovider -q -x -p no:warnings $deselect)
pytest_add_cli_args_test_selection = tests/
timeout_multiplier = 10.0
EOF
  echo "== mutation testing of $module ($(ls "$work/tests" | wc -l) test files, $JOBS worker(s), in $work)"
  cd "$work"
  local t0=$SECONDS rc=0
  if [ -n "${MUTATION_SAMPLE:-}" ]; then
    # generate the mutants (mutmut run on a name that matches none fails after generating them),
    # then draw the sample from their names
    mutmut run 'no-such-mutant-*' > "$work/generate.log" 2>&1 || true
    mapfile -t names < <(python - "$work" "${MUTATION_SAMPLE}" "${MUTATION_SEED:-0}" "${names[@]}" <<'EOF'
import fnmatch, json, pathlib, random, sys
work, n, seed, globs = pathlib.Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
keys = sorted(k for meta in (work / 'mutants').rglob('*.meta')
              for k in json.loads(meta.read_text()).get('exit_code_by_key', {})
              if not globs or any(fnmatch.fnmatch(k, g) for g in globs))
print('\n'.join(sorted(random.Random(seed).sample(keys, min(n, len(keys))))))
EOF
)
    echo "   sample: ${#names[@]} mutants (seed ${MUTATION_SEED:-0})"
    [ "${#names[@]}" -gt 0 ] || { echo "mutation.sh: no mutants to sample" >&2; return 1; }
  fi
  printf '%s\n' "${names[@]}" > "$work/selected.txt"
  # mutmut prints a progress spinner per mutant: keep only its summary lines
  if [ -n "${MUTATION_TIMEOUT_S:-}" ]; then
    nice -n 10 timeout --signal=INT --kill-after=60 "$MUTATION_TIMEOUT_S" \
      mutmut run --max-children "$JOBS" "${names[@]}" > "$work/mutmut.log" 2>&1 || rc=$?
    if [ "$rc" = 124 ]; then echo "mutation.sh: stopped after $MUTATION_TIMEOUT_S s (partial)" >&2; rc=0; fi
  else
    nice -n 10 mutmut run --max-children "$JOBS" "${names[@]}" > "$work/mutmut.log" 2>&1 || rc=$?
  fi
  if [ ! -d "$work/mutants" ] || ! (cd "$work/mutants" && python - "$work" "$module" <<'EOF'
import importlib, os, sys
sys.path.insert(0, os.getcwd())
mod = importlib.import_module(sys.argv[2])
if not os.path.realpath(mod.__file__).startswith(os.path.realpath(sys.argv[1])):
    sys.exit(f'mutation.sh: {sys.argv[2]} imports from {mod.__file__}, not from the mutated copy')
EOF
  ); then
    echo "mutation.sh: the tests would not import the mutated copy" >&2
    [ "$rc" = 0 ] && rc=1
  fi
  if [ $rc != 0 ]; then
    tail -40 "$work/mutmut.log" | tr '\r' '\n' | tail -40 >&2
    echo "mutation.sh: mutmut failed ($rc) on $target" >&2
    return $rc
  fi
  python - "$work" "$target" "$((SECONDS - t0))" <<'EOF'
import fnmatch, json, os, pathlib, sys
from collections import Counter
work, target, secs = pathlib.Path(sys.argv[1]), sys.argv[2], int(sys.argv[3])
# the mutants this run is about (names or globs; none: every mutant of the target)
selected = [l for l in (work / 'selected.txt').read_text().splitlines() if l]
os.chdir(work)                      # mutmut reads its configuration from the current directory
from mutmut.stats import status_by_exit_code
from mutmut.mutation.diff_apply import get_diff_for_mutant
status, path_of = {}, {}
for meta in sorted((work / 'mutants').rglob('*.meta')):
    data = json.loads(meta.read_text())
    src = meta.relative_to(work / 'mutants').with_suffix('')   # heli_sim_pkg/plant/model.py
    for name, code in data.get('exit_code_by_key', {}).items():
        if selected and not any(fnmatch.fnmatch(name, g) for g in selected):
            continue
        status[name] = status_by_exit_code[code]
        path_of[name] = src
counts = Counter(status.values())
total = len(status)
detected = ('killed', 'timeout', 'caught by type check')
killed = sum(counts.get(k, 0) for k in detected)
pct = 100.0 * killed / total if total else 0.0
unchecked = counts.get('not checked', 0)
survivors = sorted(n for n, s in status.items() if s not in detected + ('not checked',))
if os.environ.get('MUTATION_SAMPLE'):
    print(f'{target}: a seeded sample of {total} mutants (MUTATION_SAMPLE, seed '
          f'{os.environ.get("MUTATION_SEED", "0")})')
print(f'{target}: score {killed} / {total} killed = {pct:.1f} % '
      f'({", ".join(f"{k} {v}" for k, v in sorted(counts.items()))}) in {secs} s')
if unchecked:
    checked = total - unchecked
    print(f'{target}: partial run: {unchecked} mutants not checked; of the {checked} checked, '
          f'{killed} killed = {100.0 * killed / checked if checked else 0.0:.1f} %')
for name in survivors:
    print(f'--- survivor ({status[name]}): {name}')
    try:
        diff = get_diff_for_mutant(name, path=path_of[name])
    except Exception as exc:  # noqa: BLE001 - the list matters more than one diff
        diff = f'(no diff: {exc})'
    print('\n'.join(l for l in diff.splitlines()
                    if l.startswith(('+', '-')) and not l.startswith(('+++', '---'))))
EOF
  cd "$ROOT"
}

status=0
for t in "${targets[@]}"; do run_target "$t" || status=$?; done
exit $status
