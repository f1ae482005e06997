"""Result datasets on disk: names, units, provenance, complex values, atomic netCDF writes.

One table (:data:`VARIABLES`) gives the CF-style ``long_name`` and ``units`` of every variable a
reader or a file sees; :func:`annotate` applies it. Complex variables are split into a trailing
``complex`` dimension with labels ``re``/``im`` (as Capytaine does), so that plain
``xarray.open_dataset`` reads every file; :func:`read` puts them back together. :func:`write`
writes to a temporary file beside the target and renames it, so no half-written file is ever left.
"""
from __future__ import annotations

import datetime as _dt
import json
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr

from . import __version__

__all__ = ["VARIABLES", "annotate", "provenance", "write", "read", "git_commit"]

#: long_name and units of every variable and coordinate that swathlib writes.
VARIABLES: dict[str, tuple[str, str]] = {
    "omega": ("encounter frequency", "rad/s"),
    "omega_e": ("encounter frequency", "rad/s"),
    "time": ("time over one period", "s"),
    "dof": ("degree of freedom", ""),
    "simulation": ("simulation program", ""),
    "iteration": ("iteration", "1"),
    "realization": ("random-phase realisation", "1"),
    "amplitude": ("motion amplitude (m for heave, rad for pitch)", "m or rad"),
    "phase": ("motion phase relative to the wave component at that frequency", "rad"),
    "motion": ("motion over one period (heave m up, pitch rad bow-down)", "m or rad"),
    "response": ("complex motion amplitude, x(t) = Re sum X exp(i omega t)", "m or rad"),
    "wave_amplitude": ("sine-wave amplitude at the input bins", "m"),
    "wave_phase": ("random phase of the wave component", "rad"),
    "excitation": ("complex wave exciting force or moment", "N or N m"),
    "nfd_residual": ("NFD residual history", "1"),
    "fin_order": ("fin order delta_ORD", "rad"),
    "fin_angle": ("fin angle delta, trailing edge up positive", "rad"),
    "transfer_function": ("receptance H, X = H F (numpy sign convention)", "m/N, rad/(N m) etc."),
    # scenario results (swathlib.scenarios)
    "amplitude_eqlin_stochastic": ("amplitude by stochastic equivalent linearization (sqrt(8/pi) sigma)", "m or rad"),
    "nfd_method": ("NFD method", ""),
    "nfd_method_iterations": ("iterations of each NFD method (at failure if it did not converge)", "1"),
    "nfd_method_converged": ("whether each NFD method converged (1) or raised ConvergenceError (0)", "1"),
    "nfd_method_residual": ("last residual of each NFD method", "1"),
    "fin_order_time_domain": ("fin order in the time-domain simulation", "rad"),
    "fin_angle_time_domain": ("fin angle in the time-domain simulation", "rad"),
    "hull_top_clearance": ("wave elevation minus height of the lower-hull top (NFD motion; < 0 = out of the water)", "m"),
    "station": ("station along the lower hull", ""),
    # ensembles (swathlib.study)
    "discrepancy": ("|A_EL - A_NFD| / A_NFD of heave at the realisation's heave resonance", "1"),
    "heave_resonance_omega": ("wave-input bin of largest NFD heave amplitude", "rad/s"),
    "significant_amplitude": ("significant single amplitude 2 sqrt(m0)", "m or rad"),
    "nfd_batch_seconds": ("wall time of the batched NFD solves of the realisations", "s"),
    "report_discrepancy": ("the report's single-seed discrepancy", "1"),
    "seed1_discrepancy": ("this reconstruction's discrepancy with the scenarios' seed 1", "1"),
}


def annotate(ds: xr.Dataset) -> xr.Dataset:
    """Return ``ds`` with ``long_name`` and ``units`` set from :data:`VARIABLES` where missing."""
    ds = ds.copy()
    for name in list(ds.variables):
        if name in VARIABLES:
            long_name, units = VARIABLES[name]
            ds[name].attrs.setdefault("long_name", long_name)
            ds[name].attrs.setdefault("units", units)
    return ds


def git_commit(default: str = "unknown") -> str:
    """The git commit of the swathlib source tree (with ``+dirty`` if it has uncommitted changes)."""
    root = Path(__file__).resolve().parent.parent
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True,
                             timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root,
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return sha + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return default


def provenance(**inputs) -> dict:
    """Attributes stamped on every result: version, commit, creation time, and the inputs (as JSON)."""
    return {
        "swathlib_version": __version__,
        "git_commit": git_commit(),
        "created_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "inputs": json.dumps(inputs, sort_keys=True, default=_jsonable),
    }


def _jsonable(obj):
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    return str(obj)


def _split_complex(ds: xr.Dataset) -> xr.Dataset:
    out = ds.copy()
    for name, var in ds.data_vars.items():
        if np.iscomplexobj(var.values):
            parts = xr.concat([var.real, var.imag], dim="complex")
            out[name] = parts.transpose(*var.dims, "complex").assign_attrs(var.attrs)
    if "complex" in out.dims:
        out = out.assign_coords(complex=["re", "im"])
    return out


def _merge_complex(ds: xr.Dataset) -> xr.Dataset:
    if "complex" not in ds.dims:
        return ds
    out = ds.copy()
    for name, var in ds.data_vars.items():
        if "complex" in var.dims:
            out[name] = (var.sel(complex="re") + 1j * var.sel(complex="im")).assign_attrs(var.attrs)
    return out.drop_vars("complex")


def write(ds: xr.Dataset, path) -> Path:
    """Write ``ds`` to netCDF at ``path`` atomically (a temporary file, then a rename).

    Complex variables are stored split into the ``complex`` dimension; attributes that netCDF
    cannot hold (booleans, None) are converted to strings or integers.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ds = _split_complex(annotate(ds))
    ds.attrs = {k: _attr(v) for k, v in ds.attrs.items()}
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        ds.to_netcdf(tmp, engine="h5netcdf")
        os.chmod(tmp, 0o644)          # mkstemp makes the file private; results are for everyone to read
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _attr(v):
    if isinstance(v, (bool, np.bool_)):
        return int(v)
    if v is None:
        return ""
    if isinstance(v, (dict, list, tuple)):
        return json.dumps(v, default=_jsonable)
    return v


def read(path) -> xr.Dataset:
    """Open a swathlib netCDF file, with complex variables put back together, loaded into memory."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such file")
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return _merge_complex(ds.load())
