#!/usr/bin/python3
"""What the Python binding adds to a control tick: poise.Controller.compute_into (numpy in,
numpy out, the GIL released while it computes) timed from Python on Dodo standing, next to
the C++ Compute's own wall time inside the same calls (Controller.compute_us). Prints the
median per call of both and their difference, the binding's overhead.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/compute_bench.py
"""

import os
import statistics
import sys
import time

import numpy as np

import poise

HERE = os.path.dirname(os.path.abspath(__file__))
DODO = os.path.join(HERE, "..", "..", "models", "dodo", "dodo.yaml")


def main(calls=20000):
    robot = poise.Robot(sys.argv[1] if len(sys.argv) > 1 else DODO)
    c = poise.Controller(robot)
    q, v = robot.standing_q, np.zeros(robot.nv)
    tau = np.zeros(robot.nu)
    dt = robot.timestep
    t = 0.0
    while t < 1.0:  # through the settle phase into balance
        c.compute_into(t, q, v, tau)
        t += dt
    python_us, cpp_us = [], []
    for _ in range(calls):
        start = time.perf_counter_ns()
        c.compute_into(t, q, v, tau)
        python_us.append((time.perf_counter_ns() - start) / 1e3)
        cpp_us.append(c.compute_us)
        t += dt
    py_med, cpp_med = statistics.median(python_us), statistics.median(cpp_us)
    print(f"{robot.name}: {calls} calls; compute_into from Python {py_med:.2f} us (median), "
          f"the C++ Compute inside it {cpp_med:.2f} us; the binding adds {py_med - cpp_med:.2f} us")

    # the same on poise's own Simulation, Dodo balancing: compute_into(sim, tau), the
    # simulation stepped between calls (untimed)
    c = poise.Controller(robot)
    sim = poise.Simulation(robot)
    while sim.t < 1.0:
        c.compute_into(sim, tau)
        sim.step(tau)
    python_us, cpp_us = [], []
    for _ in range(calls):
        start = time.perf_counter_ns()
        c.compute_into(sim, tau)
        python_us.append((time.perf_counter_ns() - start) / 1e3)
        cpp_us.append(c.compute_us)
        sim.step(tau)
    py_med, cpp_med = statistics.median(python_us), statistics.median(cpp_us)
    print(f"{robot.name}: {calls} calls; compute_into(sim) from Python {py_med:.2f} us (median), "
          f"the C++ Compute inside it {cpp_med:.2f} us; the binding adds {py_med - cpp_med:.2f} us")
    return 0


if __name__ == "__main__":
    sys.exit(main())
