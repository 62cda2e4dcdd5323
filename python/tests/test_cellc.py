"""The Python package against the command line, bit for bit.

Each test runs the ``cellc`` binary on the same input as the package and compares: JSON
documents as text or after both sides pass through the same JSON rounding, trajectory samples
as the CSV's digits. The binary is ``$CELLC_BIN``, else ``target/debug/cellc``, else
``target/release/cellc`` under the repository's root.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import cellc

ROOT = Path(__file__).resolve().parents[2]
TWO_ROBOTS = ROOT / "examples" / "two-robots.cell"
HAND_OVER = ROOT / "examples" / "cyclic" / "bench-hand-over.cell"
ORDER_XML = ROOT / "tests" / "fixtures" / "datasets" / "order.xml"


def _binary() -> Path:
    env = os.environ.get("CELLC_BIN")
    if env:
        return Path(env)
    for p in (ROOT / "target" / "debug" / "cellc", ROOT / "target" / "release" / "cellc"):
        if p.exists():
            return p
    pytest.skip("no cellc binary: build it (cargo build) or set CELLC_BIN")


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Runs the command line from the repository's root (as the README's commands)."""
    return subprocess.run(
        [str(_binary()), *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=check,
    )


def rounded(values) -> list:
    """Floats as the JSON documents write them (12 significant digits, null if not finite)."""
    return [cellc.json_round(float(v)) for v in values]


@pytest.fixture(scope="module")
def cell() -> cellc.Cell:
    return cellc.load(TWO_ROBOTS)


# ------------------------------------------------------------------------------------------
# Loading


def test_load_names_the_cell(cell: cellc.Cell) -> None:
    assert cell.name == "press line"
    assert cell.robots == ["loader", "welder"]
    assert "loader.insert" in cell.operations
    assert "loader.release" not in cell.motions
    assert cell.regeneration == "bus"


def test_cell_error_carries_the_position(tmp_path: Path) -> None:
    bad = tmp_path / "broken.cell"
    bad.write_text(
        'cell "broken" {\n'
        "    cycle <= 10 s\n"
        "}\n"
        "\n"
        "robot r: puma560 {\n"
        "    home [0, 0, 0, 0, 0, 0] deg\n"
        "}\n"
        "\n"
        "task r.t {\n"
        "    move m through [home, [10, 0, 0, 0, 0, 0]] parsecs\n"
        "}\n"
    )
    with pytest.raises(cellc.CellError) as info:
        cellc.load(bad)
    e = info.value
    assert isinstance(e, Exception)
    assert e.file is not None and Path(e.file).name == "broken.cell"
    assert e.line == 10
    assert isinstance(e.column, int) and e.column >= 1
    # The message is what `cellc check` prints, position included.
    out = run_cli("check", str(bad), check=False)
    assert out.returncode == 1
    assert e.message.strip() == out.stderr.strip()
    assert f"{e.line}:{e.column}" in e.message


def test_cell_error_of_a_missing_file(tmp_path: Path) -> None:
    with pytest.raises(cellc.CellError) as info:
        cellc.load(tmp_path / "nowhere.cell")
    assert "nowhere.cell" in str(info.value)


def test_unknown_operation_is_a_key_error(cell: cellc.Cell) -> None:
    with pytest.raises(KeyError, match="no operation `nope`"):
        cell.energy("nope")
    with pytest.raises(ValueError, match="not a motion"):
        cell.energy("loader.release")


@pytest.mark.parametrize(
    "kwargs",
    [
        {"method": "fast"},
        {"regeneration": "some"},
    ],
)
def test_bad_energy_arguments_are_value_errors(cell: cellc.Cell, kwargs) -> None:
    with pytest.raises(ValueError):
        cell.energy("loader.insert", **kwargs)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"cycle": "fast"},
        {"cycle": -3.0},
        {"cycle": True},
        {"time_limit": 0},
        {"time_limit": float("nan")},
        {"node_limit": 0},
        {"scaling": "quadratic"},
    ],
)
def test_bad_solve_arguments_are_value_errors(cell: cellc.Cell, kwargs) -> None:
    with pytest.raises(ValueError):
        cell.solve(**kwargs)


# ------------------------------------------------------------------------------------------
# Energy functions


@pytest.mark.parametrize("method", [None, "dp"])
def test_energy_functions_match_the_cli(cell: cellc.Cell, method) -> None:
    op = "loader.insert"
    f = cell.energy(op, method=method)
    args = ["energy", str(TWO_ROBOTS), "--op", op, "--json"]
    if method:
        args += ["--method", method]
    text = run_cli(*args).stdout
    # The package's document is the command line's, byte for byte.
    assert f.json == text
    doc = json.loads(text)["operations"][0]
    assert doc["op"] == f.op == op
    assert isinstance(f.durations, np.ndarray) and f.durations.dtype == np.float64
    assert len(f.durations) == len(f.dynamic) == len(f.linear) == len(f.none)
    assert rounded(f.durations) == doc["durations_s"]
    assert rounded(f.dynamic) == doc["dynamic_J"]
    assert rounded(f.linear) == doc["linear_J"]
    assert rounded(f.none) == doc["none_J"]
    assert cellc.json_round(f.t0) == doc["t0_s"]
    assert f.method == (method or cell.energy_method)
    assert f["durations"] is f.durations


