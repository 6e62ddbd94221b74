"""sweep() and map() against the CLI's CSV of the same definitions; their validation."""
import csv
import io

import numpy as np
import pytest

import chainlab
from conftest import run_cli

SHORT = {"run.tau_end": 400}  # long enough for the 20-period window at these Omega


def read_csv(text):
    return list(csv.DictReader(io.StringIO(text)))


def test_fig9a_sweep_equals_the_clis_csv(cli, tmp_path):
    out = tmp_path / "sweep.csv"
    run_cli(cli, "sweep", "--preset", "fig6b", "--param", "a0", "--from", "0.1", "--to", "0.7",
            "--step", "0.2", "--omega-from", "prediction", "--oscillators", "1,2,3",
            "--set", "run.tau_end=400", "--csv", str(out), "--threads", "2")
    progress = []
    r = chainlab.sweep("a0", start=0.1, stop=0.7, step=0.2, omega_from="prediction",
                       oscillators=[1, 2, 3], threads=2, preset="fig6b",
                       progress=lambda *p: progress.append(p), **SHORT)
    expected = out.read_text()
    assert r.csv() == expected
    rows = read_csv(expected)
    assert r.parameters == ["a0"] and r.oscillators == ["1", "2", "3"]
    np.testing.assert_array_equal(r.axes[0], [float(row["a0"]) for row in rows])
    assert r.dtau_max.shape == (4, 3)
    for j, label in enumerate(r.oscillators):
        for name in ("dtau_max", "r_max", "amplitude", "range"):
            np.testing.assert_array_equal(getattr(r, name)[:, j],
                                          [float(row[f"{name}_{label}"]) for row in rows])
        assert [cell[j] for cell in r.regime] == [row[f"regime_{label}"] for row in rows]
    assert r.status == ["ok"] * 4 and r.count("ok") == 4
    # Omega followed Eq. 35 in every cell: 2 sqrt(alpha + 3 a0^2 beta).
    np.testing.assert_allclose(r.Omega, 2 * np.sqrt(1 + 3 * r.axes[0] ** 2 * 0.1), rtol=1e-15)
    assert progress and progress[-1][:3] == (4, 4, 0)
    assert [p[0] for p in progress] == sorted({p[0] for p in progress})


def test_map_equals_the_clis_csv_and_is_shaped_y_by_x(cli, tmp_path):
    out = tmp_path / "map.csv"
    run_cli(cli, "map", "--preset", "fig6b", "--x", "alpha:0.5:1.5:0.5", "--y", "Omega=0.4,2.0",
            "--oscillators", "3", "--set", "run.tau_end=400", "--csv", str(out))
    r = chainlab.map("alpha:0.5:1.5:0.5", ("Omega", [0.4, 2.0]), oscillators="3",
                     preset="fig6b", **SHORT)
    assert r.csv() == out.read_text()
    assert r.dtau_max.shape == (2, 3, 1) and r.Omega.shape == (2, 3)
    rows = read_csv(out.read_text())
    # Cells are stored x fastest: row iy * nx + ix.
    for iy in range(2):
        for ix in range(3):
            row = rows[iy * 3 + ix]
            assert float(row["alpha"]) == r.axes[0][ix] and float(row["Omega"]) == r.axes[1][iy]
            assert r.dtau_max[iy, ix, 0] == float(row["dtau_max_3"])
    np.testing.assert_array_equal(r.Omega, [[0.4] * 3, [2.0] * 3])
    assert r.to_dict()["kind"] == "chainlab-sweep"


def test_a_failed_cell_is_recorded_and_the_others_go_on():
    r = chainlab.sweep("alpha", [1.0, -1.0], preset="fig6b", **SHORT)
    assert r.status == ["ok", "failed"]
    assert "alpha" in r.messages[1]
    assert np.isnan(r.dtau_max[1, 0]) and not np.isnan(r.dtau_max[0, 0])


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda: chainlab.sweep("nonsense", start=0, stop=1, step=0.5), "param"),
        (lambda: chainlab.sweep("a0", start=1, stop=0, step=0.5), "param"),
        (lambda: chainlab.sweep("a0", start=0.1, stop=1), "step"),
        (lambda: chainlab.sweep("a0", [0.1], oscillators=[4]), "oscillators"),
        (lambda: chainlab.sweep("a0", [0.1], oscillators="first"), "oscillators"),
        (lambda: chainlab.sweep("a0", [0.1], omega_from="guess"), "omega_from"),
        (lambda: chainlab.sweep("Omega", [0.1], omega_from="prediction"), "param"),
        (lambda: chainlab.sweep("n", [1.5]), "param"),
        (lambda: chainlab.sweep("a0", [0.1], threads=-1), "threads"),
        (lambda: chainlab.map("alpha:0.1:1:0.5", 3), "y"),
        (lambda: chainlab.sweep("a0", [0.1], **{"excitation.a0": "big"}), "excitation.a0"),
    ],
)
def test_bad_sweeps_raise_value_error_naming_the_field(call, field):
    with pytest.raises(ValueError) as caught:
        call()
    assert caught.value.problems
    if field is not None:
        assert caught.value.problems[0][0] == field, caught.value.problems


def test_an_exception_in_the_progress_callback_stops_the_sweep():
    calls = []

    def fail(done, total, failed, elapsed, remaining):
        calls.append(done)
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        chainlab.sweep("a0", start=0.1, stop=2.0, step=0.1, preset="fig6b", threads=1,
                       progress=fail)
    assert len(calls) == 1
    # The module is usable afterwards.
    assert chainlab.sweep("a0", [0.5], preset="fig6b", **SHORT).status == ["ok"]


def test_numpy_values_are_read_as_numbers():
    values = np.array([0.2, 0.4])
    r = chainlab.sweep("a0", values, preset="fig6b", **{"run.tau_end": 100,
                                                        "analysis.window_periods": 5})
    np.testing.assert_array_equal(r.axes[0], values)
