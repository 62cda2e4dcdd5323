//! `cellc._cellc`: the compiled core of the Python package `cellc`.
//!
//! A thin layer over the facade at the root of the `cellc` crate: it calls exactly the
//! library functions the command line calls (`cellc::load_any`, `cellc::energy_function`,
//! `cellc::motion`, `cellc::solve_cell`, `cellc::solve_instance`), with the options built the
//! same way, so that Python gets the command line's numbers bit for bit. The public API, its
//! docstrings and result classes live in the pure-Python package (`python/cellc/`); this
//! module returns plain values: NumPy arrays, dicts and the JSON documents' text.
//!
//! No Rust panic reaches Python as such: every call into the library runs under
//! [`guard`], which turns a panic into a `RuntimeError`.

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::thread;
use std::time::{Duration, Instant};

use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyKeyError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyString};

use cellc::{
    AnyCell, CycleBound, CyclicOptions, Dataset, Diagnostic, EnergyMethod, Interrupt, LoadError,
    MotionRequest, MotionScaling, OpId, OperationKind, PipelineError, Regeneration, Scaling,
    ScheduleOptions, SolveOptions, SolveRequest, SourceMap,
};

/// How often the calling thread looks for Ctrl-C while a solve runs.
const POLL: Duration = Duration::from_millis(50);

/// The shortest sampling period, s: the file's `controller_period` has the same floor.
const MIN_PERIOD: f64 = 1e-4;

/// The default time limit of a dataset instance, s (as `cellc solve FILE.xml`).
const DATASET_TIME_LIMIT: f64 = 60.0;

/// The most branch-and-bound nodes a solve may be given (as `--node-limit`).
const MAX_NODES: u64 = i32::MAX as u64;

// ---------------------------------------------------------------------------------------------
// Errors

/// The text of a panic's payload.
fn panic_text(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// A panic of the library as a Python `RuntimeError`.
fn panic_error(p: &(dyn Any + Send)) -> PyErr {
    PyRuntimeError::new_err(format!(
        "internal error in cellc (please report it): {}",
        panic_text(p)
    ))
}

/// Runs `f`, a call into the library, turning a panic into a `RuntimeError`.
fn guard<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| Err(panic_error(p.as_ref())))
}

/// A `cellc.CellError` (defined in Python) with the rendered `message` and the position of
/// the first error among `diags` (its primary span), if it has one.
fn cell_error(py: Python<'_>, sources: &SourceMap, diags: &[Diagnostic], message: String) -> PyErr {
    let first = diags
        .iter()
        .find(|d| d.is_error())
        .or_else(|| diags.first());
    let loc = first
        .and_then(|d| d.primary.as_ref())
        .and_then(|(span, _)| sources.location(*span));
    let (file, line, column) = match loc {
        Some(l) => (Some(l.file), Some(l.line), Some(l.column)),
        None => (None, None, None),
    };
    let made = py
        .import("cellc")
        .and_then(|m| m.getattr("CellError"))
        .and_then(|cls| cls.call1((message.clone(), file, line, column)));
    match made {
        Ok(e) => PyErr::from_value(e),
        Err(_) => PyRuntimeError::new_err(message),
    }
}

/// A load failure as `cellc.CellError`.
fn load_error(py: Python<'_>, f: &LoadError) -> PyErr {
    cell_error(py, &f.sources, &f.diagnostics(), f.render())
}

