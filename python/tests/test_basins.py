"""basins() against the CLI's CSV and the harmonic balance; multistability() inside and
outside the Duffing oscillator's bistable band; cancellation by KeyboardInterrupt."""
import _thread
import threading
import time

import numpy as np
import pytest

import chainlab
from analysis_scenarios import DUFFING, duffing, harmonic_balance_amplitudes
from conftest import run_cli

AXES = {"x": "X0.1:-1:1:0.5", "y": "V0.1:-1:1:0.5"}


def test_basin_map_equals_the_clis_csv_and_holds_both_branches(cli, tmp_path):
    Omega = 1.12
    s = duffing(Omega)
    (tmp_path / "duffing.json").write_text(s.to_json())
    out = tmp_path / "b.csv"
    run_cli(cli, "basins", "--scenario", str(tmp_path / "duffing.json"), "--x", AXES["x"],
            "--y", AXES["y"], "--quiet", "--threads", "2", "--csv", str(out))
    progress = []
    r = chainlab.basins(s, AXES["x"], AXES["y"], threads=2,
                        progress=lambda *p: progress.append(p))
    assert r.csv() == out.read_text()
    assert r.x == "X0.1" and r.y == "V0.1" and r.ids.shape == (5, 5)
    np.testing.assert_array_equal(r.x_values, [-1, -0.5, 0, 0.5, 1])
    assert progress and progress[-1][0] == progress[-1][1] == 25
    periodic = [a for a in r.attractors if a["kind"] == "periodic"]
    assert [a["label"] for a in periodic] == ["A1", "A2"] and r.cancelled == 0
    assert sum(a["fraction"] for a in r.attractors) == pytest.approx(1.0)
    assert sorted(np.unique(r.ids)) == [0, 1]
    assert r.boundary.any() and r.boundary.dtype == bool
    # The two attractors are the harmonic balance's stable branches (the smallest and largest
    # amplitude of u = X_1 - X_0), from their section points at tau = kT.
    hb = harmonic_balance_amplitudes(Omega)
    u = sorted(np.hypot(a["section"][0]["X"][0] - DUFFING["a0"], a["section"][0]["V"][0] / Omega)
               for a in periodic)
    assert u[0] == pytest.approx(hb[0], rel=0.005)
    assert u[1] == pytest.approx(hb[2], rel=0.02)
    for a in periodic:
        assert a["period"] == 1 and a["amplitude"].shape == (1,)
    assert r.to_dict()["cells"]["id"] == r.ids.ravel().tolist()


def test_two_attractors_inside_the_bistable_band_one_outside(cli, tmp_path):
    r = chainlab.multistability(duffing(1.0), x=("Omega", [0.9, 1.12, 1.3]),
                                y=("a0", [DUFFING["a0"]]), starts=12, seed=7, box_x=1.0,
                                box_v=1.0, threads=2)
    assert r.attractors.tolist() == [[1, 2, 1]]
    assert r.not_settled.sum() == 0 and r.diverged.sum() == 0
    assert r.status == ["ok"] * 3 and r.max_attractors == 2
    assert [len(c["start_ids"]) for c in r.cells] == [12] * 3
    (tmp_path / "duffing.json").write_text(duffing(1.0).to_json())
    out = tmp_path / "m.csv"
    run_cli(cli, "multistability", "--scenario", str(tmp_path / "duffing.json"), "--x",
            "Omega=0.9,1.12,1.3", "--y", f"a0={DUFFING['a0']}", "--starts", "12", "--seed", "7",
            "--box-x", "1", "--box-v", "1", "--quiet", "--threads", "2", "--csv", str(out))
    assert r.csv() == out.read_text()


def test_bad_axes_and_settings_are_named():
    with pytest.raises(chainlab.ScenarioError, match="initial-state"):
        chainlab.basins(duffing(1.12), "Omega:1:2:0.5", "V0.1:-1:1:1")
    with pytest.raises(chainlab.ScenarioError, match="y"):
        chainlab.basins(duffing(1.12), "X0.1:-1:1:1")
    with pytest.raises(chainlab.ScenarioError, match="periods"):
        chainlab.basins(duffing(1.12), "X0.1:-1:1:1", "V0.1:-1:1:1", periods=2)
    with pytest.raises(chainlab.ScenarioError, match="starts"):
        chainlab.multistability(duffing(1.12), "Omega:1:2:0.5", "a0:0.01:0.02:0.01", starts=0)


def test_keyboard_interrupt_cancels_a_large_basin_map():
    # 29 000 cells take tens of seconds; the interrupt comes after 0.3 s. (Every cell's run is
    # set up before the first starts, so a far larger map takes longer to stop.)
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        chainlab.basins(duffing(1.12), "X0.1:-3:3:0.025", "V0.1:-3:3:0.05", threads=2)
    assert time.monotonic() - start < 2.0
    timer.join()
