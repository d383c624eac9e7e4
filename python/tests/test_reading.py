"""The readers on files the command line wrote: strings as str, units attached, the sweep grid
as xarray dimensions, run files self-describing."""

import json

import h5py
import numpy as np
import pytest

import hxtube
from conftest import ROOT, SMALL_SWEEP, hxtube_cli


def test_points_have_str_columns_units_and_parameters_first(small_sweep_file):
    df = hxtube.read_points(small_sweep_file)
    assert len(df) == 12
    assert list(df.columns[:3]) == ["K", "mu0", "clearance_m"]
    assert (df.status == "ok").all()  # decoded: bytes would select nothing
    assert all(isinstance(s, str) for s in df.failure)
    units = df.attrs["units"]
    assert set(units) == set(df.columns)
    assert units["K"] == "N/m" and units["clearance_m"] == "m" and units["max_normal_force_N"] == "N"
    assert df.attrs["descriptions"]["K"] == "swept parameter /support/K_N_per_m"
    assert sorted(df.mu0.unique()) == [0.2, 0.4]


def test_read_table_matches_the_command_lines_query(small_sweep_file):
    impacts = hxtube.read_table(small_sweep_file, "impacts")
    csv = hxtube_cli("query", small_sweep_file, "--table", "impacts").stdout.splitlines()
    assert len(impacts) == len(csv) - 1 > 0
    assert impacts.attrs["units"]["peak_force_N"] == "N"
    with pytest.raises(KeyError):
        hxtube.read_table(small_sweep_file, "no_such_table")
    # With the swept parameters joined from /points: each row's are its point's.
    joined = hxtube.read_table(small_sweep_file, "impacts", parameters=True)
    assert list(joined.columns[:5]) == ["point_id", "tube_index", "K", "mu0", "clearance_m"]
    assert joined.attrs["units"]["K"] == "N/m" and len(joined) == len(impacts)
    points = hxtube.read_points(small_sweep_file).set_index("point_id")
    assert (joined.K.to_numpy() == points.K[joined.point_id].to_numpy()).all()


def test_to_xarray_has_one_dimension_per_axis_and_the_tubes(small_sweep_file):
    ds = hxtube.to_xarray(small_sweep_file)
    assert dict(ds.sizes) == {"tube": 2, "K": 3, "mu0": 2}
    np.testing.assert_allclose(ds.K, [1e6, 1e7, 1e8], rtol=1e-12)
    np.testing.assert_array_equal(ds.mu0, [0.2, 0.4])
    assert list(ds.tube.values) == ["tight", "loose"]
    assert ds.max_normal_force_N.attrs["units"] == "N"
    # Every cell is the row of the table with the same parameters.
    df = hxtube.read_points(small_sweep_file)
    names = hxtube.attributes(small_sweep_file)["tube_names"]
    for _, row in df.iterrows():
        cell = ds.sel(tube=names[int(row.tube_index)], K=row.K, mu0=row.mu0)
        assert float(cell.max_normal_force_N) == row.max_normal_force_N
        assert float(cell.clearance_m) == row.clearance_m
    # Integer columns stay integers: every point is in the file.
    assert ds.contact_count.dtype.kind == "i" and ds.point_id.dtype.kind == "i"


def test_a_run_file_has_its_spectrum_and_impact_force_distribution(tmp_path):
    run = hxtube.run(ROOT / "configs/case1.json",
                     overrides={"/output/spectrum": {"segment_s": 0.004, "sample_rate_Hz": 100000}})
    support = run.supports[0]
    assert support["impact_forces"]["count"].sum() == run.summary["contact_count"]
    assert support["spectrum"].attrs["averages"] == 9 and support["spectrum"].attrs["resolution_Hz"] == 250.0
    assert support["spectrum"].attrs["units"]["psd_z_m2_per_Hz"] == "m2/Hz"


def test_modes_of_a_run_file_name_their_plane(tmp_path):
    config = json.loads((ROOT / "configs/multispan.json").read_text())["base"]
    config["integration"]["duration_s"] = 0.002
    config["metrics"]["window_start_s"] = 0.0
    run = hxtube.run(config)
    assert set(run.modes.plane) <= {"y", "z", "x", "t"} and {"y", "z"} <= set(run.modes.plane)
    assert (run.modes.frequency.diff().dropna() >= 0).all()