/// A pipeline error: a bad argument as `ValueError`, the rest as `cellc.CellError` placed in
/// the cell's sources.
fn pipeline_error(py: Python<'_>, cell: &cellc::Cell, e: &PipelineError) -> PyErr {
    match e {
        PipelineError::TooManySamples { .. } | PipelineError::CycleTooLong { .. } => {
            PyValueError::new_err(e.to_string())
        }
        PipelineError::Threads(_) => PyRuntimeError::new_err(e.to_string()),
        _ => {
            let diags = e.diagnostics(cell);
            let text = cellc::render_diagnostics(&cell.sources, &diags);
            cell_error(py, &cell.sources, &diags, text)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Arguments

/// True for Python's `bool` (an `int` subclass, never a number of seconds here).
fn is_bool(v: &Bound<'_, PyAny>) -> bool {
    v.is_instance_of::<PyBool>()
}

/// A time argument (`name` for the message): seconds as a number, or a string with a unit.
fn time_arg(name: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    let bad = |why: String| PyValueError::new_err(format!("{name}: {why}"));
    if let Ok(s) = v.cast::<PyString>() {
        return cellc::parse_period(&s.to_cow()?).map_err(bad);
    }
    if is_bool(v) {
        return Err(bad(
            "expected seconds (a number) or a string like `4ms`".into()
        ));
    }
    let x: f64 = v
        .extract()
        .map_err(|_| bad("expected seconds (a number) or a string like `4ms`".into()))?;
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(bad(format!(
            "must be a positive number of seconds, got {x}"
        )))
    }
}

/// `cycle=`: seconds as a number, or a string `95s`, `1500ms`, `2min`, `110%min`
/// ([`CycleBound::parse`]).
fn cycle_arg(v: &Bound<'_, PyAny>) -> PyResult<CycleBound> {
    let text = if let Ok(s) = v.cast::<PyString>() {
        s.to_cow()?.into_owned()
    } else if is_bool(v) {
        return Err(PyValueError::new_err(
            "cycle: expected seconds (a number) or a string like `95s` or `110%min`",
        ));
    } else {
        let x: f64 = v.extract().map_err(|_| {
            PyValueError::new_err(
                "cycle: expected seconds (a number) or a string like `95s` or `110%min`",
            )
        })?;
        // Display writes the shortest text that reads back as the same f64.
        format!("{x}")
    };
    CycleBound::parse(&text).map_err(PyValueError::new_err)
}

/// `time_limit=`: seconds, finite and > 0.
fn time_limit_arg(v: Option<f64>) -> PyResult<Option<f64>> {
    match v {
        Some(t) if !(t.is_finite() && t > 0.0) => Err(PyValueError::new_err(format!(
            "time_limit must be a number of seconds > 0, got {t}"
        ))),
        v => Ok(v),
    }
}

/// `node_limit=`: 1..2147483647.
fn node_limit_arg(v: Option<i64>) -> PyResult<Option<u64>> {
    match v {
        None => Ok(None),
        Some(n) if n >= 1 && (n as u64) <= MAX_NODES => Ok(Some(n as u64)),
        Some(n) => Err(PyValueError::new_err(format!(
            "node_limit must be a whole number from 1 to {MAX_NODES}, got {n}"
        ))),
    }
}

/// `method=`: `exact` or `dp`.
fn method_arg(v: Option<&str>) -> PyResult<Option<EnergyMethod>> {
    match v {
        None => Ok(None),
        Some("exact") => Ok(Some(EnergyMethod::Exact)),
        Some("dp") => Ok(Some(EnergyMethod::Dp)),
        Some(o) => Err(PyValueError::new_err(format!(
            "method must be \"exact\" or \"dp\", got {o:?}"
        ))),
    }
}

/// `regeneration=`: `full`, `bus` or `none`.
fn regeneration_arg(v: Option<&str>) -> PyResult<Option<Regeneration>> {
    match v {
        None => Ok(None),
        Some("full") => Ok(Some(Regeneration::Full)),
        Some("bus") => Ok(Some(Regeneration::Bus)),
        Some("none") => Ok(Some(Regeneration::None)),
        Some(o) => Err(PyValueError::new_err(format!(
            "regeneration must be \"full\", \"bus\" or \"none\", got {o:?}"
        ))),
    }
}

/// `scaling=` of a solve: `dynamic`, `linear` or `none`.
fn scaling_arg(v: Option<&str>) -> PyResult<Option<Scaling>> {
    match v {
        None => Ok(None),
        Some("dynamic") => Ok(Some(Scaling::Dynamic)),
        Some("linear") => Ok(Some(Scaling::Linear)),
        Some("none") => Ok(Some(Scaling::None)),
        Some(o) => Err(PyValueError::new_err(format!(
            "scaling must be \"dynamic\", \"linear\" or \"none\", got {o:?}"
        ))),
    }
}

fn regeneration_name(r: Regeneration) -> &'static str {
    match r {
        Regeneration::Full => "full",
        Regeneration::Bus => "bus",
        Regeneration::None => "none",
    }
}

fn method_name(m: EnergyMethod) -> &'static str {
    match m {
        EnergyMethod::Exact => "exact",
        EnergyMethod::Dp => "dp",
    }
}

// ---------------------------------------------------------------------------------------------
// Arrays

