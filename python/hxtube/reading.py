"""Reading hxtube's HDF5 files into pandas and xarray (pure Python over h5py).

A sweep results file holds 1-D compound tables (``/points`` and the analyses' tables) whose
``units`` and ``descriptions`` attributes list one string per field; a run file holds one
dataset per history column with ``units`` and ``description``, the time ``t`` their dimension
scale. results_schema/sweep_results.json describes the sweep layout.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from os import PathLike

import h5py
import numpy as np
import pandas as pd

Path = str | PathLike


def _text(value) -> str:
    return value.decode("utf-8") if isinstance(value, bytes) else str(value)


def _attribute(obj, name: str, default=None):
    return _text(obj.attrs[name]) if name in obj.attrs else default


def _per_field(ds: h5py.Dataset, name: str) -> dict[str, str]:
    """A table's per-field attribute as {field: text}; layout 2 stored a JSON object."""
    names = list(ds.dtype.names)
    if name not in ds.attrs:
        return {n: "" for n in names}
    value = ds.attrs[name]
    if isinstance(value, (str, bytes)):
        parsed = json.loads(_text(value))
        return {n: parsed.get(n, "") for n in names}
    return dict(zip(names, (_text(v) for v in value)))


def _decoded(column: np.ndarray) -> np.ndarray:
    """Fixed-length byte strings (as h5py reads them) as str; anything else as it is."""
    return np.char.decode(column, "utf-8").astype(object) if column.dtype.kind == "S" else column


def _frame(ds: h5py.Dataset) -> pd.DataFrame:
    """One compound table as a DataFrame: strings decoded to str, units and descriptions in attrs."""
    data = ds[()]
    columns = {name: _decoded(data[name]) for name in ds.dtype.names}
    df = pd.DataFrame(columns)
    df.attrs["units"] = _per_field(ds, "units")
    df.attrs["descriptions"] = _per_field(ds, "descriptions")
    df.attrs["description"] = _attribute(ds, "description", "")
    return df


def _reordered(df: pd.DataFrame, first: list[str]) -> pd.DataFrame:
    order = first + [c for c in df.columns if c not in first]
    out = df[order]
    out.attrs = {k: ({c: v[c] for c in order} if isinstance(v, dict) else v) for k, v in df.attrs.items()}
    return out


def parameter_columns(path: Path) -> list[str]:
    """The swept parameters' column names, in the sweep's order (axes, then tube keys)."""
    with h5py.File(path, "r") as f:
        return [p["column"] for p in json.loads(_attribute(f, "parameter_columns", "[]"))]


def read_table(path: Path, name: str, parameters: bool = False) -> pd.DataFrame:
    """Any table of a sweep results file (``points``, ``impacts``, ``frequency_response`` ...).
    ``parameters``: an extra table gains its points' swept parameters (and tube_index) after
    point_id, joined from ``/points``, as ``hxtube query`` offers them."""
    with h5py.File(path, "r") as f:
        if name not in f or not isinstance(f[name], h5py.Dataset) or f[name].dtype.names is None:
            raise KeyError(f"{path} has no table /{name}")
        df = _frame(f[name])
    if not parameters or name == "points":
        return df
    points = read_points(path)
    keys = [c for c in ["tube_index", *parameter_columns(path)] if c not in df.columns]
    joined = df.merge(points[["point_id", *keys]], on="point_id", how="left")
    joined = joined[["point_id", *keys, *[c for c in df.columns if c != "point_id"]]]
    joined.attrs = {k: ({**v, **{c: points.attrs[k][c] for c in keys}} if isinstance(v, dict) else v)
                    for k, v in df.attrs.items()}
    return joined


def read_points(path: Path) -> pd.DataFrame:
    """The ``/points`` table, one row per sweep point: swept parameters first, then the ids,
    the analyses' columns, status and failure; ``df.attrs["units"]`` and
    ``df.attrs["descriptions"]`` map every column to its unit and meaning."""
    return _reordered(read_table(path, "points"), parameter_columns(path))


def attributes(path: Path) -> dict:
    """The root attributes of any hxtube file, JSON-valued ones parsed."""
    out = {}
    with h5py.File(path, "r") as f:
        for key, value in f.attrs.items():
            value = _text(value) if isinstance(value, (bytes, str)) else value.item()
            if key in ("provenance", "config_json", "summary_json", "parameter_columns", "analyses", "tube_names"):
                value = json.loads(value)
            out[key] = value
    return out


def _columns(group: h5py.Group) -> pd.DataFrame:
    """A group of 1-D datasets (a history, the impacts, the modes) as one DataFrame."""
    names = [n for n in group if isinstance(group[n], h5py.Dataset)]
    if "t" in names:
        names.remove("t")
        names.insert(0, "t")
    df = pd.DataFrame({n: _decoded(group[n][()]) for n in names})
    df.attrs["units"] = {n: _attribute(group[n], "units", "") for n in names}
    df.attrs["descriptions"] = {n: _attribute(group[n], "description", "") for n in names}
    return df


