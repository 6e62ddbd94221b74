#!/usr/bin/env python3
"""The space-time picture of a long chain (`chainlab-cli spacetime`): X_i(tau) of the basic
data set with n = 400 oscillators, at rest at first and driven at Omega = 1 (inside the pass
band 0 < Omega < 2 sqrt(alpha)), over the start of the run, reduced to at most 400 tau columns
x 200 oscillator bins (each cell the extreme sample in it, so the wave keeps its amplitude).
The wave's front travels into the chain at about the linear chain's group velocity
v_g = sqrt(alpha) cos(k/2), Omega = 2 sqrt(alpha) sin(k/2); further in, the links' damping
thins the wave, so that the front found by a fixed threshold falls behind v_g tau.
"""
import numpy as np

from example_support import arguments, import_chainlab, pyplot, save, write_csv

chainlab = import_chainlab()
args = arguments(__doc__)

n = 100 if args.coarse else 400
tau_end = 40.0 if args.coarse else 200.0
Omega, alpha = 1.0, 1.0
picture = chainlab.spacetime(tau_from=0.0, tau_to=tau_end, columns=400, rows=200,
                             **{"chain.n": n, "run.tau_end": tau_end, "initial.X0": 0.0,
                                "excitation.Omega": Omega})
path = args.out / "spacetime.csv"
path.write_text(picture["csv"])  # the same CSV as the CLI's --csv
print(f"wrote {path}")
X = picture["X"]
print(f"space-time X_i(tau), n = {n}, tau in [0, {tau_end:g}]: {X.shape[0]} columns of "
      f"{picture['samples_per_column']} samples x {X.shape[1]} oscillator bins")
# The front: the last bin whose extreme passes a quarter of oscillator 1's.
peak = np.abs(X).max(axis=0)
reached = np.flatnonzero(peak > 0.25 * peak[0])
front = picture["oscillators"][reached[-1]][1]
v_g = np.sqrt(alpha) * np.cos(np.arcsin(Omega / (2 * np.sqrt(alpha))))
print(f"front at oscillator {front} by tau = {tau_end:g}; "
      f"the group velocity {v_g:.3f} predicts {v_g * tau_end:.0f}")
write_csv(args.out / "spacetime_peaks.csv", ["bin_first", "bin_last", "max_abs_X"],
          [[b[0] for b in picture["oscillators"]], [b[1] for b in picture["oscillators"]],
           peak])

plt = pyplot(args)
if plt:
    figure, axes = plt.subplots(figsize=(7, 4))
    limit = np.abs(X).max()
    axes.imshow(X.T, origin="lower", aspect="auto", cmap="RdBu_r", vmin=-limit, vmax=limit,
                extent=[picture["tau_from"][0], picture["tau_to"][-1], 1, n])
    axes.plot([0, tau_end], [1, 1 + v_g * tau_end], "k--", lw=0.8, label="group velocity")
    axes.legend(loc="upper left")
    axes.set_xlabel(r"$\tau$")
    axes.set_ylabel("oscillator $i$")
    axes.set_title(f"$X_i(\\tau)$, n = {n}, $\\Omega$ = {Omega:g}")
    save(plt, figure, args.out / "long_chain_spacetime.png")