fn array1<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// Rows of equal length as a 2-D array (`rows × width`).
fn array2<'py>(py: Python<'py>, rows: &[Vec<f64>], width: usize) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    if flat.len() != rows.len() * width {
        return Err(PyRuntimeError::new_err(
            "internal error in cellc: ragged samples",
        ));
    }
    let a = PyArray1::from_vec(py, flat);
    Ok(a.reshape([rows.len(), width])?.into_any())
}

// ---------------------------------------------------------------------------------------------
// Solving on a worker thread, watching for Ctrl-C

/// Runs `work` on a worker thread with the GIL released, looking for signals on the calling
/// thread every [`POLL`]. On Ctrl-C (a `KeyboardInterrupt` from `check_signals`) it requests
/// `interrupt` and waits for `work` to return its best result; the flag says so. Any other
/// exception a signal handler raises is returned once the work is done.
fn run_interruptible<T: Send + 'static>(
    py: Python<'_>,
    interrupt: &Interrupt,
    work: impl FnOnce() -> T + Send + 'static,
) -> PyResult<(T, bool)> {
    let caller = thread::current();
    let handle = thread::Builder::new()
        .name("cellc-solve".into())
        .spawn(move || {
            let r = catch_unwind(AssertUnwindSafe(work));
            caller.unpark();
            r
        })
        .map_err(|e| PyRuntimeError::new_err(format!("cannot start a solver thread: {e}")))?;
    let mut interrupted = false;
    let mut other: Option<PyErr> = None;
    while !handle.is_finished() {
        py.detach(|| thread::park_timeout(POLL));
        if handle.is_finished() || interrupted || other.is_some() {
            continue;
        }
        if let Err(e) = py.check_signals() {
            interrupt.request();
            if e.is_instance_of::<pyo3::exceptions::PyKeyboardInterrupt>(py) {
                interrupted = true;
            } else {
                other = Some(e);
            }
        }
    }
    let joined = py.detach(|| handle.join());
    let value = match joined {
        Ok(Ok(v)) => v,
        Ok(Err(p)) | Err(p) => return Err(panic_error(p.as_ref())),
    };
    if let Some(e) = other {
        return Err(e);
    }
    Ok((value, interrupted))
}

// ---------------------------------------------------------------------------------------------
// The cell

/// A loaded robot cell (see `cellc.Cell` for the documented API).
#[pyclass(frozen, module = "cellc._cellc", name = "Cell")]
struct PyCellCore {
    cell: Arc<cellc::Cell>,
    path: PathBuf,
    warnings: Vec<String>,
}

impl PyCellCore {
    /// An operation by `robot.op`, or by a bare name when only one robot has it (as the
    /// command line's `--op`).
    fn find_op(&self, name: &str) -> PyResult<OpId> {
        self.cell.lookup_op(name).map_err(PyKeyError::new_err)
    }

    /// A motion operation by name; another kind is a `ValueError`.
    fn find_motion(&self, name: &str) -> PyResult<OpId> {
        let op = self.find_op(name)?;
        if matches!(self.cell.op(op).kind, OperationKind::Move(_)) {
            Ok(op)
        } else {
            Err(PyValueError::new_err(format!(
                "`{}` is not a motion: only motions have energy functions and trajectories \
                 (motions: {})",
                self.cell.op(op).qualified_name(),
                self.motion_names().join(", ")
            )))
        }
    }

    fn motion_names(&self) -> Vec<String> {
        (self.cell.operations.iter())
            .filter(|o| matches!(o.kind, OperationKind::Move(_)))
            .map(|o| o.qualified_name())
            .collect()
    }
}

#[pymethods]
impl PyCellCore {
    /// The cell's name.
    #[getter]
    fn name(&self) -> String {
        self.cell.name.clone()
    }

