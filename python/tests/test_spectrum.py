"""spectrum(): a linear chain's spectrum is one line at Omega of the closed-form amplitude;
the CLI's numbers; bad arguments name the argument."""
import csv
import io

import numpy as np
import pytest

import chainlab
from analysis_scenarios import linear_chain, linear_steady_state
from conftest import run_cli


def test_linear_chain_spectrum_is_one_line_at_omega():
    s = linear_chain(n=3, alpha=1.0, gamma=0.2, a0=0.5, Omega=1.3)
    r = chainlab.spectrum(s, transient_periods=300, periods=20)
    S = s.samples_per_period
    bins = 20 * S // 2 + 1
    assert r.omega.shape == (bins,) and r.amplitude.shape == (3, bins)
    np.testing.assert_allclose(r.omega, np.arange(bins) * 1.3 / 20, rtol=1e-14)
    assert r.bin_width == pytest.approx(1.3 / 20)
    Z = linear_steady_state(3, 1.0, 0.2, 0.5, 1.3)
    # Bin P is Omega: the amplitude |Z_i| exactly (no window, whole periods).
    np.testing.assert_allclose(r.amplitude[:, 20], np.abs(Z), rtol=1e-8)
    others = np.delete(r.amplitude, 20, axis=1)
    assert others.max() < 1e-8 * np.abs(Z).max()
    for i in (1, 2, 3):
        peaks = r.peaks(i)
        assert len(peaks) == 1
        assert peaks[0]["omega"] == pytest.approx(1.3) and peaks[0]["is_harmonic"]
        assert peaks[0]["harmonic"] == pytest.approx(1.0)
        assert r.harmonic(i, 1) == pytest.approx(abs(Z[i - 1]), rel=1e-8)
        assert r.harmonic(i, 3) < 1e-9


def test_spectrum_equals_the_clis(cli, tmp_path):
    path = tmp_path / "s.csv"
    run_cli(cli, "spectrum", "--preset", "fig6b", "--periods", "10", "--transient-periods",
            "30", "--csv", str(path))
    rows = list(csv.DictReader(io.StringIO(path.read_text())))
    r = chainlab.spectrum(preset="fig6b", transient_periods=30, periods=10)
    assert len(rows) == r.omega.size
    np.testing.assert_allclose([float(row["omega"]) for row in rows], r.omega, rtol=1e-15)
    for i in range(3):
        np.testing.assert_allclose([float(row[f"X{i + 1}"]) for row in rows], r.amplitude[i],
                                   rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("arguments, field", [
    ({"periods": 0}, "periods"),
    ({"transient_periods": -5}, "transient_periods"),
    ({"periods": 10**6, "chain.n": 5}, "periods"),  # periods x samples x n above 2e8
])
def test_bad_arguments_name_the_field(arguments, field):
    with pytest.raises(ValueError, match=rf"^{field}: "):
        chainlab.spectrum(**arguments)


def test_bad_oscillator_of_a_result_names_it():
    r = chainlab.spectrum(periods=2)
    with pytest.raises(ValueError, match=r"^i: "):
        r.peaks(4)
    with pytest.raises(ValueError, match=r"^floor: "):
        r.peaks(1, floor=0)
