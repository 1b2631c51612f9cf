#!/usr/bin/env bash
# Baseline of poise on the generated robot variants (scripts/make_variants.py): what poise
# does today, with no tuning, on robots it was never tuned on.
#
#   scripts/variants_baseline.sh OUT_DIR
#
# Generates the variants into OUT_DIR, then for each: `robot init` (config used as written,
# no edits), `robot check` (ok or refused, and the problems), a 20 s quiet `run` (fell, max
# COM error, tilt, foot slip, saturated ticks, solver failures, MuJoCo warnings, and from
# its log how much the measured foot loads and the torques chatter) and
# `push-limit` force searches along x, -x, y, -y for 0.1 s and 1 s pushes (capacity over the
# ankle-strategy bound, and what limited it), and with `-p qp-step` along x, 22.5deg,
# 157.5deg and -x for 0.1 s pushes (also the share of the one-step bound and the steps).
# Writes the tables to OUT_DIR/baseline.md;
# every command's output stays in OUT_DIR/<variant>/.
#
# POISE: the poise binary (default build/poise). PYTHON: a python3 (default /usr/bin/python3).
# One poise process at a time (sequential).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if (($# != 1)); then echo "usage: scripts/variants_baseline.sh OUT_DIR" >&2; exit 2; fi
poise="${POISE:-build/poise}"
python="${PYTHON:-/usr/bin/python3}"
cd "$here"
if [[ ! -x "$poise" ]]; then
  echo "variants_baseline: no poise binary at '$poise' (set POISE)" >&2
  exit 2
fi
mkdir -p "$1"
out="$(cd "$1" && pwd)"

# the push-limit search, coarser than the default (0.05 / 0.01) to keep the run short
step=0.1
resolution=0.02
directions=(x -x y -y)
durations=(0.1 1)
# the stepping preset: 0.1 s pushes forward, backward and 22.5 deg off them
step_directions=(x 22.5deg 157.5deg -x)
step_duration=0.1
run_seconds=20

start=$SECONDS
"$python" scripts/make_variants.py "$out" > "$out/variants.txt"

while read -r v _; do
  dir="$out/$v"
  echo "== $v" >&2
  # init: a first config, used unedited
  "$poise" robot init "$dir/$v.xml" -o "$dir/$v.yaml" --force > "$dir/init.txt" 2>&1
  # check: exit code 1 = refused (problems listed), other non-zero = error
  rc=0; "$poise" robot check "$dir/$v.yaml" > "$dir/check.txt" 2>&1 || rc=$?
  echo "$rc" > "$dir/check.rc"
  # quiet standing
  rc=0; "$poise" run -r "$dir/$v.yaml" -t "$run_seconds" --summary "$dir/run.json" \
    --log "$dir/run.csv" --log-no-timing > "$dir/run.txt" 2>&1 || rc=$?
  echo "$rc" > "$dir/run.rc"
  # push capacity per direction and duration
  for T in "${durations[@]}"; do
    for d in "${directions[@]}"; do
      rc=0; "$poise" push-limit -r "$dir/$v.yaml" --dir="$d" -T "$T" --step "$step" \
        --resolution "$resolution" --json "$dir/limit_${d}_${T}.json" \
        > "$dir/limit_${d}_${T}.txt" 2>&1 || rc=$?
      echo "$rc" > "$dir/limit_${d}_${T}.rc"
    done
  done
  for d in "${step_directions[@]}"; do
    rc=0; "$poise" push-limit -r "$dir/$v.yaml" -p qp-step --dir="$d" -T "$step_duration" \
      --step "$step" --resolution "$resolution" --json "$dir/step_${d}.json" \
      > "$dir/step_${d}.txt" 2>&1 || rc=$?
    echo "$rc" > "$dir/step_${d}.rc"
  done
done < "$out/variants.txt"
elapsed=$((SECONDS - start))

# the Markdown tables, from the files above
"$python" - "$out" "$elapsed" "$step" "$resolution" "$run_seconds" "${durations[*]}" \
  "${directions[*]}" "${step_directions[*]}" "$step_duration" <<'EOF'
import json, os, sys

out, elapsed, step, resolution, run_seconds = sys.argv[1:6]
durations, directions = sys.argv[6].split(), sys.argv[7].split()
step_directions, step_duration = sys.argv[8].split(), sys.argv[9]
chatter_after = 1.0   # s: past the settle phase and the first transient
variants = []
with open(os.path.join(out, "variants.txt")) as f:
    for line in f:
        name, what = line.rstrip("\n").split(None, 1)
        variants.append((name, what))

def read(path):
    with open(path) as f:
        return f.read()

def rc(path):
    return int(read(path).strip())

def limit_result(base):
    """A push-limit search's JSON and what ended it, or (None, its error) when it failed."""
    if rc(base + ".rc") != 0 or not os.path.exists(base + ".json"):
        last = read(base + ".txt").strip().splitlines()
        why = last[-1].replace("poise: error: ", "") if last else ""
        return None, "error (exit %d): %s" % (rc(base + ".rc"), why)
    r = json.loads(read(base + ".json"))
    return r, r["limited_by"] or ("none up to the scan's end" if not r["bracketed"] else "")

def mm(x):
    return "%.1f" % (1000 * x)

