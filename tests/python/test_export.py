# SPDX-License-Identifier: Apache-2.0
"""Export of the gridded quasi-LPV models: every file reloads (scipy.io.loadmat,
json, numpy CSV, our own readers; Octave in test_octave.py) to the numbers of the
in-memory model, and writes are atomic."""
import json
import math
import os

import numpy as np
import pytest
import scipy.io

import aerolpv

def _grid_first(mat_array, element_ndim):
    """MATLAB layout (element dims..., Na, Nv, Nh) -> numpy (Na, Nv, Nh, element dims...)."""
    a = np.asarray(mat_array)
    return np.moveaxis(a, list(range(element_ndim)), list(range(a.ndim - element_ndim, a.ndim)))


def _cellstr(c):
    return [str(np.asarray(x).item() if np.asarray(x).size == 1 else "".join(np.asarray(x).ravel()))
            for x in np.asarray(c).ravel()]


@pytest.mark.parametrize("model", ["jacobian-grid", "state", "function"])
def test_mat_v5_reloads_with_scipy(exports, model, tmp_path):
    e = exports[model]
    path = tmp_path / f"{model}.mat"
    summary = e.write(str(path))
    assert summary.points == e.size and summary.bytes == path.stat().st_size > 0
    m = scipy.io.loadmat(str(path))
    na, nv, nh = e.shape
    assert m["A"].shape == (5, 5, na, nv, nh) and m["B"].shape == (5, 3, na, nv, nh)
    assert m["x_eq"].shape == (5, na, nv, nh) and m["u_eq"].shape == (3, na, nv, nh)
    np.testing.assert_array_equal(_grid_first(m["A"], 2), e.A)
    np.testing.assert_array_equal(_grid_first(m["B"], 2), e.B)
    np.testing.assert_array_equal(_grid_first(m["x_eq"], 1), e.x_eq)
    np.testing.assert_array_equal(_grid_first(m["u_eq"], 1), e.u_eq)
    np.testing.assert_array_equal(m["mask"].astype(bool), e.mask)
    np.testing.assert_array_equal(m["alpha_deg"].ravel(), e.alpha_deg)
    np.testing.assert_array_equal(m["speed_m_s"].ravel(), e.speed_m_s)
    np.testing.assert_array_equal(m["altitude_m"].ravel(), e.altitude_m)
    assert _cellstr(m["state_names"]) == list(aerolpv.STATE_NAMES)
    assert _cellstr(m["input_names"]) == list(aerolpv.INPUT_NAMES)
    assert _cellstr(m["state_units"]) == list(aerolpv.STATE_UNITS)
    assert _cellstr(m["scheduling_units"]) == ["deg", "m/s", "m"]
    assert str(m["model"][0]) == model
    assert _cellstr(m["field_names"]) == list(e.fields)
    for name, value in e.fields.items():
        info = e.field_info[name]
        got = m[name]
        if info["per_point"]:
            got = _grid_first(got, len(info["shape"]))
        else:
            got = got.reshape(info["shape"]) if info["shape"] else got.item()
        np.testing.assert_array_equal(np.asarray(got).astype(value.dtype), value, err_msg=name)
    # Per-model meaning of the mask.
    if model == "function":
        assert e.mask.all()
    else:
        assert 0 < e.num_usable() < e.size


@pytest.mark.parametrize("model", ["jacobian-grid", "state", "function"])
def test_json_reloads(exports, model, tmp_path):
    e = exports[model]
    path = tmp_path / f"{model}.json"
    e.write(str(path))
    j = json.loads(path.read_text())
    assert j["format"] == "aerolpv-lpv-export" and j["model"] == model
    assert j["state_names"] == list(aerolpv.STATE_NAMES) and j["input_units"] == list(aerolpv.INPUT_UNITS)
    np.testing.assert_array_equal(np.array(j["A"], dtype=float), e.A)
    np.testing.assert_array_equal(np.array(j["B"], dtype=float), e.B)
    np.testing.assert_array_equal(np.array(j["x_eq"], dtype=float), e.x_eq)
    np.testing.assert_array_equal(np.array(j["mask"]), e.mask)
    np.testing.assert_array_equal(j["alpha_deg"], e.alpha_deg)
    assert [f["name"] for f in j["fields"]] == list(e.fields)
    for f in j["fields"]:
        value = e.fields[f["name"]]
        got = np.array(f["data"], dtype=float)
        np.testing.assert_array_equal(got.astype(value.dtype), value, err_msg=f["name"])
        assert f["unit"] == e.field_info[f["name"]]["unit"] and f["shape"] == e.field_info[f["name"]]["shape"]


