//! Arguments of the section offsets and of point masses with geometry
//! (docs/theory.md §2, "Section offsets and point masses") and of the
//! basis: conversion only, the checks are the core's.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use super::convert::{array, num, triple, type_err};
use super::InputError;
use crate::blade::{Basis, PointMass, SectionExtras};

/// A column given as a number (every station) or an array (one per station).
pub(crate) fn column(field: &str, obj: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<f64>> {
    match obj {
        None => Ok(vec![]),
        Some(o) if o.is_none() => Ok(vec![]),
        Some(o) => match num(field, o) {
            Ok(x) => Ok(vec![x]),
            Err(_) => array(field, o),
        },
    }
}

/// The section columns beyond the eight of `Sections`.
pub(crate) fn extras(
    cg_offset: Option<&Bound<'_, PyAny>>,
    tension_offset: Option<&Bound<'_, PyAny>>,
    shear_offset: Option<&Bound<'_, PyAny>>,
    ea: Option<&Bound<'_, PyAny>>,
    inertia_twist_deg: Option<&Bound<'_, PyAny>>,
) -> PyResult<SectionExtras> {
    Ok(SectionExtras {
        cg_offset: column("cg_offset", cg_offset)?,
        tension_offset: column("tension_offset", tension_offset)?,
        shear_offset: column("shear_offset", shear_offset)?,
        ea: column("ea", ea)?,
        inertia_twist_deg: column("inertia_twist_deg", inertia_twist_deg)?,
    })
}

const MASS_KEYS: [&str; 6] = ["s", "mass", "chordwise", "normal", "axial", "inertia"];

/// `point_masses=`: `(s, kg)` pairs, or dicts with `s`, `mass` and
/// optionally `chordwise`, `normal`, `axial` (m) and `inertia`
/// `(j_xx, j_yy, j_zz)` (kg·m²).
pub(crate) fn masses(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<PointMass>> {
    let Some(obj) = obj else { return Ok(vec![]) };
    if obj.is_none() {
        return Ok(vec![]);
    }
    let expected = "a list of (s, kg) pairs or dicts with `s` and `mass`";
    let mut out = vec![];
    for (i, item) in obj.try_iter().map_err(|_| type_err("point_masses", expected, obj))?.enumerate() {
        let item = item?;
        let f = |k: &str| format!("point_masses[{i}].{k}");
        if let Ok(d) = item.cast::<PyDict>() {
            for k in d.keys() {
                let k: String =
                    k.extract().map_err(|_| type_err(&format!("point_masses[{i}]"), "string keys", &item))?;
                if !MASS_KEYS.contains(&k.as_str()) {
                    return Err(InputError::new_err(format!(
                        "`point_masses[{i}]`: unknown key `{k}` (expected {})",
                        MASS_KEYS.join(", ")
                    )));
                }
            }
            let need = |k: &str| -> PyResult<f64> {
                let v = d.get_item(k)?.ok_or_else(|| InputError::new_err(format!("`{}`: missing", f(k))))?;
                num(&f(k), &v)
            };
            let opt = |k: &str| -> PyResult<f64> {
                match d.get_item(k)? {
                    Some(v) if !v.is_none() => num(&f(k), &v),
                    _ => Ok(0.0),
                }
            };
            let inertia = match d.get_item("inertia")? {
                Some(v) if !v.is_none() => triple(&f("inertia"), &v)?,
                _ => [0.0; 3],
            };
            out.push(PointMass {
                s: need("s")?,
                mass: need("mass")?,
                chordwise: opt("chordwise")?,
                normal: opt("normal")?,
                axial: opt("axial")?,
                inertia,
            });
            continue;
        }
        let pair: Vec<Bound<'_, PyAny>> = item
            .try_iter()
            .map_err(|_| type_err(&format!("point_masses[{i}]"), "an (s, kg) pair or a dict", &item))?
            .collect::<PyResult<_>>()?;
        if pair.len() != 2 {
            return Err(InputError::new_err(format!("`point_masses[{i}]`: expected an (s, kg) pair or a dict")));
        }
        out.push(PointMass::at(num(&f("s"), &pair[0])?, num(&f("mass"), &pair[1])?));
    }
    Ok(out)
}

/// The point masses as dicts (`s`, `mass`, `chordwise`, `normal`, `axial`, `inertia`).
pub(crate) fn masses_out<'py>(py: Python<'py>, masses: &[PointMass]) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for p in masses {
        let d = PyDict::new(py);
        d.set_item("s", p.s)?;
        d.set_item("mass", p.mass)?;
        d.set_item("chordwise", p.chordwise)?;
        d.set_item("normal", p.normal)?;
        d.set_item("axial", p.axial)?;
        d.set_item("inertia", (p.inertia[0], p.inertia[1], p.inertia[2]))?;
        list.append(d)?;
    }
    Ok(list)
}

/// `basis=` (a name, default the crate's default basis) and `reference_rpm=`.
pub(crate) fn basis_arg(basis: Option<&Bound<'_, PyAny>>, reference_rpm: Option<&Bound<'_, PyAny>>) -> PyResult<Basis> {
    basis_arg_at(basis, reference_rpm, None, None)
}

/// As [`basis_arg`] with `reference_collective_deg=`, `reference_coning_deg=`.
pub(crate) fn basis_arg_at(
    basis: Option<&Bound<'_, PyAny>>,
    reference_rpm: Option<&Bound<'_, PyAny>>,
    reference_collective_deg: Option<&Bound<'_, PyAny>>,
    reference_coning_deg: Option<&Bound<'_, PyAny>>,
) -> PyResult<Basis> {
    let opt = |field: &str, v: Option<&Bound<'_, PyAny>>| -> PyResult<Option<f64>> {
        match v {
            Some(r) if !r.is_none() => Ok(Some(num(field, r)?)),
            _ => Ok(None),
        }
    };
    let rpm = opt("reference_rpm", reference_rpm)?;
    let coll = opt("reference_collective_deg", reference_collective_deg)?;
    let cone = opt("reference_coning_deg", reference_coning_deg)?;
    let name = match basis {
        Some(b) if !b.is_none() => b.extract::<String>().map_err(|_| type_err("basis", "a string", b))?,
        _ if rpm.is_some() || coll.is_some() || cone.is_some() => "enriched".to_string(),
        _ => Basis::default().name().to_string(),
    };
    Ok(Basis::parse_at(&name, rpm, coll, cone)?)
}

/// One value each (a uniform blade's offsets and axial stiffness).
pub(crate) fn scalar_extras(
    cg_offset: Option<&Bound<'_, PyAny>>,
    tension_offset: Option<&Bound<'_, PyAny>>,
    shear_offset: Option<&Bound<'_, PyAny>>,
    ea: Option<&Bound<'_, PyAny>>,
) -> PyResult<SectionExtras> {
    let one = |f: &str, o: Option<&Bound<'_, PyAny>>| -> PyResult<Vec<f64>> {
        match o {
            Some(v) if !v.is_none() => Ok(vec![num(f, v)?]),
            _ => Ok(vec![]),
        }
    };
    Ok(SectionExtras {
        cg_offset: one("cg_offset", cg_offset)?,
        tension_offset: one("tension_offset", tension_offset)?,
        shear_offset: one("shear_offset", shear_offset)?,
        ea: one("ea", ea)?,
        inertia_twist_deg: vec![],
    })
}
