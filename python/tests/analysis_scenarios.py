"""Scenarios and closed forms shared by the tests of section, lyapunov, spectrum, bifurcation."""
import numpy as np

import chainlab


def single_oscillator(alpha, beta, gamma, a0, Omega, X0=0.0, rtol=1e-10, atol=1e-12):
    """One oscillator on a left link: u = X_1 - X_0 obeys
    u'' + gamma u' + alpha u + beta u^3 = a0 Omega^2 cos(Omega tau)."""
    d = chainlab.scenario(**{"chain.n": 1}).to_dict()
    d["chain"] = {"n": 1, "links": {
        "alpha_left": [alpha], "alpha_right": [0.0], "beta_left": [beta], "beta_right": [0.0],
        "gamma_left": [gamma], "gamma_right": [0.0]}}
    d["excitation"] = {"a0": a0, "Omega": Omega}
    d["initial"] = {"X0": X0}
    d["run"].update(rtol=rtol, atol=atol)
    return chainlab.scenario(d)


def linear_chain(n=3, alpha=1.0, gamma=0.2, a0=0.5, Omega=1.3):
    """The uniform chain without the cubic term (beta = 0), tight tolerances."""
    return chainlab.scenario(**{
        "chain.n": n, "chain.uniform.alpha": alpha, "chain.uniform.beta": 0.0,
        "chain.uniform.gamma": gamma, "excitation.a0": a0, "excitation.Omega": Omega,
        "run.rtol": 1e-11, "run.atol": 1e-13})


def uniform_matrices(n, alpha, gamma):
    """Stiffness K and damping C of the uniform chain (SPEC 3: the last left link doubled)."""
    def tridiagonal(value):
        left = np.full(n, value)
        right = np.full(n, value)
        left[-1], right[-1] = 2 * value, 0.0
        M = np.diag(left + right)
        for i in range(n):
            if i > 0:
                M[i, i - 1] = -left[i]
            if i + 1 < n:
                M[i, i + 1] = -right[i]
        return M
    return tridiagonal(alpha), tridiagonal(gamma)


def linear_steady_state(n, alpha, gamma, a0, Omega):
    """Harmonic balance of the linear chain, exact for beta = 0: X_i = Re(Z_i e^{i Omega tau})
    with (K - Omega^2 + i Omega C) Z = b, the exciter acting through oscillator 1's left link."""
    K, C = uniform_matrices(n, alpha, gamma)
    b = np.zeros(n, complex)
    b[0] = (alpha + 1j * Omega * gamma) * a0
    return np.linalg.solve(K - Omega**2 * np.eye(n) + 1j * Omega * C, b)


def linear_exponents(n, alpha, gamma):
    """Real parts of the eigenvalues of J = [[0, I], [-K, -C]], descending."""
    K, C = uniform_matrices(n, alpha, gamma)
    J = np.block([[np.zeros((n, n)), np.eye(n)], [-K, -C]])
    return np.sort(np.linalg.eigvals(J).real)[::-1]


# The single Duffing oscillator of the steady-state, continuation and basin tests:
# u'' + 0.05 u' + u + u^3 = 0.03 Omega^2 cos(Omega tau), bistable between its folds.
DUFFING = {"alpha": 1.0, "beta": 1.0, "gamma": 0.05, "a0": 0.03}


def duffing(Omega, **run):
    s = single_oscillator(DUFFING["alpha"], DUFFING["beta"], DUFFING["gamma"], DUFFING["a0"],
                          Omega).to_dict()
    s["run"].update(run)
    return chainlab.scenario(s)


def harmonic_balance_cubic(Omega, s):
    """[(alpha - Omega^2 + 3/4 beta s)^2 + (gamma Omega)^2] s - (a0 Omega^2)^2, s = A^2 of
    u ~ A cos(Omega tau - theta): zero on the harmonic-balance frequency response."""
    d = DUFFING["alpha"] - Omega**2 + 0.75 * DUFFING["beta"] * s
    return (d**2 + (DUFFING["gamma"] * Omega) ** 2) * s - (DUFFING["a0"] * Omega**2) ** 2


def harmonic_balance_amplitudes(Omega):
    """The amplitudes A of the harmonic balance, ascending (three inside the bistable band)."""
    b, d = 0.75 * DUFFING["beta"], DUFFING["alpha"] - Omega**2
    coefficients = [b * b, 2 * d * b, d * d + (DUFFING["gamma"] * Omega) ** 2,
                    -(DUFFING["a0"] * Omega**2) ** 2]
    roots = np.roots(coefficients)
    s = np.sort(roots[(np.abs(roots.imag) < 1e-12) & (roots.real > 0)].real)
    return np.sqrt(s)


def harmonic_balance_folds():
    """The folds: where the cubic's discriminant changes sign (bisected)."""
    def discriminant(Omega):
        b, d = 0.75 * DUFFING["beta"], DUFFING["alpha"] - Omega**2
        c3, c2, c1 = b * b, 2 * d * b, d * d + (DUFFING["gamma"] * Omega) ** 2
        c0 = -(DUFFING["a0"] * Omega**2) ** 2
        return (18 * c3 * c2 * c1 * c0 - 4 * c2**3 * c0 + c2**2 * c1**2 - 4 * c3 * c1**3
                - 27 * c3**2 * c0**2)
    grid = np.arange(1.0, 1.5, 1e-3)
    folds = []
    for lo, hi in zip(grid[:-1], grid[1:]):
        if (discriminant(lo) > 0) == (discriminant(hi) > 0):
            continue
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if (discriminant(mid) > 0) == (discriminant(lo) > 0):
                lo = mid
            else:
                hi = mid
        folds.append(0.5 * (lo + hi))
    return folds