    /// The file it was loaded from.
    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }

    /// The robots' names, in declaration order.
    #[getter]
    fn robots(&self) -> Vec<String> {
        self.cell.robots.iter().map(|r| r.name.clone()).collect()
    }

    /// Every operation's qualified name `robot.op`, in declaration order.
    #[getter]
    fn operations(&self) -> Vec<String> {
        (self.cell.operations.iter())
            .map(|o| o.qualified_name())
            .collect()
    }

    /// The motions' qualified names, in declaration order.
    #[getter]
    fn motions(&self) -> Vec<String> {
        self.motion_names()
    }

    /// The warnings of loading, each rendered as the command line prints it.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// The cell's settings: `(energy_method, regeneration, scaling)`.
    #[getter]
    fn settings(&self) -> (String, String, String) {
        let s = &self.cell.settings;
        (
            method_name(s.energy_method).to_string(),
            regeneration_name(s.regeneration).to_string(),
            s.scaling.name().to_string(),
        )
    }

    /// One operation's energy functions as a dict (see `cellc.Cell.energy`).
    #[pyo3(signature = (op, method=None, regeneration=None))]
    fn energy<'py>(
        &self,
        py: Python<'py>,
        op: String,
        method: Option<String>,
        regeneration: Option<String>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let id = self.find_motion(&op)?;
        let method = method_arg(method.as_deref())?;
        let regeneration = regeneration_arg(regeneration.as_deref())?;
        let cell = Arc::clone(&self.cell);
        let curves = guard(|| {
            py.detach(|| cellc::energy_function(&cell, id, method, regeneration))
                .map_err(|e| pipeline_error(py, &cell, &e))
        })?;
        let name = cell.op(id).qualified_name();
        let method = method.unwrap_or(cell.settings.energy_method);
        let regeneration = regeneration.unwrap_or(cell.settings.regeneration);
        let doc =
            cellc::EnergyDoc::new(&[(name.clone(), curves.clone())], &cell.settings.dp, method);
        let json = doc
            .to_json()
            .map_err(|e| PyRuntimeError::new_err(format!("energy JSON: {e}")))?;
        let d = PyDict::new(py);
        d.set_item("op", name)?;
        d.set_item("t0", curves.t0)?;
        d.set_item("durations", array1(py, &curves.durations))?;
        d.set_item("dynamic", array1(py, &curves.dynamic))?;
        d.set_item("linear", array1(py, &curves.linear))?;
        d.set_item("none", array1(py, &curves.none))?;
        d.set_item("hold_power_start", curves.hold_power_start)?;
        d.set_item("hold_power_end", curves.hold_power_end)?;
        d.set_item("method", method_name(method))?;
        d.set_item("regeneration", regeneration_name(regeneration))?;
        d.set_item("json", json)?;
        Ok(d)
    }

    /// One motion's sampled trajectory as a dict (see `cellc.Cell.trajectory`).
    #[pyo3(signature = (op, duration=None, rate=None, scaling=None, method=None))]
    fn trajectory<'py>(
        &self,
        py: Python<'py>,
        op: String,
        duration: Option<&Bound<'py, PyAny>>,
        rate: Option<&Bound<'py, PyAny>>,
        scaling: Option<String>,
        method: Option<String>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let id = self.find_motion(&op)?;
        let duration = duration.map(|d| time_arg("duration", d)).transpose()?;
        let period = rate.map(|r| time_arg("rate", r)).transpose()?;
        if let Some(p) = period.filter(|&p| p < MIN_PERIOD) {
            return Err(PyValueError::new_err(format!(
                "rate: the sampling period must be at least 0.1 ms (10 000 samples per \
                 second), got {p} s"
            )));
        }
        let scaling = match scaling.as_deref().unwrap_or("dynamic") {
            "dynamic" => MotionScaling::Dynamic,
            "linear" => MotionScaling::Linear,
            "exact" => MotionScaling::Exact,
            o => {
                return Err(PyValueError::new_err(format!(
                    "scaling must be \"dynamic\", \"linear\" or \"exact\", got {o:?}"
                )));
            }
        };
        let req = MotionRequest {
            duration,
            scaling,
            method: method_arg(method.as_deref())?,
            period,
            grid: None,
        };
        let cell = Arc::clone(&self.cell);
        let m = guard(|| {
            py.detach(|| cellc::motion(&cell, id, &req))
                .map_err(|e| pipeline_error(py, &cell, &e))
        })?;
        let table = &m.table;
        let s = &table.motion;
        let dof = s.q.first().map_or(0, Vec::len);
        let d = PyDict::new(py);
        d.set_item("op", cell.op(id).qualified_name())?;
        d.set_item("t", array1(py, &s.t))?;
        d.set_item("q", array2(py, &s.q, dof)?)?;
        d.set_item("qd", array2(py, &s.qd, dof)?)?;
        d.set_item("qdd", array2(py, &s.qdd, dof)?)?;
        d.set_item("tau", array2(py, &table.tau, dof)?)?;
        d.set_item("power", array1(py, &table.p_total))?;
        d.set_item("regeneration", regeneration_name(table.regeneration))?;
        d.set_item("energy", m.energy)?;
        d.set_item("energy_full", table.energy.full)?;
        d.set_item("energy_bus", table.energy.bus)?;
        d.set_item("energy_none", table.energy.none)?;
        d.set_item("predicted", m.predicted)?;
        d.set_item("rel_diff", m.rel_diff)?;
        d.set_item("duration", m.duration)?;
        d.set_item("t0", m.t0)?;
        d.set_item("label", m.label.clone())?;
        d.set_item("exact", m.exact)?;
        Ok(d)
    }

    /// Solves the cell; returns `(results_json, interrupted)` (see `cellc.Cell.solve`):
    /// `results_json` is `None` when Ctrl-C came before any schedule was found.
    #[pyo3(signature = (cycle=None, time_limit=None, node_limit=None, scaling=None, gap=None, seed=None))]
    #[allow(clippy::too_many_arguments)]
    fn solve(
        &self,
        py: Python<'_>,
        cycle: Option<&Bound<'_, PyAny>>,
        time_limit: Option<f64>,
        node_limit: Option<i64>,
        scaling: Option<String>,
        gap: Option<f64>,
        seed: Option<u32>,
    ) -> PyResult<(Option<String>, bool)> {
        let cycle = cycle.map(cycle_arg).transpose()?;
        let scaling = scaling_arg(scaling.as_deref())?;
        let time_limit = time_limit_arg(time_limit)?;
        let node_limit = node_limit_arg(node_limit)?;
        if let Some(g) = gap.filter(|g| !(g.is_finite() && *g >= 0.0)) {
            return Err(PyValueError::new_err(format!(
                "gap must be a relative gap >= 0 (0.0001 = 0.01 %), got {g}"
            )));
        }
        let cell = Arc::clone(&self.cell);
        // As the command line's `SolverArgs::options`: the cell's `solver` settings,
        // overridden by the arguments given (no tuning variables are read).
        let mut opts = ScheduleOptions::from_cell(&cell);
        let interrupt = Interrupt::default();
        {
            let o = &mut opts.solver;
            o.time_limit = time_limit.or(o.time_limit);
            o.gap = gap.unwrap_or(o.gap);
            o.seed = seed.unwrap_or(o.seed);
            o.max_nodes = node_limit;
            o.interrupt = Some(interrupt.clone());
            o.check()
                .map_err(|e| PyValueError::new_err(e.to_string()))?;
        }
        let req = SolveRequest {
            scaling,
            cycle,
            options: opts,
        };
        let worker_cell = Arc::clone(&cell);
        let (result, interrupted) = run_interruptible(py, &interrupt, move || {
            cellc::solve_cell(&worker_cell, &req, &|| {})
                .map(|solved| cellc::to_json(&solved.results(&worker_cell)))
        })?;
        match result {
            Ok(text) => Ok((Some(text), interrupted)),
            // Stopped before any schedule was found.
            Err(PipelineError::Schedule(_)) if interrupted => Ok((None, true)),
            Err(e) => Err(pipeline_error(py, &cell, &e)),
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "<cellc.Cell {:?}: {} robots, {} operations>",
            self.cell.name,
            self.cell.robots.len(),
            self.cell.operations.len()
        )
    }
}

