"""bifurcation(): a Duffing oscillator swept up and down jumps at the folds of its harmonic
balance and differs inside the hysteresis loop; the CLI's numbers; bad arguments."""
import numpy as np
import pytest

import chainlab
from analysis_scenarios import single_oscillator
from conftest import run_cli

ALPHA, BETA, GAMMA, A0 = 1.0, 1.0, 0.05, 0.03
VALUES = np.round(np.arange(1.0, 1.26 + 1e-9, 0.01), 10)


def duffing():
    return single_oscillator(ALPHA, BETA, GAMMA, A0, Omega=1.0, rtol=1e-8, atol=1e-10)


def harmonic_balance_amplitudes(Omega):
    """u ~ A cos(Omega tau - theta): [(alpha - Omega^2 + 3/4 beta A^2)^2 + (gamma Omega)^2] A^2
    = (a0 Omega^2)^2, a cubic in s = A^2; its positive real roots' A."""
    b, d = 0.75 * BETA, ALPHA - Omega**2
    roots = np.roots([b * b, 2 * d * b, d * d + (GAMMA * Omega) ** 2, -(A0 * Omega**2) ** 2])
    real = roots[np.abs(roots.imag) < 1e-12].real
    return np.sqrt(real[real > 0])


def amplitude(cell):
    """The amplitude of u = X_1 - X_0 at the section (phase 0: X_0 = a0, X_0' = 0), as
    max sqrt(u^2 + (u' / Omega)^2) over the points."""
    return np.max(np.hypot(cell["X"][0] - A0, cell["V"][0] / cell["value"]))


@pytest.fixture(scope="module")
def diagram():
    return chainlab.bifurcation(duffing(), "Omega", VALUES, oscillators=[1],
                                transient_periods=120, periods=8, threads=2)


def test_up_and_down_differ_inside_the_hysteresis_loop(diagram):
    cells = diagram.cells
    assert len(cells) == 2 * VALUES.size and diagram.count("ok") == len(cells)
    up = {c["value"]: c for c in cells if c["direction"] == "up"}
    down = {c["value"]: c for c in cells if c["direction"] == "down"}
    np.testing.assert_array_equal(diagram.up, VALUES)
    np.testing.assert_array_equal(diagram.down, VALUES[::-1])
    bistable = [W for W in VALUES if harmonic_balance_amplitudes(W).size == 3]
    assert 1.09 <= min(bistable) and max(bistable) <= 1.17  # folds near 1.084 and 1.170
    for W in VALUES:
        branches = harmonic_balance_amplitudes(W)
        a_up, a_down = amplitude(up[W]), amplitude(down[W])
        assert up[W]["label"] == "period-1" and down[W]["label"] == "period-1"
        assert up[W]["X"].shape == (1, 8)
        if W in bistable:
            # Up follows the resonant (largest) branch, down the small one.
            assert a_up == pytest.approx(branches.max(), rel=0.05), W
            assert a_down == pytest.approx(branches.min(), rel=0.05), W
            assert a_up > 2 * a_down
        elif abs(W - 1.08) > 0.006 and abs(W - 1.17) > 0.006:  # away from the folds
            assert a_up == pytest.approx(a_down, rel=1e-3), W
            assert a_up == pytest.approx(branches.max(), rel=0.05), W


def test_arrays_and_labels_follow_the_cells(diagram):
    cells = diagram.cells
    np.testing.assert_array_equal(diagram.values, [c["value"] for c in cells])
    assert diagram.directions == [c["direction"] for c in cells]
    assert diagram.status == ["ok"] * len(cells)
    assert diagram.labels == [c["label"] for c in cells]
    assert diagram.parameter == "Omega" and diagram.oscillators == ["1"]
    assert cells[0]["period"] == 1 and not cells[0]["continued"] and cells[1]["continued"]


def test_bifurcation_equals_the_clis(cli, tmp_path):
    s = duffing()
    scenario = tmp_path / "s.json"
    scenario.write_text(s.to_json())
    out = tmp_path / "b.csv"
    run_cli(cli, "bifurcation", "--scenario", str(scenario), "--param", "Omega", "--values",
            "1.1,1.13,1.16", "--oscillators", "1", "--transient-periods", "60", "--periods",
            "4", "--csv", str(out), "--quiet")
    r = chainlab.bifurcation(s, "Omega", [1.1, 1.13, 1.16], oscillators="1",
                             transient_periods=60, periods=4)
    assert r.csv() == out.read_text()


def test_progress_is_reported_per_cell():
    calls = []
    chainlab.bifurcation(duffing(), "Omega", [1.0, 1.1], direction="up", oscillators=[1],
                         transient_periods=10, periods=2,
                         progress=lambda done, total, *rest: calls.append((done, total)))
    assert calls and calls[-1] == (2, 2)


@pytest.mark.parametrize("arguments, field", [
    ({"parameter": "nope", "values": [1.0]}, "parameter"),
    ({"parameter": "n", "values": [2, 3]}, "parameter"),
    ({"values": None}, "values"),
    ({"values": ["a"]}, "values"),
    ({"values": [1.0], "direction": "sideways"}, "direction"),
    ({"values": [1.0], "oscillators": "9"}, "oscillators"),
    ({"values": [1.0], "periods": 0}, "periods"),
    ({"values": [1.0], "phase": 1.5}, "phase"),
])
def test_bad_arguments_name_the_field(arguments, field):
    with pytest.raises(ValueError, match=rf"^{field}: "):
        chainlab.bifurcation(duffing(), **arguments)
