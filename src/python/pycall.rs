//! The native methods whose work is in Python (plots, HTML tables, the
//! explorer, other programs' file formats, the result classes written in
//! Python) call it here: `rotormodes.<module>.<name>(...)`, imported at the
//! call (the package's modules import the native one, not the reverse).

use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Keyword arguments from optional local names (`Option<&Bound<PyAny>>`):
/// `kwargs!(py, a, b)` is `{"a": a, "b": b}` with only those given (not
/// None), so that the Python function's defaults apply to the others.
macro_rules! kwargs {
    ($py:expr $(, $k:ident)* $(,)?) => {{
        let d = pyo3::types::PyDict::new($py);
        $(if let Some(v) = $k {
            d.set_item(stringify!($k), v)?;
        })*
        d
    }};
}
pub(crate) use kwargs;

/// `rotormodes.<module>.<name>(*args, **kwargs)`.
pub(crate) fn call<'py, A>(
    py: Python<'py>,
    module: &str,
    name: &str,
    args: A,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>>
where
    A: pyo3::call::PyCallArgs<'py>,
{
    py.import(format!("rotormodes.{module}"))?.getattr(name)?.call(args, kwargs)
}

/// Each of `messages` as a `UserWarning` attributed to the caller's line
/// (the first frame outside the package), as `warn_implausible` does.
pub(crate) fn warn(py: Python<'_>, messages: &[String]) -> PyResult<()> {
    if messages.is_empty() {
        return Ok(());
    }
    let warn = py.import("warnings")?.getattr("warn")?;
    for m in messages {
        let level = py.import("rotormodes._keywords")?.getattr("stacklevel")?.call0()?.extract::<i64>()?;
        let kw = PyDict::new(py);
        kw.set_item("stacklevel", level)?;
        warn.call((m,), Some(&kw))?;
    }
    Ok(())
}

/// The fields of a `__repr__`: `Name(a=…, b=…)` with each attribute's repr.
pub(crate) fn repr_of(obj: &Bound<'_, PyAny>, name: &str, fields: &[&str]) -> PyResult<String> {
    let mut parts = Vec::with_capacity(fields.len());
    for f in fields {
        parts.push(format!("{f}={}", obj.getattr(*f)?.repr()?));
    }
    Ok(format!("{name}({})", parts.join(", ")))
}