def test_energy_regeneration_changes_the_functions(cell: cellc.Cell) -> None:
    bus = cell.energy("welder.approach")
    full = cell.energy("welder.approach", regeneration="full")
    assert bus.regeneration == "bus" and full.regeneration == "full"
    # Crediting regenerated energy can only lower the energy of the same motion at T0.
    assert bus.durations[0] == full.durations[0] == bus.t0
    assert full.none[0] <= bus.none[0] + 1e-9
    assert full.linear[0] <= bus.linear[0] + 1e-9
    assert not np.array_equal(full.none, bus.none)


# ------------------------------------------------------------------------------------------
# Trajectories


def _fixed(v: float) -> str:
    """What `cellc trajectory -o` writes for a value: nine decimals, never -0.000000000."""
    s = f"{v:.9f}"
    if s.startswith("-") and set(s[1:]) <= {"0", "."}:
        return s[1:]
    return s


@pytest.mark.parametrize("duration", [None, 1.6])
def test_trajectory_matches_the_cli_csv(cell: cellc.Cell, tmp_path: Path, duration) -> None:
    op = "loader.insert"
    out = tmp_path / "out.csv"
    args = ["trajectory", str(TWO_ROBOTS), "--op", op, "-o", str(out)]
    if duration is not None:
        args += ["--duration", f"{duration}s"]
    run_cli(*args)
    rows = list(csv.reader(io.StringIO(out.read_text())))
    head, body = rows[0], rows[1:]
    tr = cell.trajectory(op, duration=duration)
    n, dof = tr.q.shape
    assert head == (
        ["t"]
        + [f"{k}{j}" for k in ("q", "qd", "qdd", "tau") for j in range(1, dof + 1)]
        + ["p_total"]
    )
    assert len(body) == n == len(tr.t) == len(tr.power)
    assert tr.qd.shape == tr.qdd.shape == tr.tau.shape == (n, dof)
    for k, row in enumerate(body):
        ours = [f"{tr.t[k]:.6f}"]
        for a in (tr.q, tr.qd, tr.qdd, tr.tau):
            ours += [_fixed(v) for v in a[k]]
        ours.append(_fixed(tr.power[k]))
        assert ours == row, f"sample {k}"
    # The energy is the trapezoidal rule over the power samples.
    trapezoid = getattr(np, "trapezoid", None) or getattr(np, "trapz")
    assert math.isclose(tr.energy, float(trapezoid(tr.power, tr.t)), rel_tol=1e-9, abs_tol=1e-9)
    if duration is None:
        assert tr.predicted is None and tr.label == "time-optimal, T0"
    else:
        assert math.isclose(tr.duration, duration)
        assert tr.predicted is not None


def test_trajectory_rate_as_text_or_seconds(cell: cellc.Cell) -> None:
    a = cell.trajectory("welder.leave", rate="8ms")
    b = cell.trajectory("welder.leave", rate=0.008)
    assert np.array_equal(a.t, b.t) and np.array_equal(a.tau, b.tau)
    assert math.isclose(a.t[1] - a.t[0], 0.008)
    with pytest.raises(ValueError):
        cell.trajectory("welder.leave", rate="8 parsecs")
    with pytest.raises(ValueError):
        cell.trajectory("welder.leave", rate=1e-6)
    with pytest.raises(ValueError):
        cell.trajectory("welder.leave", duration=2.0, scaling="quadratic")


# ------------------------------------------------------------------------------------------
# Solving


@pytest.fixture(scope="module")
def solved(cell: cellc.Cell) -> cellc.SolveResult:
    return cell.solve()


def test_solve_matches_the_cli(solved: cellc.SolveResult) -> None:
    text = run_cli("solve", str(TWO_ROBOTS), "--json").stdout
    assert solved.json == text
    doc = json.loads(text)
    assert solved.energy_J == doc["energy"]["total_J"]
    assert solved.status == doc["solver"]["status"]
    assert solved.gap == doc["solver"]["gap"]
    assert solved.check.ok is doc["check"]["ok"] is True
    assert solved.check.violations == []
    assert [o.name for o in solved.schedule] == [o["name"] for o in doc["operations"]]
    for ours, theirs in zip(solved.schedule, doc["operations"]):
        assert ours.start == theirs["start_s"]
        assert ours.duration == theirs["duration_s"]
        assert ours.energy == theirs["energy_J"]
    assert solved.baseline_J == doc["baseline"]["total_J"]


