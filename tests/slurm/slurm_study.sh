#!/usr/bin/env bash
# `nappe study --executor slurm` on a real single-node Slurm cluster started here (cluster.sh).
# Usage: slurm_study.sh NAPPE OUT STUDY_FILE [fast|nightly]
#  1. the study through Slurm (--wait) equals the same study run with --executor local, bit
#     for bit (compare_studies.py: probes.csv, snapshots, metrics); --dry-run submits nothing;
#     a second submission of a finished study submits nothing;
#  2. a task cancelled before it started is reported by name as a failed run, and a
#     resubmission runs that variant only (the other run folders are untouched), after which
#     the study again equals the local one;
#  3. two submissions of a one-run study at once run it once (the run folder's lock);
#  4. (nightly) a task killed while it runs (scancel: SIGTERM) is a failed run with exit code 5
#     and the tail of its log; the resubmission completes it.
source "$(dirname "${BASH_SOURCE[0]}")/../reliability/common.sh" "$1" "$2"
study=$(cd "$(dirname "$3")" && pwd)/$(basename "$3")
mode=${4:-fast}
source "$here/../slurm/cluster.sh"
py=/usr/bin/python3
t0=$SECONDS
step() { echo "[$((SECONDS - t0)) s] $*"; }

cluster_start
step "cluster up: $(sinfo --noheader --format='%P %D %c %t')"

step "local executor"
expect_rc 0 "$nappe" study "$study" --out "$out/local" --threads 1 --jobs 2 --quiet

step "dry run"
expect_rc 0 "$nappe" study "$study" --executor slurm --out "$out/slurm" --dry-run
grep -q "^#SBATCH --array=0-" "$out/last.log" || { cat "$out/last.log"; fail "the dry run printed no array script"; }
grep -q "^#SBATCH --dependency=afterany:" "$out/last.log" || fail "the dry run printed no assemble script"
[ -z "$(squeue --noheader)" ] || fail "the dry run submitted a job: $(squeue)"
[ ! -e "$out/slurm/slurm" ] || fail "the dry run wrote $out/slurm/slurm"

step "slurm executor (--wait)"
expect_rc 0 "$nappe" study "$study" --executor slurm --out "$out/slurm" --wait
cat "$out/last.log"
"$py" "$here/../slurm/compare_studies.py" "$out/local" "$out/slurm" || fail "slurm and local results differ"
[ -f "$out/slurm/convergence.json" ] || fail "no convergence.json from the assemble job"
expect_rc 0 "$nappe" study "$study" --executor slurm --out "$out/slurm" --wait
grep -q "nothing to submit" "$out/last.log" || { cat "$out/last.log"; fail "a finished study was submitted again"; }

# --- 2. one task cancelled before it started: the node is drained while the study is submitted.
step "a cancelled task"
scontrol update nodename="$cluster_node" state=drain reason=nappe-test
"$nappe" study "$study" --executor slurm --out "$out/fail" --wait >"$out/fail.log" 2>&1 &
waiter=$!
jobs_json() { ls "$out"/fail/slurm/*/jobs.json 2>/dev/null | head -n 1; }
submitted() { [ -n "$(jobs_json)" ]; }
cluster_wait 30 "the submission" submitted
array=$("$py" -c 'import json,sys; print(json.load(open(sys.argv[1]))["array_job"])' "$(jobs_json)")
victim=$("$py" -c 'import json,sys; print(json.load(open(sys.argv[1]))["tasks"][1]["label"])' "$(dirname "$(jobs_json)")/manifest.json")
scancel "${array}_1"
scontrol update nodename="$cluster_node" state=resume
rc=0; wait "$waiter" || rc=$?
cat "$out/fail.log"
[ "$rc" -eq 1 ] || fail "--wait with a cancelled task exited $rc, expected 1"
# Slurm keeps no record of an array task cancelled while the array was pending (without
# accounting): the row says it never started, status "failed" (or "cancelled" where sacct knows).
grep -Eq "FAILED $victim: (cancelled|failed), exit code -1, .*never started" "$out/fail.log" ||
  fail "the cancelled task ($victim) is not reported by name"
"$py" - "$out/fail/study.json" "$victim" <<'PY' || fail "study.json does not show the cancelled run as failed"
import json, sys
rows = {r["label"]: r for r in json.load(open(sys.argv[1]))["runs"]}
bad = rows[sys.argv[2]]
assert bad["status"] in ("cancelled", "failed") and "never started" in bad["message"] and bad["exit_code"] == -1, bad
assert all(r["status"] == "completed" for l, r in rows.items() if l != sys.argv[2]), rows
PY
grep -Eq ",(cancelled|failed)," "$out/fail/study.csv" || fail "study.csv has no row of the cancelled run"

step "resubmission runs only the cancelled variant"
before=$(find "$out/fail/runs" -name summary.json -exec stat -c '%n %Y.%y' {} + | sort)
expect_rc 0 "$nappe" study "$study" --executor slurm --out "$out/fail" --wait
cat "$out/last.log"
grep -q "submitted 1 runs" "$out/last.log" || fail "the resubmission did not submit exactly one run"
manifest=$(ls -t "$out"/fail/slurm/*/manifest.json | head -n 1)
"$py" -c 'import json,sys; t=json.load(open(sys.argv[1]))["tasks"]; assert [x["label"] for x in t]==[sys.argv[2]], t' \
  "$manifest" "$victim" || fail "the resubmission's array is not the cancelled variant alone"
