#!/usr/bin/env bash
# Issue 28, class 1: no string of a study file reaches a Slurm job script as a command. A
# newline in the study's name, an axis label, a string value or an axis parameter is refused
# (bad input, exit 2, naming the key); the other characters a shell would act on ($(...),
# backquotes, quotes, ;) stay inside the comment lines, and #SBATCH --job-name carries only
# letters, digits and _ . -. Checked on `--executor slurm --dry-run` (no cluster needed): every
# line of both scripts is a comment, an #SBATCH line or the one `exec` line, and running the
# array script with bash creates no file.
source "$(dirname "$0")/common.sh" "$@"
cp "$here/small_dam_break.toml" "$out/case.toml"
study() {  # study NAME LABEL1: a study file of one axis, two labelled values
  cat >"$out/study.toml" <<TOML
name = $1
case = "case.toml"
[[axis]]
parameter = "dx"
values = [0.04, 0.05]
labels = [$2, "plain"]
TOML
}
for bad in '"x\ntouch pwned"' '"x\rid"'; do
  study "$bad" '"a"'
  expect_rc 2 "$nappe" study "$out/study.toml" --executor slurm --dry-run --out "$out/s"
  grep -q "key 'name': must be a plain name" "$out/last.log" || { cat "$out/last.log"; fail "name $bad not refused"; }
  study '"ok"' "$bad"
  expect_rc 2 "$nappe" study "$out/study.toml" --executor slurm --dry-run --out "$out/s"
  grep -q "key 'axis\[0\]\.labels': the label .* holds a control character" "$out/last.log" ||
    { cat "$out/last.log"; fail "label $bad not refused"; }
done
echo "a newline or carriage return in the study's name or a label: refused, exit 2"
# Shell syntax that is no newline: allowed as text, inert in the scripts.
study '"s$(touch pwned-name)`touch pwned-tick`;x\"q"' '"l$(touch pwned-label)\"'"'"';`id`"'
expect_rc 0 "$nappe" study "$out/study.toml" --executor slurm --dry-run --out "$out/s"
awk '/^--- .*runs.sbatch$/{f=1;next} /^--- /{f=0} f' "$out/last.log" >"$out/runs.sbatch"
awk '/^--- .*assemble.sbatch$/{f=1;next} f' "$out/last.log" >"$out/assemble.sbatch"
for s in runs assemble; do
  [ -s "$out/$s.sbatch" ] || { cat "$out/last.log"; fail "no $s.sbatch in the dry run's output"; }
  bad_lines=$(grep -cvE '^(#|exec )' "$out/$s.sbatch" || true)
  [ "$bad_lines" -eq 0 ] || { cat "$out/$s.sbatch"; fail "$s.sbatch has $bad_lines lines that are no comment or exec"; }
  [ "$(grep -c '^exec ' "$out/$s.sbatch")" -eq 1 ] || fail "$s.sbatch: not one exec line"
  grep -Eq '^#SBATCH --job-name=[A-Za-z0-9_.-]+$' "$out/$s.sbatch" || { cat "$out/$s.sbatch"; fail "$s.sbatch: job name"; }
done
grep -q 'l$(touch pwned-label)' "$out/runs.sbatch" || { cat "$out/runs.sbatch"; fail "the label is not in the comment"; }
# Run the array script's lines before its exec with bash: comments only, nothing happens.
mkdir -p "$out/sandbox"
(cd "$out/sandbox" && grep -v '^exec ' "$out/runs.sbatch" | bash)
[ -z "$(ls -A "$out/sandbox")" ] || { ls -A "$out/sandbox"; fail "running the script created files"; }
echo "\$(...), backquotes and quotes in the name and a label: inert text in both scripts"
# A study folder whose path cannot go into an #SBATCH line: refused, not written.
study '"ok"' '"a"'
expect_rc 2 "$nappe" study "$out/study.toml" --executor slurm --dry-run --out "$out/with %a\$x"
grep -q "Slurm's #SBATCH lines cannot carry it" "$out/last.log" || { cat "$out/last.log"; fail "path not refused"; }
echo "a study folder with a space, % or \$: refused"
echo "PASS"