/// Loads a `.cell` file (see `cellc.load`).
#[pyfunction]
fn load(py: Python<'_>, path: PathBuf) -> PyResult<PyCellCore> {
    let loaded = guard(|| Ok(py.detach(|| cellc::load_any(&path))))?;
    match loaded {
        Ok(AnyCell::Ordinary(cell, warnings)) => {
            let diags: Vec<Diagnostic> = warnings.iter().map(|w| w.to_diagnostic()).collect();
            let warnings = (diags.iter())
                .map(|d| cellc::render_diagnostics(&cell.sources, std::slice::from_ref(d)))
                .collect();
            Ok(PyCellCore {
                cell: Arc::new(cell),
                path,
                warnings,
            })
        }
        Ok(AnyCell::Cyclic(..)) => Err(PyValueError::new_err(format!(
            "{} is a cyclic cell (a benchmark instance): solve it with cellc.solve_dataset",
            path.display()
        ))),
        Err(f) => Err(load_error(py, &f)),
    }
}

// ---------------------------------------------------------------------------------------------
// Datasets

/// A dataset (`.xml`), or a cyclic `.cell` file as a dataset of one instance (as
/// `cellc solve` reads them).
fn load_dataset(py: Python<'_>, path: &Path) -> PyResult<Dataset> {
    let is_xml =
        (path.extension().and_then(|e| e.to_str())).is_some_and(|e| e.eq_ignore_ascii_case("xml"));
    if !is_xml {
        return match cellc::load_any(path) {
            Ok(AnyCell::Cyclic(cell, sources)) => Ok(Dataset {
                name: None,
                desc: None,
                instances: vec![cell],
                operations: vec![Vec::new()],
                sources,
            }),
            Ok(AnyCell::Ordinary(..)) => Err(PyValueError::new_err(format!(
                "{} is not a dataset (.xml) or a cyclic cell: load it with cellc.load",
                path.display()
            ))),
            Err(f) => Err(load_error(py, &f)),
        };
    }
    let bytes = std::fs::read(path).map_err(|e| {
        pyo3::exceptions::PyOSError::new_err(format!("cannot read {}: {e}", path.display()))
    })?;
    let text = String::from_utf8(bytes)
        .map_err(|_| PyValueError::new_err(format!("{} is not valid UTF-8", path.display())))?;
    cellc::parse_dataset(&path.display().to_string(), text).map_err(|e| {
        let text = cellc::render_diagnostics(&e.sources, &e.diagnostics);
        cell_error(py, &e.sources, &e.diagnostics, text)
    })
}