after=$(find "$out/fail/runs" -name summary.json -exec stat -c '%n %Y.%y' {} + | sort)
[ "$(comm -23 <(echo "$before") <(echo "$after"))" = "" ] || fail "a finished run was touched by the resubmission"
"$py" "$here/../slurm/compare_studies.py" "$out/local" "$out/fail" || fail "the resumed study differs from the local one"

# --- 3. two submissions at once of a one-run study (the finest variant): one runs it.
step "two submissions at once"
one="$out/one.toml"
printf '%s\n' 'name = "slurm_drop_one"' 'case = "elliptical_drop"' 'metrics = ["semi_major_axis"]' '[[axis]]' \
  'parameter = "dx"' 'values = [0.05]' >"$one"
scontrol update nodename="$cluster_node" state=drain reason=nappe-test
expect_rc 0 "$nappe" study "$one" --executor slurm --out "$out/twice" --pool "$out/twice-pool"
expect_rc 0 "$nappe" study "$one" --executor slurm --out "$out/twice" --pool "$out/twice-pool"
scontrol update nodename="$cluster_node" state=resume
queue_empty() { [ -z "$(squeue --noheader)" ]; }
cluster_wait 120 "both submissions ending" queue_empty
ran=$(cat "$out"/twice/slurm/*/logs/task-0.log | grep -c ": ran: completed" || true)
skipped=$(cat "$out"/twice/slurm/*/logs/task-0.log | grep -c "done meanwhile by another submission" || true)
grep -h "nappe study-task" "$out"/twice/slurm/*/logs/task-0.log
[ "$ran" -eq 1 ] && [ "$skipped" -eq 1 ] || fail "the variant ran $ran times and was skipped $skipped times (want 1 and 1)"

if [ "$mode" = nightly ]; then
  # --- 4. a task killed while it runs: scancel sends SIGTERM; nappe run checkpoints, exits 5.
  step "a task killed while it runs"
  "$nappe" study "$study" --executor slurm --out "$out/kill" --cpus-per-task 2 --wait >"$out/kill.log" 2>&1 &
  waiter=$!
  kill_submitted() { ls "$out"/kill/slurm/*/jobs.json >/dev/null 2>&1; }
  cluster_wait 30 "the submission" kill_submitted
  kjobs=$(ls "$out"/kill/slurm/*/jobs.json)
  karray=$("$py" -c 'import json,sys; print(json.load(open(sys.argv[1]))["array_job"])' "$kjobs")
  klast=$("$py" -c 'import json,sys; t=json.load(open(sys.argv[1]))["tasks"][-1]; print(t["index"], t["label"], t["folder"], sep="\t")' \
    "$(dirname "$kjobs")/manifest.json")
  IFS=$'\t' read -r kindex klabel kfolder <<<"$klast"
  # the runner writes study_inputs.json just before it starts `nappe run`; half a second later
  # the run steps (its set-up takes milliseconds, the run 2-3 s on two threads: a kill after 2 s
  # came after the end once the thread team made it faster, 2026-12-19)
  cluster_wait 300 "the last task's run starting" test -e "$kfolder/study_inputs.json"
  sleep 0.5
  scancel "${karray}_${kindex}"
  rc=0; wait "$waiter" || rc=$?
  cat "$out/kill.log"
  [ "$rc" -eq 1 ] || fail "--wait with a killed task exited $rc, expected 1"
  grep -q "FAILED $klabel: interrupted, exit code 5" "$out/kill.log" || fail "the killed task ($klabel) is not reported with exit code 5"
  grep -q "      | " "$out/kill.log" || fail "no log tail for the killed task"
  expect_rc 0 "$nappe" study "$study" --executor slurm --out "$out/kill" --cpus-per-task 2 --wait
  grep -q "submitted 1 runs" "$out/last.log" || { cat "$out/last.log"; fail "the resubmission did not submit exactly one run"; }
  "$py" "$here/../slurm/compare_studies.py" "$out/local" "$out/kill" || fail "2-thread Slurm runs differ from the local ones"
fi

step "stopping the cluster"
cluster_stop
step "PASS ($mode)"
