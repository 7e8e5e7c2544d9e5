//! `polybound._native`: the Python package's bridge to the command drivers (docs/python.md).
//!
//! Each function takes a grasp (or certificate) as text under a name, runs the same driver
//! as the command line (`polybound::cmd`) in-process inside `polybound::io::capture`, and
//! returns its exit code and the bytes it wrote: the report is the command's report, byte
//! for byte. The drivers run on a worker thread with the interpreter released; the calling
//! thread polls for signals, so Ctrl-C raises `KeyboardInterrupt` at once (the worker, which
//! exact arithmetic cannot stop midway, finishes in the background and its result is
//! dropped).

use polybound::cmd::batch::check_items;
use polybound::cmd::bound::{AlgorithmArg, BoundArgs};
use polybound::cmd::check::{CheckArgs, RouteArg};
use polybound::cmd::plot::PlotArgs;
use polybound::cmd::preload::{ObjectiveArg, PreloadArgs};
use polybound::cmd::response::ResponseArgs;
use polybound::cmd::verify::{CertificateArgs, VerifyArgs};
use polybound::cmd::{BatchItem, Common, EngineArg};
use polybound::io::Captured;
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError};
use std::time::Duration;

create_exception!(
    _native,
    PolyboundError,
    PyException,
    "Base class of every polybound error."
);
create_exception!(
    _native,
    InputError,
    PolyboundError,
    "The input is invalid: the message names the input and the field, as the command line's does (exit code 2 there)."
);
create_exception!(
    _native,
    LimitError,
    PolyboundError,
    "A resource guard refused the computation (the report would not fit in memory, a file is over its size limit); the message says what to do instead."
);
create_exception!(
    _native,
    InternalError,
    PolyboundError,
    "A failure of polybound itself (please report it with the input)."
);

/// Path under which the certificate of `check(certificate=True)` is collected.
const CERTIFICATE: &str = "<certificate>";
/// Path under which `plot` collects its picture.
const PICTURE: &str = "<picture>.svg";

fn value<T: clap::ValueEnum>(what: &str, text: &str) -> PyResult<T> {
    T::from_str(text, true).map_err(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value().map(|p| p.get_name().to_string()))
            .collect();
        InputError::new_err(format!(
            "{what}: unknown value `{text}` (expected one of: {})",
            names.join(", ")
        ))
    })
}

/// Waits for the worker's result with the interpreter released, raising `KeyboardInterrupt`
/// (or whatever a signal handler raises) as soon as a signal arrives.
fn wait<T: Send + 'static>(
    py: Python<'_>,
    mut rx: Receiver<std::thread::Result<T>>,
) -> PyResult<T> {
    loop {
        let (r, back) = py.detach(move || (rx.recv_timeout(Duration::from_millis(50)), rx));
        rx = back;
        match r {
            Ok(Ok(v)) => return Ok(v),
            Ok(Err(_)) => {
                return Err(InternalError::new_err(
                    "polybound panicked; please report this input",
                ))
            }
            Err(RecvTimeoutError::Timeout) => py.check_signals()?,
            Err(RecvTimeoutError::Disconnected) => {
                return Err(InternalError::new_err(
                    "the worker thread ended without a result",
                ))
            }
        }
    }
}

/// Runs `f` on a worker thread with `inputs` readable and every output captured; returns
/// the exit code and the capture, or raises the error the command would have printed.
fn run_captured<F>(
    py: Python<'_>,
    inputs: BTreeMap<PathBuf, String>,
    f: F,
) -> PyResult<(u8, Captured)>
where
    F: FnOnce() -> Result<u8, String> + Send + 'static,
{
    let (tx, rx) = channel();
    std::thread::Builder::new()
        .name("polybound".into())
        .spawn(move || {
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                polybound::io::capture(inputs, f)
            }));
            let _ = tx.send(r);
        })
        .map_err(|e| InternalError::new_err(format!("cannot start a worker thread: {e}")))?;
    let (r, captured) = wait(py, rx)?;
    match r {
        Ok(code) => Ok((code, captured)),
        Err(message) => Err(if captured.refused_by_limit {
            LimitError::new_err(message)
        } else if message.contains(": internal:") {
            InternalError::new_err(message)
        } else {
            InputError::new_err(message)
        }),
    }
}