/// Solves one instance of a dataset; returns `(row_json, seconds, first_schedule,
/// instances, interrupted)` (see `cellc.solve_dataset`).
#[pyfunction]
#[pyo3(signature = (path, instance=0, time_limit=None, node_limit=None))]
#[allow(clippy::type_complexity)]
fn solve_dataset(
    py: Python<'_>,
    path: PathBuf,
    instance: i64,
    time_limit: Option<f64>,
    node_limit: Option<i64>,
) -> PyResult<(String, f64, Option<f64>, usize, bool)> {
    let started = Instant::now();
    let time_limit = time_limit_arg(time_limit)?;
    let node_limit = node_limit_arg(node_limit)?;
    let data = guard(|| load_dataset(py, &path))?;
    let count = data.instances.len();
    let k = usize::try_from(instance)
        .ok()
        .filter(|&k| k < count)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "instance {instance}: the dataset has {count} instance(s), numbered from 0"
            ))
        })?;
    // As `cellc solve FILE.xml --instance N`: a 60-s limit unless given, one thread, seed 0,
    // the time counted from before the file was read.
    let interrupt = Interrupt::default();
    let solver = SolveOptions {
        time_limit: Some(time_limit.unwrap_or(DATASET_TIME_LIMIT)),
        threads: Some(1),
        seed: 0,
        max_nodes: node_limit,
        interrupt: Some(interrupt.clone()),
        ..SolveOptions::default()
    };
    solver
        .check()
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let opts = CyclicOptions {
        solver,
        started: Some(started),
        ..CyclicOptions::default()
    };
    let data = Arc::new(data);
    let worker = Arc::clone(&data);
    let (result, interrupted) = run_interruptible(py, &interrupt, move || {
        cellc::solve_instance(&worker, k, &opts, false, None)
            .map(|(row, first)| (cellc::to_json(&row), row.seconds, first))
    })?;
    match result {
        Ok((json, seconds, first)) => Ok((json, seconds, first, count, interrupted)),
        Err(e) => Err(PyRuntimeError::new_err(format!(
            "instance {k} of {}: {e}",
            path.display()
        ))),
    }
}

/// The JSON documents' rounding of one float: 12 significant digits, `-0` as `0`, `None`
/// when not finite (what `results.json` and the other documents write).
#[pyfunction]
fn json_round(x: f64) -> Option<f64> {
    cellc::Num(x).rounded()
}

/// The compiled core of the Python package `cellc`.
#[pymodule]
fn _cellc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyCellCore>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(solve_dataset, m)?)?;
    m.add_function(wrap_pyfunction!(json_round, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
