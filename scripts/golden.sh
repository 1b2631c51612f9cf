#!/usr/bin/env bash
# Golden runs: a fixed set of `poise run` and `poise push-limit` jobs whose per-tick logs
# and summaries must stay byte-identical across changes that are not meant to change
# behaviour (refactors). Their SHA-256 sums are kept in tests/golden/runs.sha256.
#
#   scripts/golden.sh            run them and compare with tests/golden/runs.sha256
#   scripts/golden.sh --record   run them and rewrite tests/golden/runs.sha256
#
# Uses the poise binary of build/ (POISE_BUILD_DIR), built by scripts/setup.sh with the
# default Release flags: floating-point results depend on the compiler and its flags, so
# the sums are those of that build on this machine class. The wall-time fields of the
# summaries (mean_control_us, max_control_us, seconds) are left out before hashing. The
# shared robots' runs are skipped (and their sums not compared) when ../shared is absent.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${POISE_BUILD_DIR:-$here/build}"
sums="$here/tests/golden/runs.sha256"
record=0
if [[ "${1:-}" == "--record" ]]; then record=1; shift; fi
if (($#)); then echo "usage: scripts/golden.sh [--record]" >&2; exit 2; fi

poise="$build_dir/poise"
if [[ ! -x "$poise" ]]; then
  "$here/scripts/setup.sh" poise
fi
shared="${POISE_SHARED:-$here/../shared}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cd "$here"

# A run: NAME then poise run arguments. Writes NAME.csv (no wall time) and NAME.json.
run() {
  local name="$1"; shift
  "$poise" run "$@" --log "$out/$name.csv" --log-no-timing --summary "$out/$name.json" -q
}
# A push-limit search: NAME then push-limit arguments. Writes NAME.limit.json.
limit() {
  local name="$1"; shift
  "$poise" push-limit "$@" --json "$out/$name.limit.json" >/dev/null
}

for preset in qp qp-hip report-pinv report-qp; do
  run "dodo_stance_$preset" -p "$preset" -t 5
done
run dodo_push_x -t 4 --push force,dir=x,mag=10,start=1,dur=0.1
run dodo_push_y -t 4 --push force,dir=y,mag=10,start=1,dur=0.1
run dodo_torque_x -t 4 --push torque,dir=x,mag=3,start=1,dur=0.1
run dodo_push_x_pinv -p report-pinv -t 4 --push force,dir=x,mag=10,start=1,dur=0.1
run dodo_one_foot -t 10 --one-foot left,hold=4
run dodo_step_x -p qp-step -t 4 --push force,dir=x,mag=30,start=1,dur=0.1
for fault in delay=5 payload=1 floor-tilt=5; do
  run "dodo_fault_${fault%%=*}" -t 4 --fault "$fault" --push force,dir=x,mag=10,start=1,dur=0.1
done
limit dodo_x_0.1 --dir x --duration 0.1
limit dodo_y_1 --dir y --duration 1
limit dodo_one_foot_x --dir x --duration 0.1 --one-foot left
limit dodo_step_x_0.1 -p qp-step --dir x --duration 0.1
robots=(booster_t1 berkeley_humanoid unitree_g1 robotis_op3 pal_talos apptronik_apollo)
if [[ -d "$shared/robots" ]]; then
  for r in "${robots[@]}"; do
    run "${r}_stance" -r "models/$r/$r.yaml" -t 10
  done
else
  echo "golden: $shared/robots absent: the shared robots' runs are skipped"
fi

# the summaries without their wall-time fields
for f in "$out"/*.json; do
  grep -Ev '"(mean_control_us|max_control_us|seconds|wall_seconds)"' "$f" >"$f.stable"
  mv "$f.stable" "$f"
done
(cd "$out" && sha256sum -- *.csv *.json) >"$out/sums"

if ((record)); then
  mkdir -p "$(dirname "$sums")"
  cp "$out/sums" "$sums"
  echo "golden: recorded $(wc -l <"$sums") sums in ${sums#"$here"/}"
  exit 0
fi
if [[ ! -f "$sums" ]]; then echo "golden: no $sums (run with --record)" >&2; exit 1; fi
failed=0
compared=0
while read -r sum file; do
  if [[ ! -f "$out/$file" ]]; then
    # a shared robot's run, skipped without ../shared
    [[ -d "$shared/robots" ]] || [[ " ${robots[*]} " != *" ${file%%_stance.*} "* ]] || continue
    echo "golden: $file: not produced" >&2; failed=1; continue
  fi
  compared=$((compared + 1))
  actual="$(sha256sum <"$out/$file" | cut -d' ' -f1)"
  if [[ "$actual" != "$sum" ]]; then echo "golden: $file differs" >&2; failed=1; fi
done <"$sums"
if ((failed)); then
  echo "golden: FAILED: some runs are not byte-identical to tests/golden/runs.sha256" >&2
  exit 1
fi
echo "golden: $compared logs and summaries byte-identical to ${sums#"$here"/}"