@pytest.mark.parametrize("suffix, fmt", [(".mat", None), (".mat", "mat73"), (".json", None)])
def test_our_reader_round_trip(exports, tmp_path, suffix, fmt):
    for model, e in exports.items():
        path = tmp_path / f"{model}{'-' + fmt if fmt else ''}{suffix}"
        e.write(str(path), format=fmt)
        back = aerolpv.read_lpv_export(str(path))
        assert back.model == e.model and back.aircraft == e.aircraft and back.shape == e.shape
        for attr in ("A", "B", "x_eq", "u_eq", "mask", "alpha_deg", "speed_m_s", "altitude_m"):
            np.testing.assert_array_equal(getattr(back, attr), getattr(e, attr), err_msg=attr)
        assert list(back.fields) == list(e.fields)
        for name, value in e.fields.items():
            np.testing.assert_array_equal(back.fields[name], value, err_msg=name)
            assert back.field_info[name] == e.field_info[name]


def test_csv_reloads(exports, tmp_path):
    e = exports["function"]
    path = tmp_path / "function.csv"
    e.write(str(path))
    text = path.read_text()
    assert text.startswith(f"# aerolpv {aerolpv.__version__} LPV export") and "# model: function" in text
    rows = [line for line in text.splitlines() if not line.startswith("#")]
    data = np.genfromtxt(rows, delimiter=",", names=True)
    assert data.size == e.size
    ia, iv, ih = data["i_alpha"].astype(int), data["i_speed"].astype(int), data["i_altitude"].astype(int)
    np.testing.assert_array_equal(data["A_q_alpha"], e.A[ia, iv, ih, 1, 0])
    np.testing.assert_array_equal(data["B_speed_thrust"], e.B[ia, iv, ih, 2, 2])
    np.testing.assert_array_equal(data["f_1_2"], e.fields["f"][ia, iv, ih, 1, 2])
    np.testing.assert_array_equal(data["mask"].astype(bool), e.mask[ia, iv, ih])
    np.testing.assert_allclose(data["alpha_deg"], e.alpha_deg[ia], rtol=1e-15)
    # Points in flat order: alpha fastest.
    assert list(ia[:3]) == [0, 1, 2]


def test_export_by_name_and_in_one_call(aircraft, tmp_path):
    e = aerolpv.lpv_export("jacobian-grid", aircraft=aircraft, alpha_deg=[2.29], speed_m_s=[203.0],
                           altitude_m=[7000.0])
    assert e.shape == (1, 1, 1) and e.mask.all()
    lin = aerolpv.linearize_at_trim(aircraft, 2.29, 203.0, 7000.0)
    np.testing.assert_allclose(e.A[0, 0, 0], lin.A, rtol=1e-9, atol=1e-12)
    s = aerolpv.export_lpv_model("state", str(tmp_path / "state.json"), aircraft=aircraft,
                                 alpha_deg=[2.0, 2.29], speed_m_s=[203.0], altitude_m=[7000.0])
    assert s.format == "json" and s.points == 2 and os.path.exists(s.path)
    st = aerolpv.read_lpv_export(s.path)
    # State Transformation in full-state form: z-columns of A are zero.
    np.testing.assert_array_equal(st.A[..., [0, 2, 4]], 0.0)
    np.testing.assert_allclose(st.A[1, 0, 0][:, [1, 3]], lin.A[:, [1, 3]], rtol=1e-9, atol=1e-12)


def test_writes_are_atomic(exports, tmp_path):
    e = exports["jacobian-grid"]
    with pytest.raises(aerolpv.OutputError):
        e.write(str(tmp_path / "missing-dir" / "x.mat"))
    with pytest.raises(aerolpv.InputError, match="cannot tell the export format"):
        e.write(str(tmp_path / "x.txt"))
    target = tmp_path / "model.mat"
    target.write_text("old")
    e.write(str(target))
    assert target.read_bytes()[:6] == b"MATLAB"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.mat"]  # no temporaries left
    with pytest.raises(aerolpv.DataError, match="variable '[a-zA-Z_]+' is missing"):
        scipy.io.savemat(str(tmp_path / "other.mat"), {"B": np.eye(2)})
        aerolpv.read_lpv_export(str(tmp_path / "other.mat"))
