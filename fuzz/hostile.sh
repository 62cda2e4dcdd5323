#!/bin/bash
# The second round of hostile testing of issue 14 (docs/testing.md): every numeric flag of
# every command with hostile values; every command with a closed stdout, `| head -c 1` and a
# full disk; every output-file flag on a full disk; /dev/zero as every input. Prints one line
# per run that panics, exits other than 0/1/2, or outlives its timeout, and `done`.
# Run from the repository root after `cargo build`. Output files go to a symbolic link to
# /dev/full in a temporary directory, so that a cellc which renames over its output replaces
# the link, never the device.
set -u
B=${CELLC:-target/debug/cellc}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
ONE=examples/one-robot.cell; G=tests/cells/press-given.cell; S=examples/sampled-move.cell
CSV=examples/motions/loader-reach.csv; XML=tests/fixtures/datasets/order.xml
OP=(--op puma.reach)

bad() { echo "BAD $*"; }
# run TIMEOUT ARGS...: flags a panic, an exit code above 2 or a timeout.
run() {
  local t=$1; shift
  local rc
  (ulimit -v 6000000; timeout "$t" "$B" "$@" >/dev/null 2>"$T/err"); rc=$?
  if [ $rc -eq 124 ] || [ $rc -gt 2 ] || grep -q panicked "$T/err"; then
    bad "rc=$rc: $* :: $(head -c 200 "$T/err" | tr '\n' ' ')"
  fi
}

VALS=(0 -1 -0.5 1e308 1e-300 nan NaN inf -inf 1e20 18446744073709551616 4294967296 2147483648 '' ' ' 1x 0x10)
for v in "${VALS[@]}"; do
  for f in --rate --points --duration --n-tau --n-nu --n-t --stretch --refine; do
    run 30 trajectory $ONE "${OP[@]}" $f "$v"; done
  for f in --n-tau --n-nu --n-t --stretch --refine; do run 30 energy $ONE "${OP[@]}" $f "$v"; done
  # The SOCPs of --exact take 30-60 s in the debug build.
  run 120 energy $ONE "${OP[@]}" --n-t 40 --exact --at "$v"
  for f in --n-tau --n-nu --n-t --stretch --refine; do run 60 study $ONE "${OP[@]}" $f "$v"; done
  for f in --factors --n-tau --n-nu --n-t --stretch --refine; do run 30 profiles $ONE "${OP[@]}" $f "$v"; done
  run 30 orders $G --at "$v"
  for c in compile solve sweep; do
    for f in --cycle --time-limit --gap --threads --seed --node-limit; do
      [ $c = sweep ] && [ $f = --cycle ] && continue
      run 30 $c $G $f "$v"
    done
  done
  for f in --from --to --step; do run 30 sweep $G $f "$v"; done
  for f in --instance --pwl --segments; do run 30 solve $XML $f "$v"; done
done

CMDS=(
  "check $ONE $G" "fmt $G" "dynamics $S --input $CSV" "trajectory $ONE ${OP[*]}"
  "energy $ONE ${OP[*]} --n-t 100" "energy $ONE ${OP[*]} --n-t 100 --csv"
  "energy $ONE ${OP[*]} --n-t 100 --json" "study $ONE ${OP[*]} --n-t 100 --csv"
  "profiles $ONE ${OP[*]} --n-t 100" "profiles $ONE ${OP[*]} --n-t 100 --csv" "orders $G"
  "compile $G" "compile $G --mps" "solve $G" "solve $G --json" "sweep $G" "sweep $G --json"
  "solve $XML" "--help" "solve --help" "--version"
)
for c in "${CMDS[@]}"; do
  # A closed stdout: exit 0, nothing on stderr.
  { timeout 300 $B $c 2>"$T/err"; echo $? >"$T/rc"; } | true
  [ "$(cat "$T/rc")" = 0 ] && [ ! -s "$T/err" ] || bad "closed stdout: $c: rc=$(cat "$T/rc") $(head -c 200 "$T/err")"
  # A full disk on stdout: exit 1 with a message (`fmt --check` prints nothing: exit 0).
  timeout 300 $B $c >/dev/full 2>"$T/err"; rc=$?
  [ $rc -eq 1 ] && grep -q "cannot write" "$T/err" || bad "full stdout: $c: rc=$rc $(head -c 200 "$T/err")"
done

ln -s /dev/full "$T/full"
for c in "trajectory $ONE ${OP[*]} -o $T/full" "trajectory $ONE ${OP[*]} --plot $T/full" \
  "energy $ONE ${OP[*]} --n-t 100 --plot $T/full" "study $ONE ${OP[*]} --n-t 100 --plot $T/full" \
  "profiles $ONE ${OP[*]} --n-t 100 --plot $T/full" "compile $G -o $T/full" \
  "dynamics $S --input $CSV --output $T/full"; do
  timeout 300 $B $c >/dev/null 2>"$T/err"; rc=$?
  [ $rc -eq 1 ] && [ -L "$T/full" ] || bad "full output file: $c: rc=$rc $(head -c 200 "$T/err")"
done

ln -s /dev/zero "$T/zero.cell"; ln -s /dev/zero "$T/zero.xml"
for c in "check /dev/zero" "fmt /dev/zero" "compile /dev/zero" "energy $T/zero.cell" \
  "orders /dev/zero" "solve $T/zero.xml" "dynamics $S --input /dev/zero" \
  "dynamics /dev/zero --input $CSV"; do
  run 20 $c
done
echo done
