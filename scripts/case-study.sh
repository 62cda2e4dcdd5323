#!/usr/bin/env bash
# Regenerates docs/case-study.md and its figures (docs/case-study/*.svg) from
# examples/four-robot-cell.cell and examples/pumas-with-process-steps.cell: the paper's
# section IV (Wigström et al., IEEE T-ASE 2013) reproduced with cellc.
#
#   scripts/case-study.sh            # the full report (a few minutes on 2 cores)
#   scripts/case-study.sh --quick    # coarser sweep, for trying changes (not to be committed)
#
# Every number in the document is printed by cellc or measured here (wall times); the prose
# only states what holds for any result, or is filled in from the numbers below.
set -euo pipefail

cd "$(dirname "$0")/.."
STEP=5%
TO=150%
if [[ "${1:-}" == "--quick" ]]; then
    STEP=10%
    TO=130%
fi

cargo build --release --quiet
C=target/release/cellc
CELL=examples/four-robot-cell.cell
SKETCH=examples/pumas-with-process-steps.cell
OP=r4.out
DOC=docs/case-study.md
FIG=docs/case-study
mkdir -p "$FIG"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# run NAME CMD...: runs a cellc command, keeps its stdout in $TMP/NAME.txt and its wall time
# (seconds) in $TMP/NAME.time.
run() {
    local name=$1
    shift
    local t0 t1
    t0=$(date +%s.%N)
    "$@" >"$TMP/$name.txt"
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }' >"$TMP/$name.time"
    echo "  $name: $(cat "$TMP/$name.time") s" >&2
}
out() { grep -v '^wrote ' "$TMP/$1.txt"; }
secs() { cat "$TMP/$1.time"; }
# The sweep's row at RATIO (e.g. 100.0%), field N (3 none, 4 linear, 5 dynamic, 6 linear
# saving, 8 dynamic saving, 10 process energy, 11 / 13 savings without it).
row() { awk -v r="$2" -v f="$3" '$1 == r { print $f }' "$TMP/$1.txt"; }
# against LIN0 LIN10 DYN0 DYN10: a sentence comparing the four savings with the paper's.
against() {
    local l0 l10 d0 d10
    l0=$(compare "$1" 11)
    l10=$(compare "$2" 18)
    d0=$(compare "$3" 18)
    d10=$(compare "$4" 28)
    if [[ "$l0$l10$d0$d10" == belowbelowbelowbelow ]]; then
        echo "All four savings are below the paper's."
    elif [[ "$l0$l10$d0$d10" == aboveaboveaboveabove ]]; then
        echo "All four savings are above the paper's."
    else
        echo "Against the paper's figures, linear scaling's saving is $l0 at the minimum cycle and $l10 at +10 %; dynamic scaling's is $d0 and $d10."
    fi
}
# points A B: A - B with two decimals.
points() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a - b }'; }
# compare A B: "above" / "below" / "equal to" (A against B, numbers).
compare() { awk -v a="$1" -v b="$2" 'BEGIN { print (a > b) ? "above" : (a < b) ? "below" : "equal to" }'; }

echo "case study: $CELL" >&2
run check "$C" check "$CELL"
run energy "$C" energy "$CELL"
run solve "$C" solve "$CELL" --out "$TMP/solve"
cp "$TMP/solve/gantt.svg" "$FIG/gantt.svg"
run compile "$C" compile "$CELL" -o "$TMP/model.lp"
run orders "$C" orders "$CELL" --at 100%,101%,105%,110%
run profiles "$C" profiles "$CELL" --op "$OP" --factors 1,1.75,2.75 --plot "$FIG/fig3-power.svg"
run curves "$C" energy "$CELL" --op "$OP" --plot "$FIG/fig4-energy.svg"
run sweep "$C" sweep "$CELL" --from 100% --to "$TO" --step "$STEP" --out "$TMP/sweep"
cp "$TMP/sweep/sweep.svg" "$FIG/fig5-sweep.svg"
run study "$C" study "$CELL" --op "$OP" --plot "$FIG/fig6-study.svg"
run exact "$C" energy "$CELL" --op "$OP" --exact --at 100%,175%,275%,500%

# The same cell at a quarter of the speed and acceleration limits (a low programmed speed): the
# robots' files copied with the URDF path made absolute.
echo "slow variant" >&2
mkdir -p "$TMP/slow/lib"
sed -e "s#\"../../robots/ur10_robot.urdf\"#\"$PWD/robots/ur10_robot.urdf\"#" \
    -e 's#^        acceleration \[300, 300, 300, 600, 600, 600\] deg/s^2#        velocity [31, 31, 45, 46, 46, 46] deg/s\n        acceleration [75, 75, 75, 150, 150, 150] deg/s^2#' \
    examples/lib/four-ur10.cell >"$TMP/slow/lib/four-ur10.cell"