@dataclass
class Run:
    """What ``hxtube run`` wrote: the summary and resolved config, and per support its
    history (when recorded), impacts, the impact peak forces' distribution (``impact_forces``)
    and, with ``output.spectrum``, the displacement PSD (``spectrum``, its averages and
    resolution in ``attrs``); ``history``/``impacts`` are the first support's."""

    summary: dict
    config: dict
    provenance: dict
    supports: list[dict] = field(default_factory=list)
    nodes: dict[int, pd.DataFrame] = field(default_factory=dict)
    modes: pd.DataFrame | None = None

    @property
    def history(self) -> pd.DataFrame | None:
        return self.supports[0].get("history") if self.supports else None

    @property
    def impacts(self) -> pd.DataFrame | None:
        return self.supports[0].get("impacts") if self.supports else None


def _support(group: h5py.Group) -> dict:
    s = {"impacts": _columns(group["impacts"])}
    for name in ("history", "impact_forces", "spectrum"):  # the last when output.spectrum asked for it
        if name in group:
            s[name] = _columns(group[name])
    if "spectrum" in group:
        s["spectrum"].attrs.update({k: group["spectrum"].attrs[k].item() for k in ("averages", "resolution_Hz")})
    if "node" in group.attrs:
        s["node"] = int(group.attrs["node"])
    return s


def read_run(path: Path) -> Run:
    """A run file: summary, resolved config, provenance, histories, impacts, modes."""
    a = attributes(path)
    run = Run(summary=a["summary_json"], config=a["config_json"], provenance=a["provenance"])
    with h5py.File(path, "r") as f:
        if "supports" in f:
            run.supports = [_support(f["supports"][k]) for k in sorted(f["supports"], key=int)]
        else:
            run.supports = [_support(f)]
        if "nodes" in f:
            run.nodes = {int(k): _columns(f["nodes"][k]) for k in f["nodes"]}
        if "modes" in f:
            run.modes = _columns(f["modes"])
    return run


def _axis_lengths(config: dict) -> list[tuple[str, int]]:
    """(column, length) of each axis, as the sweep names them (sweep_config.cpp)."""
    out = []
    for axis in config.get("axes", []):
        name = axis.get("name") or axis["path"].rsplit("/", 1)[-1]
        length = len(axis["values"]) if "values" in axis else int(axis.get("num", config.get("samples", 0)))
        out.append((name, length))
    return out


def to_xarray(path: Path):
    """The ``/points`` table as an xarray Dataset on the sweep's grid: one dimension per axis
    (and ``tube`` for a bundle of tubes), the axis values its coordinate; a ``zip`` sweep or a
    sampling design has one dimension ``point``. Points not (yet) in the file are NaN (an
    integer column then holds floats; with every point in the file it keeps its integers)."""
    import xarray as xr

    a = attributes(path)
    df = read_points(path)
    config, tubes = a["config_json"], a["tube_names"]
    axes = _axis_lengths(config)
    if config.get("combine", "grid") != "grid" and axes:
        axes = [("point", axes[0][1])]
    dims = (["tube"] if len(tubes) > 1 else []) + [n for n, _ in axes]
    shape = ([len(tubes)] if len(tubes) > 1 else []) + [n for _, n in axes]
    if not dims:
        dims, shape = ["point"], [int(a["points_total"])]
    index = np.unravel_index(df["point_id"].to_numpy(), shape)
    coords = {}
    if len(tubes) > 1:
        coords["tube"] = np.array(tubes, dtype=object)
    axis_names = {n for n, _ in axes}
    variables = {}
    for column in df.columns:
        values = df[column].to_numpy()
        if column in axis_names and column in dims:
            axis = dims.index(column)
            coord = np.full(shape[axis], np.nan)
            coord[index[axis]] = values
            coords[column] = coord
            continue
        # Integers stay integers where every point is in the file; missing points need NaN.
        complete = len(values) == int(np.prod(shape))
        if values.dtype == object:
            filled = np.full(shape, None, dtype=object)
        elif values.dtype.kind in "iu" and complete:
            filled = np.zeros(shape, dtype=values.dtype)
        else:
            filled = np.full(shape, np.nan)
        filled[index] = values
        variables[column] = (dims, filled, {"units": df.attrs["units"][column],
                                            "description": df.attrs["descriptions"][column]})
    ds = xr.Dataset(variables, coords=coords)
    for column in coords:
        if column in df.attrs["units"]:
            ds[column].attrs = {"units": df.attrs["units"][column], "description": df.attrs["descriptions"][column]}
    ds.attrs = {k: v for k, v in a.items() if isinstance(v, (str, int, float))}
    return ds