fn one_input(name: &str, text: String) -> BTreeMap<PathBuf, String> {
    BTreeMap::from([(PathBuf::from(name), text)])
}

fn stdout(c: &Captured) -> PyResult<String> {
    String::from_utf8(c.stdout.clone())
        .map_err(|_| InternalError::new_err("the report is not UTF-8 text"))
}

fn common(name: &str, json: bool, engine: &str) -> PyResult<Common> {
    Ok(Common {
        file: PathBuf::from(name),
        json,
        engine: value::<EngineArg>("engine", engine)?,
    })
}

/// Reads and validates a grasp; returns its dimension (2 or 3).
#[pyfunction]
fn parse(text: &str, name: &str) -> PyResult<u8> {
    match polybound_model::spatial::parse_any(text) {
        Ok(polybound_model::spatial::AnyGrasp::Planar(_)) => Ok(2),
        Ok(polybound_model::spatial::AnyGrasp::Spatial(_)) => Ok(3),
        Err(e) => Err(InputError::new_err(format!("{name}: {e}"))),
    }
}

/// `polybound bound`: (exit code, report).
#[pyfunction]
#[pyo3(signature = (text, name, json, engine, algorithm, wrench_vertex, whole_set, summary))]
#[allow(clippy::too_many_arguments)]
fn bound(
    py: Python<'_>,
    text: String,
    name: &str,
    json: bool,
    engine: &str,
    algorithm: &str,
    wrench_vertex: Option<usize>,
    whole_set: bool,
    summary: bool,
) -> PyResult<(u8, String)> {
    let args = BoundArgs {
        common: common(name, json, engine)?,
        algorithm: value::<AlgorithmArg>("algorithm", algorithm)?,
        wrench_vertex,
        whole_set,
        summary,
    };
    let (code, c) = run_captured(py, one_input(name, text), move || {
        polybound::cmd::bound::run(args)
    })?;
    Ok((code, stdout(&c)?))
}

/// `polybound check`: (exit code, report, certificate or None).
#[pyfunction]
#[pyo3(signature = (text, name, json, engine, summary, route, certificate))]
#[allow(clippy::too_many_arguments)]
fn check(
    py: Python<'_>,
    text: String,
    name: &str,
    json: bool,
    engine: &str,
    summary: bool,
    route: &str,
    certificate: bool,
) -> PyResult<(u8, String, Option<String>)> {
    let args = CheckArgs {
        common: common(name, json, engine)?,
        certificate: certificate.then(|| PathBuf::from(CERTIFICATE)),
        summary,
        batch: false,
        route: value::<RouteArg>("route", route)?,
    };
    let (code, c) = run_captured(py, one_input(name, text), move || {
        polybound::cmd::check::run(args)
    })?;
    let cert = c
        .files
        .get(&PathBuf::from(CERTIFICATE))
        .map(|b| String::from_utf8_lossy(b).into_owned());
    Ok((code, stdout(&c)?, cert))
}

/// `polybound preload`: (exit code, report).
#[pyfunction]
#[pyo3(signature = (text, name, json, engine, objective, route))]
fn preload(
    py: Python<'_>,
    text: String,
    name: &str,
    json: bool,
    engine: &str,
    objective: &str,
    route: &str,
) -> PyResult<(u8, String)> {
    let args = PreloadArgs {
        common: common(name, json, engine)?,
        objective: value::<ObjectiveArg>("objective", objective)?,
        route: value::<RouteArg>("route", route)?,
    };
    let (code, c) = run_captured(py, one_input(name, text), move || {
        polybound::cmd::preload::run(args)
    })?;
    Ok((code, stdout(&c)?))
}

