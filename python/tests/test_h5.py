"""The CLI's --h5 files read back with h5py: a simulate trace equals the same run's CSV, with
its chunked, compressed layout and the scenario attribute; a map's cells as datasets; the
space-time window's full grid. Skipped when h5py is missing or the CLI was built without HDF5."""
import json

import numpy as np
import pytest

from conftest import run_cli

h5py = pytest.importorskip("h5py")


def needs_hdf5(result):
    if result.returncode == 2 and "no HDF5 output" in result.stderr:
        pytest.skip("chainlab-cli built without HDF5")
    assert result.returncode == 0, result.stderr


def test_simulate_trace_equals_the_csv(cli, tmp_path):
    h5, csv = tmp_path / "t.h5", tmp_path / "t.csv"
    needs_hdf5(run_cli(cli, "simulate", "--set", "chain.n=6", "--set", "run.tau_end=40",
                       "--quiet", "--h5", str(h5), "--csv", str(csv), check=False))
    table = np.loadtxt(csv, delimiter=",", skiprows=1)
    with h5py.File(h5, "r") as f:
        assert f["X"].shape == (table.shape[0], 6)
        assert f["X"].compression == "gzip" and f["X"].chunks is not None
        np.testing.assert_array_equal(f["tau"][:], table[:, 0])
        np.testing.assert_array_equal(f["X0"][:], table[:, 1])
        np.testing.assert_array_equal(f["X"][:], table[:, 2:8])
        np.testing.assert_array_equal(f["V"][:], table[:, 8:14])
        scenario = json.loads(f.attrs["scenario"])
        assert scenario["chain"]["n"] == 6
        assert f.attrs["chainlab_version"]


def test_map_cells_as_datasets(cli, tmp_path):
    h5, out = tmp_path / "m.h5", tmp_path / "m.json"
    needs_hdf5(run_cli(cli, "map", "--set", "chain.n=2", "--set", "run.tau_end=60",
                       "--x", "a0:0.1:0.3:0.1", "--y", "Omega:1:1.5:0.5", "--oscillators",
                       "1,last", "--h5", str(h5), "--json", str(out), check=False))
    cells = json.loads(out.read_text())["cells"]
    with h5py.File(h5, "r") as f:
        assert f["amplitude"].shape == (6, 2)
        np.testing.assert_array_equal(f["x"][:], [c["values"][0] for c in cells])
        np.testing.assert_array_equal(f["y"][:], [c["values"][1] for c in cells])
        assert f["x"].attrs["parameter"] == "a0" and f.attrs["axes"] == "a0,Omega"
        np.testing.assert_array_equal(f["status"][:], [1] * 6)
        # The JSON's amplitudes, cell by cell and oscillator by oscillator.
        expected = [[o["amplitude"] for o in c["oscillators"]] for c in cells]
        np.testing.assert_allclose(f["amplitude"][:], expected, rtol=0, atol=0)
        assert f.attrs["oscillators"] == "1,last"
        assert json.loads(f.attrs["definition"])["axes"][0]["parameter"] == "a0"


def test_spacetime_full_grid_of_the_window(cli, tmp_path):
    h5 = tmp_path / "st.h5"
    needs_hdf5(run_cli(cli, "spacetime", "--set", "chain.n=300", "--set", "run.tau_end=20",
                       "--set", "run.samples_per_period=16", "--from", "10", "--quiet",
                       "--h5", str(h5), check=False))
    with h5py.File(h5, "r") as f:
        tau = f["tau"][:]
        assert f["X"].shape == (tau.size, 300)
        assert tau[0] >= 10 - 1e-9 and tau[-1] <= 20
        omega = json.loads(f.attrs["scenario"])["excitation"]["Omega"]
        step = 2 * np.pi / omega / 16
        np.testing.assert_allclose(np.diff(tau), step, rtol=1e-9)
