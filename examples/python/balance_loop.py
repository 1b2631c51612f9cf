#!/usr/bin/python3
"""Closing the loop in Python: Dodo balancing under a push with poise's controller driving
poise's simulation one step at a time; then the same controller fed from plain arrays, as
another simulator (or a robot's state estimator) would feed it, here the states the first
loop recorded. Both give the same torques. Plots the COM's error and the torques (PNG).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/balance_loop.py --out loop.png
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import poise  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DODO = os.path.join(HERE, "..", "..", "models", "dodo", "dodo.yaml")


def closed_loop(robot, push, duration, preset):
    """poise.Controller driving poise.Simulation; returns the times, states, torques and
    COM errors of every tick."""
    controller = poise.Controller(robot, preset=preset)
    sim = poise.Simulation(robot, pushes=[push])
    tau = np.zeros(robot.nu)
    log = {"t": [], "q": [], "v": [], "ground": [], "tau": [], "com_error": []}
    while sim.t < duration:
        status = controller.compute_into(sim.t, sim.q, sim.v, tau, sim.ground_force)
        if status != poise.Status.OK:
            raise RuntimeError(f"t = {sim.t:.3f} s: {status}")
        log["t"].append(sim.t)
        log["q"].append(sim.q)
        log["v"].append(sim.v)
        log["ground"].append(sim.ground_force)
        log["tau"].append(tau.copy())
        log["com_error"].append(controller.com_target - controller.com if controller.balancing
                                else np.zeros(3))
        sim.step(tau)
        if sim.diverged:
            raise RuntimeError("the simulation diverged")
    return {k: np.array(v) for k, v in log.items()}


def from_arrays(robot, times, qs, vs, grounds, preset):
    """A fresh controller fed only arrays: the states and the feet's summed ground force, as
    another simulator's step would hand them over (no poise simulation in this loop)."""
    controller = poise.Controller(robot, preset=preset)
    return np.array([controller.compute(t, q, v, g) for t, q, v, g in zip(times, qs, vs, grounds)])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default=DODO, help="robot config (default: the bundled Dodo)")
    parser.add_argument("--preset", default="qp")
    parser.add_argument("--push", default="force,dir=y,mag=15,start=1,dur=0.1",
                        help="as `poise run --push` takes it")
    parser.add_argument("--duration", type=float, default=3.0, help="s")
    parser.add_argument("--out", default="balance_loop.png", help="the figure (PNG)")
    args = parser.parse_args()

    robot = poise.Robot(args.robot)
    run = closed_loop(robot, args.push, args.duration, args.preset)
    replayed = from_arrays(robot, run["t"], run["q"], run["v"], run["ground"], args.preset)
    gap = np.abs(replayed - run["tau"]).max()
    err = np.linalg.norm(run["com_error"], axis=1)

    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    ax1.plot(run["t"], 1e3 * err)
    ax1.set_ylabel("COM error (mm)")
    ax1.set_title(f"{robot.name}, {args.preset}, push {args.push}")
    for i, name in enumerate(robot.actuator_names):
        ax2.plot(run["t"], run["tau"][:, i], label=name, linewidth=0.8)
    ax2.set_xlabel("t (s)")
    ax2.set_ylabel("joint torque (N m)")
    ax2.legend(fontsize=6, ncol=4)
    fig.tight_layout()
    fig.savefig(args.out)  # raises when it cannot be written
    print(f"{len(run['t'])} ticks; largest COM error {1e3 * err.max():.2f} mm, final "
          f"{1e3 * err[-1]:.2f} mm; the array-fed controller's torques within {gap:.3g} N m of "
          f"the loop's; wrote {args.out}")
    return 0 if gap == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