/// `polybound response`: (exit code, report).
#[pyfunction]
#[pyo3(signature = (text, name, json, sigma, wrench_vertex))]
fn response(
    py: Python<'_>,
    text: String,
    name: &str,
    json: bool,
    sigma: Option<String>,
    wrench_vertex: Option<usize>,
) -> PyResult<(u8, String)> {
    let args = ResponseArgs {
        file: PathBuf::from(name),
        sigma,
        wrench_vertex,
        json,
    };
    let (code, c) = run_captured(py, one_input(name, text), move || {
        polybound::cmd::response::run(args)
    })?;
    Ok((code, stdout(&c)?))
}

/// `polybound verify`: (exit code, report).
#[pyfunction]
fn verify(py: Python<'_>, text: String, name: &str, json: bool) -> PyResult<(u8, String)> {
    let args = VerifyArgs {
        common: CertificateArgs {
            file: PathBuf::from(name),
            json,
            engine: EngineArg::Exact,
        },
    };
    let (code, c) = run_captured(py, one_input(name, text), move || {
        polybound::cmd::verify::run(args)
    })?;
    Ok((code, stdout(&c)?))
}

/// `polybound plot -o OUT.svg`: the SVG text.
#[pyfunction]
#[pyo3(signature = (text, name, views, basis, wrench_vertex))]
fn plot(
    py: Python<'_>,
    text: String,
    name: &str,
    views: Vec<String>,
    basis: String,
    wrench_vertex: Option<usize>,
) -> PyResult<String> {
    let args = PlotArgs {
        common: common(name, false, "exact")?,
        output: Some(PathBuf::from(PICTURE)),
        view: views,
        basis,
        format: Some("svg".into()),
        dpi: polybound_plot::DEFAULT_DPI,
        wrench_vertex,
    };
    let (_, c) = run_captured(py, one_input(name, text), move || {
        polybound::cmd::plot::run(args)
    })?;
    let svg = c
        .files
        .get(&PathBuf::from(PICTURE))
        .ok_or_else(|| InternalError::new_err("plot wrote no picture"))?;
    Ok(String::from_utf8_lossy(svg).into_owned())
}

/// `polybound check --batch`: per item, in input order, (exit code, JSON line). An item is
/// (name, text) for a grasp in memory, or (path, None) for a file, read as `check --batch`
/// reads the files of a directory.
#[pyfunction]
fn sweep(
    py: Python<'_>,
    items: Vec<(String, Option<String>)>,
    engine: &str,
    route: &str,
) -> PyResult<Vec<(u8, String)>> {
    let request = polybound_core::route::Request {
        engine: value::<EngineArg>("engine", engine)?.engine(),
        generic: value::<RouteArg>("route", route)? == RouteArg::Generic,
        certificate: false,
    };
    request
        .validate()
        .map_err(|e| InputError::new_err(e.to_string()))?;
    let items: Vec<BatchItem> = items
        .into_iter()
        .map(|(name, text)| match text {
            Some(text) => BatchItem::Line { name, text },
            None => BatchItem::File(PathBuf::from(name)),
        })
        .collect();
    let (tx, rx) = channel();
    std::thread::spawn(move || {
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            check_items(&items, request, || {})
        }));
        let _ = tx.send(r);
    });
    let lines = wait(py, rx)?;
    Ok(lines
        .into_iter()
        .map(|(code, line)| (code, serde_json::to_string(&line).expect("lines serialize")))
        .collect())
}

/// The version of the Rust library the module was built from.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("PolyboundError", py.get_type::<PolyboundError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("LimitError", py.get_type::<LimitError>())?;
    m.add("InternalError", py.get_type::<InternalError>())?;
    m.add_function(wrap_pyfunction!(parse, m)?)?;
    m.add_function(wrap_pyfunction!(bound, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(preload, m)?)?;
    m.add_function(wrap_pyfunction!(response, m)?)?;
    m.add_function(wrap_pyfunction!(verify, m)?)?;
    m.add_function(wrap_pyfunction!(plot, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    Ok(())
}