def test_a_sampling_design_is_one_point_dimension(tmp_path):
    out = tmp_path / "lhs.h5"
    hxtube_cli("sweep", ROOT / "configs/support_lhs.json", "--out", out, "-q")
    ds = hxtube.to_xarray(out)
    assert dict(ds.sizes) == {"point": 32}
    df = hxtube.read_points(out)
    assert list(df.columns[:4]) == ["clearance_m", "K", "mu0", "viscosity_Pa_s"]
    assert ((df.clearance_m >= 0.18e-3) & (df.clearance_m <= 0.35e-3)).all()
    # Latin hypercube: one clearance in each of the 32 equal strata.
    strata = ((df.clearance_m - 0.18e-3) / (0.17e-3 / 32)).astype(int)
    assert sorted(strata) == list(range(32))
    np.testing.assert_array_equal(ds.mu0.values, df.mu0.values)


def test_files_carry_provenance_as_attributes(small_sweep_file):
    a = hxtube.attributes(small_sweep_file)
    for key in ("git_commit", "command_line", "utc_time", "host"):
        assert a[key] == a["provenance"][key] and a[key]
    assert "sweep" in a["command_line"]
    assert a["schema_version"] == json.loads((ROOT / "results_schema/sweep_results.json").read_text())["schema_version"]


def test_a_run_file_is_self_describing(tmp_path):
    out = tmp_path / "case1.h5"
    hxtube_cli("run", ROOT / "configs/case1.json", "--force", "--out", out)
    with h5py.File(out, "r") as f:
        history = f["history"]
        for name, ds in history.items():
            assert ds.attrs["units"] and ds.attrs["description"], name
            if name != "t":
                assert ds.dims[0][0].name == "/history/t", name  # the time is the dimension scale
        for name, ds in f["impacts"].items():
            assert ds.attrs["units"] and ds.attrs["description"], name
        assert f.attrs["git_commit"]
    run = hxtube.read_run(out)
    assert run.history.columns[0] == "t" and run.history.attrs["units"]["Fn"] == "N"
    assert run.summary["status"] == "ok"
    assert run.config["support"]["clearance_m"] > 0


@pytest.mark.parametrize("config", sorted(p.name for p in (ROOT / "configs").glob("*.json")
                                          if "axes" in json.loads(p.read_text()) or "tubes" in json.loads(p.read_text())))
def test_every_shipped_sweep_reads_with_str_columns_and_units(config, tmp_path):
    doc = json.loads((ROOT / "configs" / config).read_text())
    doc = shrunk(doc)
    path = tmp_path / "sweep.json"
    path.write_text(json.dumps(doc))
    out = tmp_path / "sweep.h5"
    done = hxtube_cli("sweep", path, "--out", out, "-q", check=False)
    assert done.returncode in (0, 1), done.stderr  # 1: a point failed, recorded in the table
    df = hxtube.read_points(out)
    assert len(df) >= 1
    assert set(df.status) <= {"ok", "failed"}
    assert set(df.attrs["units"]) == set(df.columns)
    params = hxtube.parameter_columns(out)
    assert list(df.columns[:len(params)]) == params
    for column in df.columns:
        if df[column].dtype == object:
            assert all(isinstance(v, str) for v in df[column]), column
    for name in hxtube.attributes(out)["analyses"]:
        assert name  # the analyses' names are listed
    with h5py.File(out, "r") as f:
        tables = [n for n in f if n != "points"]
    for name in tables:
        t = hxtube.read_table(out, name)
        assert set(t.attrs["units"]) == set(t.columns)


def shrunk(doc):
    """A shipped sweep cut to a point or two per tube, as short as its analyses allow."""
    doc = json.loads(json.dumps(doc))
    for axis in doc.get("axes", []):
        if "values" in axis:
            axis["values"] = axis["values"][:1]
        elif "num" in axis:
            axis["num"] = 1
    if "samples" in doc:
        doc["samples"] = 2
    doc["tubes"] = doc.get("tubes", [])[:2]
    analyses = doc.get("analyses", {})
    fr = analyses.get("frequency_response")
    if fr is not None:
        fr.update({"num": 5, "max_cycles": 40})
        if fr.get("method", "stepped_sine") == "stepped_sine":
            fr["refine_levels"] = 1
    rr = analyses.get("random_response")
    if rr is not None:
        rr.update({"transient_s": 0.02, "batch_s": 0.02, "min_batches": 4, "max_duration_s": 0.1})
    return doc