def chatter(path, after):
    """From a run log, past `after` s: the largest standard deviation of a foot's measured
    normal force [N], and the largest tick-to-tick change of a joint torque [N m] and its
    joint. Quiet standing gives zeros; contact or torque chatter does not."""
    import csv, math
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if float(r["t"]) > after]
    if len(rows) < 2:
        return "", ""
    def sd(col):
        v = [float(r[col]) for r in rows]
        mean = sum(v) / len(v)
        return math.sqrt(sum((x - mean) ** 2 for x in v) / len(v))
    loads = [c for c in rows[0] if c.startswith("meas_") and c.endswith("_fz")]
    steps = []
    for c in (c for c in rows[0] if c.startswith("tau_")):
        v = [float(r[c]) for r in rows]
        steps.append((max(abs(b - a) for a, b in zip(v, v[1:])), c[len("tau_"):]))
    step, joint = max(steps)
    torque = "%.3f (%s)" % (step, joint) if step >= 0.0005 else "0.000"
    return "%.2f" % max(sd(c) for c in loads), torque

lines = []
lines.append("# poise on the generated robot variants: baseline")
lines.append("")
lines.append("Variants from `scripts/make_variants.py` (Dodo edited, one class of robot each), "
             "configs from `poise robot init` used unedited, default preset `qp` (`qp-step` "
             "in the last table) with the model-derived gains. Made by "
             "`scripts/variants_baseline.sh` (%s s)." % elapsed)
lines.append("")
lines.append("## Check and quiet standing (%s s)" % run_seconds)
lines.append("")
lines.append("`robot check`: ok, or refused with its problems. Standing: `run -t %s`; "
             "COM error, tilt and foot slip are the maxima of the run (and the COM error at its "
             "end: a creep shows as a large final error). From the run's log after %s s (settled): "
             "the largest standard deviation of a foot's measured normal force, and the "
             "largest change of a joint torque from one 1 ms tick to the next, with its joint "
             "(both 0 when standing is quiet; contact or torque chatter shows here)."
             % (run_seconds, chatter_after))
lines.append("")
lines.append("| variant | class | robot check | stands %s s | COM error max / final [mm] "
             "| max tilt [deg] "
             "| max foot slip [mm] | saturated ticks | solver failures | MuJoCo warnings "
             "| foot load sd [N] | largest torque step [N m] |" % run_seconds)
lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
for name, what in variants:
    d = os.path.join(out, name)
    check_rc = rc(os.path.join(d, "check.rc"))
    text = read(os.path.join(d, "check.txt"))
    problems = [l[len("problem: "):] for l in text.splitlines() if l.startswith("problem: ")]
    if check_rc == 0:
        check = "ok"
    elif check_rc == 1:
        check = "refused: " + "; ".join(problems)
    else:
        check = "error (exit %d): %s" % (check_rc, text.strip().splitlines()[-1])
    summary = os.path.join(d, "run.json")
    if os.path.exists(summary) and rc(os.path.join(d, "run.rc")) in (0, 1):
        s = json.loads(read(summary))
        stands = "no, fell at %.2f s" % s["fall_time_s"] if s["fell"] else "yes"
        row = [stands, mm(s["max_com_error_m"]) + " / " + mm(s["final_com_error_m"]),
               "%.2f" % s["max_tilt_deg"],
               mm(s["max_foot_slip_m"]), str(s["saturated_ticks"]), str(s["solver_failures"]),
               str(s["mujoco_warnings"])]
        row += chatter(os.path.join(d, "run.csv"), chatter_after)
    else:
        row = ["error (exit %d)" % rc(os.path.join(d, "run.rc"))] + [""] * 8
    lines.append("| " + " | ".join([name, what, check] + row) + " |")
lines.append("")
lines.append("## Push capacity")
lines.append("")
lines.append("`push-limit` force pushes at the whole-body COM: capacity / ankle-strategy bound "
             "(`capacity_over_bound`) and the bound, then what ended the search (`limited_by`: "
             "the first failing push). The bound is poise's, from the support polygon of the "
             "soles of the feet in contact at the settled stance. Coarse search: `--step %s "
             "--resolution %s` (shares of the bound), so a capacity is good to about %s of "
             "the bound." % (step, resolution, resolution))
lines.append("")
lines.append("| variant | push | " + " | ".join(directions) + " |")
lines.append("|---|---|" + "---|" * len(directions))
for name, _ in variants:
    d = os.path.join(out, name)
    for T in durations:
        cells = []
        for dr in directions:
            r, why = limit_result(os.path.join(d, "limit_%s_%s" % (dr, T)))
            cells.append(why if r is None else
                         "%.2f of %.3g N; %s" % (r["capacity_over_bound"], r["bound"], why))
        lines.append("| " + " | ".join([name, "%s s" % T] + cells) + " |")
lines.append("")
lines.append("## Stepping")
lines.append("")
lines.append("`push-limit -p qp-step`, %s s force pushes at the whole-body COM, the same coarse "
             "search and the stepping criterion: capacity / ankle-strategy bound, then / the "
             "one-step bound it reports and the steps taken at the capacity (no share where it "
             "did not step), then what ended the search." % step_duration)
lines.append("")
lines.append("| variant | " + " | ".join(step_directions) + " |")
lines.append("|---|" + "---|" * len(step_directions))
for name, _ in variants:
    d = os.path.join(out, name)
    cells = []
    for dr in step_directions:
        r, why = limit_result(os.path.join(d, "step_%s" % dr))
        if r is None:
            cells.append(why)
            continue
        s = r.get("stepping") or {}
        share = ("%.2f of %.3g N, %d steps" % (s["capacity_over_bound"], s["bound"], s["steps"])
                 if s.get("steps") else "no step")
        cells.append("%.2f; %s; %s" % (r["capacity_over_bound"], share, why))
    lines.append("| " + " | ".join([name] + cells) + " |")
lines.append("")
with open(os.path.join(out, "baseline.md"), "w") as f:
    f.write("\n".join(lines))
EOF
echo "wrote $out/baseline.md" >&2
