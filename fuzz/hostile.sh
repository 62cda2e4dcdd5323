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
# Round three (issue 28): extreme names, output directories, signals in every phase.
LONG=$(head -c 65536 /dev/zero | tr '\0' p)
sed -e "s/robot puma:/robot $LONG:/" -e "s/puma\./$LONG./g" $ONE >"$T/long.cell"
python3 - "$T" <<'PY'
import sys
s = open('tests/fixtures/datasets/collision.xml').read()
open(sys.argv[1] + '/long.xml', 'w').write(s.replace('<name>a</name>', '<name>' + 'a' * 190000 + '</name>', 1))
PY
# Memory: a 1 GB address space is plenty for these (the round measured 2.8 GB).
lowmem() {
  local rc
  (ulimit -v 1500000; timeout 120 "$B" "$@" >/dev/null 2>"$T/err"); rc=$?
  if [ $rc -gt 2 ] || grep -q panicked "$T/err"; then bad "rc=$rc: ${*:0:3} :: $(head -c 200 "$T/err")"; fi
}
for c in check fmt compile orders "energy --n-t 60" "solve --time-limit 20" "sweep --time-limit 20"; do
  lowmem $c "$T/long.cell"
done
lowmem solve "$T/long.cell" --out "$T/long-out"
lowmem solve "$T/long.xml"; lowmem solve "$T/long.xml" --json; lowmem import "$T/long.xml" -o "$T/long-imp"

# A rerun into an --out directory keeps what cellc did not write; a link stays a link.
G2=$ONE
mkdir "$T/o" && "$B" solve $G2 --out "$T/o" >/dev/null 2>&1 || bad "first --out run"
cp $G2 "$T/o/plant.cell"; echo note >"$T/o/note.txt"; ln -s "$T/o" "$T/o-link"
"$B" solve "$T/o/plant.cell" --out "$T/o-link" >/dev/null 2>"$T/err" || bad "rerun: $(head -c 200 "$T/err")"
[ -f "$T/o/plant.cell" ] && [ -f "$T/o/note.txt" ] || bad "a rerun deleted the user's files"
[ -L "$T/o-link" ] || bad "a rerun replaced the link to the --out directory"
"$B" import tests/fixtures/datasets/order.xml -o "$T/o" >/dev/null 2>&1
[ -f "$T/o/plant.cell" ] || bad "import -o deleted the user's files"

# Signals in every phase of every solve kind: exit 130/143, and an incumbent is not lost.
# signal DELAY SIG EXPECT ARGS...: EXPECT `json` wants a JSON document on stdout.
signal() {
  local d=$1 sig=$2 want=$3; shift 3
  "$B" "$@" >"$T/sig.out" 2>"$T/err" & local p=$!
  sleep "$d"; kill -"$sig" $p 2>/dev/null; wait $p; local rc=$?
  if grep -q panicked "$T/err"; then bad "signal $sig at $d s: $*: panic"; return; fi
  case $rc in
    0|130|143) ;;
    *) bad "signal $sig at $d s: $*: rc=$rc $(head -c 200 "$T/err")"; return ;;
  esac
  if [ "$want" = json ] && [ $rc -ne 0 ] && ! grep -q "before any schedule" "$T/err"; then
    python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$T/sig.out" 2>/dev/null ||
      bad "signal $sig at $d s: $*: rc=$rc with no document on stdout"
  fi
}

"$B" import ../shared/datasets/generated/small_cells.xml --instance 0 >"$T/cyc.cell" 2>/dev/null
for sig in INT TERM; do
  for d in 0.2 1 3 8; do
    signal $d $sig json solve examples/four-robot-cell.cell --json --time-limit 30
    signal $d $sig json sweep examples/four-robot-cell.cell --json --time-limit 30
    signal $d $sig json solve ../shared/datasets/generated/small_cells.xml --all --json --time-limit 5
    [ -s "$T/cyc.cell" ] && signal $d $sig json solve "$T/cyc.cell" --json --time-limit 20
  done
done
echo done