cp "$CELL" "$TMP/slow/four-robot-cell.cell"
grep -q 'velocity \[31' "$TMP/slow/lib/four-ur10.cell"
run slow_energy "$C" energy "$TMP/slow/four-robot-cell.cell"
run slow_sweep "$C" sweep "$TMP/slow/four-robot-cell.cell" --from 100% --to 120% --step 10%

echo "sketch: $SKETCH" >&2
run s_check "$C" check "$SKETCH"
run s_orders "$C" orders "$SKETCH" --at 100%,101%,105%,110%
run s_energy "$C" energy "$SKETCH"
run s_sweep "$C" sweep "$SKETCH" --from 100% --to "$TO" --step "$STEP" --out "$TMP/s_sweep"
cp "$TMP/s_sweep/sweep.svg" "$FIG/sketch-sweep.svg"

# Numbers pulled from the outputs above.
n_ops=$(grep -c "T0 =" "$TMP/energy.txt")
lin0=$(row sweep 100.0% 6)
dyn0=$(row sweep 100.0% 8)
lin10=$(row sweep 110.0% 6)
dyn10=$(row sweep 110.0% 8)
t0_op=$(awk 'NR == 1 { print $4 }' "$TMP/profiles.txt")
min_cycle=$(awk 'NR == 1 { print $(NF - 1), "s" }' "$TMP/sweep.txt")
t0_range=$(awk '/T0 =/ { print $4 }' "$TMP/energy.txt" | sort -n | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%s to %s s", lo, hi }')
milp_line=$(grep '^MILP:' "$TMP/solve.txt")
# The LP file's second line: `\ N columns (M integer), K rows`.
read -r n_cols n_int <<<"$(sed -n '2p' "$TMP/model.lp" | tr -d '(' | awk '{ print $2, $4 }')"
n_real=$((n_cols - n_int))
binaries=$(sed -n '/^Binary/,/^End/p' "$TMP/model.lp" | tr ' ' '\n' | grep '(' | sed 's/(.*//' | sort | uniq -c |
    awk '{ printf "%s%s `%s`", sep, $1, $2; sep = ", " }')
n_disj=$(echo "$milp_line" | sed -n 's/.* \([0-9]*\) disjunctions.*/\1/p')
o_free=$(sed -n 's/.*decided by the precedences, \([0-9]*\) free$/\1/p' "$TMP/orders.txt")
o_comb=$(sed -n 's/^combinations of the free ones: \([0-9]*\);.*/\1/p' "$TMP/orders.txt")
o_valid=$(sed -n 's/.*valid (no cycle with the precedences): \([0-9]*\)$/\1/p' "$TMP/orders.txt")
o_min=$(sed -n 's/^minimum cycle time by enumeration: \(.*\)$/\1/p' "$TMP/orders.txt")
o_at() { awk -v r="$1" '$3 == r { print $NF }' "$TMP/orders.txt"; }
o100=$(o_at 100.0%)
o101=$(o_at 101.0%)
o110=$(o_at 110.0%)
dp_per_op=$(awk -v t="$(secs energy)" -v n="$n_ops" 'BEGIN { printf "%.2f", t / n }')
slow_range=$(awk '/T0 =/ { print $4 }' "$TMP/slow_energy.txt" | sort -n | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%s to %s s", lo, hi }')
slow_lin0=$(row slow_sweep 100.0% 6)
slow_dyn0=$(row slow_sweep 100.0% 8)
slow_lin10=$(row slow_sweep 110.0% 6)
slow_dyn10=$(row slow_sweep 110.0% 8)
s_range=$(awk '/T0 =/ { print $4 }' "$TMP/s_energy.txt" | sort -n | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%s to %s s", lo, hi }')
s_holds=$(grep -o '[0-9]* hold' "$TMP/s_check.txt" | awk '{ n += $1 } END { print n }')
s_moves=$(grep -c 'T0 =' "$TMP/s_energy.txt")
s_watts=$(grep -o 'at [0-9.]* W' "$SKETCH" | awk '{ print $2 }' | sort -n | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%s to %s W", lo, hi }')
s_lin0=$(row s_sweep 100.0% 6)
s_dyn0=$(row s_sweep 100.0% 8)
s_lin10=$(row s_sweep 110.0% 6)
s_dyn10=$(row s_sweep 110.0% 8)
s_lin0x=$(row s_sweep 100.0% 11)
s_dyn0x=$(row s_sweep 100.0% 13)
s_lin10x=$(row s_sweep 110.0% 11)
s_dyn10x=$(row s_sweep 110.0% 13)
machine="$(nproc) cores ($(uname -m)), load average $(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo '?') at the end of the run"

cat >"$DOC" <<EOF
# Case study: the paper's section IV reproduced

<!-- Generated by scripts/case-study.sh from $CELL and $SKETCH; do not edit by hand. -->

Wigström, Lennartson, Vergnano and Breitholtz, *High level scheduling of energy optimal
trajectories* (IEEE T-ASE 2013), section IV, schedule four six-axis robots with 40 operations and
three shared zones, and report that against no scaling, linear scaling saves 11 % and dynamic
scaling 18 % of the energy at the minimum cycle time, and 18 % and 28 % with the cycle 10 %
longer. This page does the same with cellc on \`$CELL\`, then on the sketch
\`$SKETCH\`, whose fixed process energy hides most of the saving. Every number below is
printed by cellc (or, for wall times, measured by the script); regenerate the page, figures
included, with

\`\`\`sh
scripts/case-study.sh
\`\`\`

## The cell

The paper's cell was built in ABB RobotStudio and is not published: neither the robots, nor the
paths, nor the motor data. \`$CELL\` follows its description: four robots around one
workpiece, each with three tasks of one to five operations, the third task of each robot after
its other two, three zones (\`left\`, \`top\`, \`right\`) where one robot works at a time, $n_ops
motion operations with computed energy functions, holding power from the gravity torque when a
robot stands. The robots are Universal Robots UR10s with the masses, centres of mass and inertias
of ROS-Industrial's \`ur10_robot.urdf\` and cellc's generic drive (no public identification of
the UR10's motors exists; \`examples/lib/four-ur10.cell\` names every source). Two of them handle
the part, two weld; two precedences tie the welders' last tasks to the handlers' clamping and
turning.

\`\`\`text
\$ cellc check $CELL
$(out check)
\`\`\`

The energy-optimal schedule at 110 % of the minimum cycle (the cell's own bound), as a Gantt chart
with the zones:

![Gantt chart of the four-robot cell at 110 % of the minimum cycle](case-study/gantt.svg)

\`\`\`text
\$ cellc solve $CELL
$(sed -n '1,4p' "$TMP/solve.txt")
...
$(sed -n '/^robot /,$p' "$TMP/solve.txt" | grep -v '^wrote ')
\`\`\`

## One operation: power profiles and energy functions (Fig. 3 and 4)

The sample operation is \`$OP\`, the longest of the cell ($t0_op s time-optimal; the time-optimal
durations of all operations range from $t0_range). Its power profile at T0, 1.75·T0 and 2.75·T0
under dynamic scaling (paper Fig. 3: dotted the time-optimal, solid and dashed the stretched
ones); \`predicted\` is the energy function's value (the exact method, the default), \`recomputed\` the energy of the traced
trajectory at the controller rate through inverse dynamics:

\`\`\`text
\$ cellc profiles $CELL --op $OP --factors 1,1.75,2.75 --plot fig3-power.svg
$(out profiles)
\`\`\`

![Power profiles of the sample operation](case-study/fig3-power.svg)

Its three energy functions (paper Fig. 4): dynamic scaling (solid), linear scaling (dotted), and
the time-optimal motion followed by holding still at its end pose (dashed):

\`\`\`text
\$ cellc energy $CELL --op $OP --plot fig4-energy.svg
$(out curves)
\`\`\`

![Energy functions of the sample operation](case-study/fig4-energy.svg)

## The whole cell: energy against cycle time (Fig. 5)

For each cycle bound from the minimum to $TO of it, the least-energy schedule under each scaling,
each checked by cellc's independent checker (energy recomputed from the true energy functions):

\`\`\`text
\$ cellc sweep $CELL --from 100% --to $TO --step $STEP
$(out sweep)
\`\`\`

![Energy per cycle against cycle time](case-study/fig5-sweep.svg)

| saving against no scaling | paper, linear | cellc, linear | paper, dynamic | cellc, dynamic |
|---|---|---|---|---|
| at the minimum cycle time | 11 % | $lin0 % | 18 % | $dyn0 % |
| at the minimum + 10 % | 18 % | $lin10 % | 28 % | $dyn10 % |

$(against "$lin0" "$lin10" "$dyn0" "$dyn10") Dynamic scaling adds $(points "$dyn0" "$lin0") and $(points "$dyn10" "$lin10") percentage points to
linear scaling's saving (the paper: 7 and 10). What differs between the two studies, and why
the figures need not agree:

- **Robots and motors.** The paper's robots are ABB industrial robots, modelled in RobotStudio,
  whose parameters it does not give. Here they are UR10s (10 kg payload, 1.3 m reach): masses
  and inertias from the URDF (cylinder approximations of the links), no friction (the URDF gives
  none), and cellc's generic drive (R = 0.35 Ω, K_T = K_V = 0.12 N·m/A, gear 101) since no
  published motor identification of the UR10 exists. The split of the energy between copper loss
  (which slower motion reduces) and holding against gravity (which a longer motion costs more
  of) depends on exactly these values.
- **Durations.** The paper's sample operation takes about 10 s and its cycle about 100 s. The
  UR10 under its URDF speed and torque limits and this cell's acceleration limits moves faster:
  the operations here take $t0_range and the minimum cycle is $min_cycle. Slower motions are
  not simply a stretched version of this cell: with a quarter of the speed and acceleration
  limits (a low programmed speed; the last section runs it) the operations take $slow_range,
  and the savings at the minimum cycle and at +10 % become $slow_lin0 / $slow_dyn0 % and
  $slow_lin10 / $slow_dyn10 % (linear / dynamic). Gravity, not acceleration, then sets most
  of the torque, and the copper loss of holding against it grows with every second, whichever
  way the motion is timed.
- **Paths and schedule structure.** The paper's paths, zone assignments and precedences are
  not published; this cell's are plausible ones of the same shape, not the same ones.
- **Regeneration.** The paper does not consider regenerative braking, and neither does this
  cell (\`regeneration none\`: a joint's negative power is lost, not credited to another joint
  or recovered). The paper found every energy function convex; cellc's PWL approximation
  needs the \`inc\` binaries below where a computed function is not.
- **The scheduler.** The paper fits a convex polynomial to each energy function and solves every
  ordering of the zones as a nonlinear program; cellc approximates each function piecewise
  linearly (to 0.5 %; non-convex ones through binaries of an incremental formulation) and solves one MILP by branch and
  bound to a 0.01 % gap. Both are optimal for their model of the energy functions; the checker
  reports the difference between the MILP's objective and the true energy.
- **Holding power.** Both count the gravity holding power of a standing robot; cellc counts it at
  the pose where the robot stands (home between tasks, the end pose of an operation that ends
  early), the paper as a first-degree term per robot.

## Accuracy of the DP for the sample operation (Fig. 6)

The error of E*(t_f) on [T0, 5·T0] as each grid axis is varied, against a run at 4 times the base
on that axis (the paper's Fig. 6 plots the same normalised RMS error; its benchmarks were
30/119/186, 120/96/744 and 30/50/2961):

\`\`\`text
\$ cellc study $CELL --op $OP --plot fig6-study.svg
$(out study)
\`\`\`

![DP convergence for the sample operation](case-study/fig6-study.svg)

A study of the DP against finer runs of itself shares the DP's own faults, so cellc also checks it
against a different method: the exact optimum of the convex formulation of the same path and
duration, a second-order cone program (Clarabel). \`bound\` is the SOCP's certified lower bound
and \`gap\` the distance of its value above that bound: where the gap is near zero the SOCP value
is the optimum of the discretised problem and \`DP-ex\` is the DP's true error; where the gap is
large the SOCP value is only an upper bound (its motion ends at \`T*\` and the robot then holds),
and a negative \`DP-ex\` there means the DP found the better trajectory.

\`\`\`text
\$ cellc energy $CELL --op $OP --exact --at 100%,175%,275%,500%
$(out exact)
\`\`\`

## The MILP and the time of each stage

The paper's scheduling problem has 82 real and 32 binary variables (its σ_ij,lm come in pairs
that sum to one, so 16 orderings to choose), 1280 valid integer combinations and, near the
minimum cycle, 44 feasible ones, each solved as a nonlinear program. cellc compiles the cell
into one MILP:

\`\`\`text
\$ cellc compile $CELL -o model.lp; head -2 model.lp
$(sed -n '1,2p' "$TMP/model.lp")
\$ cellc solve $CELL   # (the MILP line)
$milp_line
\`\`\`

| | paper | cellc |
|---|---|---|
| real variables | 82 (start and finish per operation, cycle) | $n_real (start and duration per operation, energy epigraphs, PWL segment fractions, idle times, cycle) |
| binary variables | 32 (16 orderings) | $n_int: $binaries |
| orderings to choose | 16 | $n_disj disjunctions in the MILP (zone pairs and task orders that the precedences and time windows leave open); $o_free by the precedences alone |
| integer combinations | 1280 valid, 44 feasible near the minimum cycle, each solved | $o_comb combinations of the $o_free, $o_valid valid (no cycle); feasible: $o100 at the minimum cycle, $o101 within 1 %, $o110 within 10 %; none solved one by one: branch and bound (HiGHS) |

\`excl\` binaries order two robots' operations in a zone (paper eq. 19), \`order\` a robot's free
tasks; \`inc\` binaries select segments of the piecewise-linear energy functions that are not
convex, which the paper's convex polynomials did not need.

The paper's counts come from enumerating the orderings; \`cellc orders\` does the same for
comparison, with every duration at its shortest (T0), and finds the minimum cycle time by
enumeration, without the MILP: $o_min, which is to be compared with the MILP's minimum in the sweep
above ($min_cycle).

\`\`\`text
\$ cellc orders $CELL --at 100%,101%,105%,110%
$(out orders)
\`\`\`

Wall time of each stage in this run ($machine; the sweep solves $((3 * $(grep -c '%  ' "$TMP/sweep.txt" || true))) MILPs):

| stage | paper (MATLAB, 2.66 GHz Core2 Quad) | cellc |
|---|---|---|
| energy functions (paper: DP; cellc: the exact method, the default; $n_ops operations) | about 40 s per operation (N_τ = 30, N_ν = 50, N_t = 186) | $(secs energy) s for all, $dp_per_op s per operation (\`cellc energy\`) |
| schedule at 110 % (minimum cycle, energy functions, MILP, check) | most subproblems < 10 s each, 44 to 1280 of them | $(secs solve) s (\`cellc solve\`, energy functions included) |
| sweep, 3 scalings | not given | $(secs sweep) s (\`cellc sweep\`) |
| DP accuracy study | not given | $(secs study) s (\`cellc study\`) |
| exact optima (SOCP) at the breakpoints and 4 durations | none | $(secs exact) s |

The energy functions: $(sed -n 's/^\(DP grid\|exact method\): //p' "$TMP/curves.txt").

## The same cell at a low programmed speed

\`$CELL\` with every robot's speed limits set to a quarter of the URDF's and its acceleration
limits to a quarter of the cell's (\`velocity [31, 31, 45, 46, 46, 46] deg/s\`, \`acceleration [75,
75, 75, 150, 150, 150] deg/s^2\`), nothing else changed; the operations' time-optimal durations
range from $slow_range:

\`\`\`text
\$ cellc sweep four-robot-cell-slow.cell --from 100% --to 120% --step 10%
$(out slow_sweep)
\`\`\`

## The sketch cell: fixed process energy dilutes the saving

\`$SKETCH\` has the same shape (four robots, 40 operations, three zones, three tasks per
robot) but on Puma 560s: $s_moves motions of $s_range (time-optimal) and $s_holds process steps
(\`hold\`, $s_watts). The process steps' duration and power are fixed, so their energy is the
same under every scaling: it adds to every total and divides every saving. \`process J\` is that
energy in each schedule; the starred columns are the savings on the rest (motion and holding),
the energy scaling can act on. They are not the savings of the cell without its process steps:
the steps still take time in the schedule and occupy their zones.

\`\`\`text
\$ cellc check $SKETCH
$(out s_check)
\$ cellc orders $SKETCH --at 100%,101%,105%,110%
$(out s_orders)
\$ cellc sweep $SKETCH --from 100% --to $TO --step $STEP
$(out s_sweep)
\`\`\`

![Energy per cycle against cycle time, sketch cell](case-study/sketch-sweep.svg)

| saving against no scaling | paper, linear | sketch, linear (total / without process) | paper, dynamic | sketch, dynamic (total / without process) |
|---|---|---|---|---|
| at the minimum cycle time | 11 % | $s_lin0 % / $s_lin0x % | 18 % | $s_dyn0 % / $s_dyn0x % |
| at the minimum + 10 % | 18 % | $s_lin10 % / $s_lin10x % | 28 % | $s_dyn10 % / $s_dyn10x % |

The paper's cell has no process steps ("40 operations, all for which an energy function is
computed"), so its savings compare with the starred columns here and with the first part of this
page, not with the sketch's totals.
EOF
echo "wrote $DOC" >&2