def test_the_readme_one_liner_prints_the_cli_number() -> None:
    out = subprocess.run(
        [
            sys.executable,
            "-c",
            "import cellc; print(cellc.load('examples/two-robots.cell').solve().energy_J)",
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    doc = json.loads(run_cli("solve", "examples/two-robots.cell", "--json").stdout)
    assert out.stdout.strip() == repr(doc["energy"]["total_J"])


def test_solve_with_options_matches_the_cli(cell: cellc.Cell) -> None:
    r = cell.solve(cycle="120%min", scaling="linear", node_limit=200)
    text = run_cli(
        "solve", str(TWO_ROBOTS), "--json", "--cycle", "120%min", "--scaling", "linear",
        "--node-limit", "200",
    ).stdout
    assert r.json == text
    assert r.scaling == "linear"


def test_solve_cycle_in_seconds(cell: cellc.Cell, solved: cellc.SolveResult) -> None:
    seconds = solved.cycle_bound_s
    r = cell.solve(cycle=seconds)
    assert r.cycle_bound_s == seconds
    text = run_cli("solve", str(TWO_ROBOTS), "--json", "--cycle", f"{seconds!r}s").stdout
    assert r.json == text


def test_a_bound_below_the_minimum_is_a_cell_error(cell: cellc.Cell) -> None:
    with pytest.raises(cellc.CellError):
        cell.solve(cycle="50%min")


# ------------------------------------------------------------------------------------------
# Datasets


@pytest.mark.parametrize(
    "path,instance",
    [(HAND_OVER, 0), (ORDER_XML, 0)],
    ids=["cyclic-cell", "dataset-xml"],
)
def test_dataset_instance_matches_the_cli(path: Path, instance: int) -> None:
    if not path.exists():
        pytest.skip(f"{path} is missing")
    # A node limit keeps the package's row the same on any machine. (The command line does
    # not apply --node-limit to a dataset; these instances solve to optimality long before
    # the limit, so both rows are the same.)
    row = cellc.solve_dataset(path, instance=instance, node_limit=100_000)
    text = run_cli(
        "solve", str(path), "--instance", str(instance), "--json", "--node-limit", "100000"
    ).stdout
    cli_row = json.loads(text)["instances"][0]
    assert json.loads(row.json) == cli_row
    assert row.energy_J == cli_row["energy_J"]
    assert row.status == cli_row["status"] == "optimal"
    assert row.ok
    assert row.schedule == cli_row["schedule"]


def test_dataset_of_the_benchmark() -> None:
    path = Path(os.environ.get("CELLC_DATASETS", ROOT.parent / "shared" / "datasets"))
    path = path / "extra_small_cells.xml"
    if not path.exists():
        pytest.skip("the shared datasets are not beside the repository")
    row = cellc.solve_dataset(path, instance=0, node_limit=2000)
    assert row.instance == 0 and row.robots >= 1
    assert row.ok, row.violations


def test_bad_dataset_arguments() -> None:
    with pytest.raises(ValueError, match="instance 7"):
        cellc.solve_dataset(HAND_OVER, instance=7)
    with pytest.raises(ValueError, match="cellc.load"):
        cellc.solve_dataset(TWO_ROBOTS)
    with pytest.raises(ValueError, match="solve_dataset"):
        cellc.load(HAND_OVER)


def test_dataset_error_carries_the_position(tmp_path: Path) -> None:
    bad = tmp_path / "broken.xml"
    bad.write_text("<dataset>\n  <instances>\n    <instance>\n  </instances>\n</dataset>\n")
    with pytest.raises(cellc.CellError) as info:
        cellc.solve_dataset(bad)
    e = info.value
    assert e.line is not None and e.line >= 1
    assert e.file is not None and e.file.endswith("broken.xml")


# ------------------------------------------------------------------------------------------
# Ctrl-C

_INTERRUPTED_CHILD = r"""
import json, sys
import cellc
cell = cellc.load(sys.argv[1])
print("loaded", flush=True)
try:
    r = cell.solve()
    print(json.dumps({"interrupted": False, "status": r.status}), flush=True)
except KeyboardInterrupt as e:
    assert isinstance(e, cellc.SolveInterrupted)
    r = e.result
    print(json.dumps({
        "interrupted": True,
        "status": None if r is None else r.status,
        "ok": None if r is None else r.check.ok,
    }), flush=True)
"""


@pytest.mark.skipif(not hasattr(signal, "SIGINT") or os.name != "posix", reason="POSIX signals")
def test_ctrl_c_stops_the_solve_and_keeps_the_best_schedule() -> None:
    # The four-robot cell takes seconds to solve; SIGINT comes while its energy functions are
    # computed, so the solver stops as soon as it starts, with whatever schedule it has.
    child = subprocess.Popen(
        [sys.executable, "-c", _INTERRUPTED_CHILD, str(ROOT / "examples" / "four-robot-cell.cell")],
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert child.stdout is not None
        assert child.stdout.readline().strip() == "loaded"
        time.sleep(0.5)
        child.send_signal(signal.SIGINT)
        out, _ = child.communicate(timeout=300)
    finally:
        if child.poll() is None:
            child.kill()
    assert child.returncode == 0
    got = json.loads(out)
    assert got["interrupted"] is True
    if got["status"] is not None:
        assert got["status"] == "interrupted"
        assert got["ok"] is True
