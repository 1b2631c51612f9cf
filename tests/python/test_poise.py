"""The Python module `poise`: the facade on numpy arrays, poise's simulation stepped from
Python, and the experiments as dicts, checked against the command line (POISE_BINARY) on the
bundled Dodo (POISE_SOURCE_DIR)."""

import csv
import json
import math
import os
import subprocess
import tempfile

import numpy as np
import pytest

import poise

SOURCE = os.environ["POISE_SOURCE_DIR"]
BINARY = os.environ["POISE_BINARY"]
DODO = os.path.join(SOURCE, "models", "dodo", "dodo.yaml")


@pytest.fixture(scope="module")
def dodo():
    return poise.Robot(DODO)


def test_robot_describes_its_state(dodo):
    assert dodo.name == "dodo"
    assert (dodo.nq, dodo.nv, dodo.nu) == (19, 18, 12)
    assert len(dodo.position_names) == dodo.nq and dodo.position_names[3].endswith(":qw")
    assert len(dodo.velocity_names) == dodo.nv
    assert dodo.contact_names == ["left", "right"]
    q = dodo.standing_q
    assert q.shape == (19,) and abs(np.linalg.norm(q[3:7]) - 1) < 1e-9
    assert "qp-step" in dodo.preset_names


def test_a_missing_config_raises_naming_it():
    with pytest.raises(Exception, match="no/such/robot.yaml"):
        poise.Robot("/no/such/robot.yaml")


def test_bad_states_are_statuses_with_zero_torques(dodo):
    c = poise.Controller(dodo, preset="qp")
    q, v = dodo.standing_q, np.zeros(dodo.nv)
    tau = c.compute(0.0, q[:-1], v)
    assert c.status == poise.Status.WRONG_SIZE and not tau.any()
    bad = v.copy()
    bad[8] = math.nan
    tau = c.compute(0.0, q, bad)
    assert c.status == poise.Status.NOT_FINITE and not tau.any()
    tau = c.compute(0.0, q, v)
    assert c.status == poise.Status.OK and tau.shape == (12,) and np.isfinite(tau).all()
    c.compute(0.0, q, v)
    assert c.status == poise.Status.TIME_NOT_ADVANCING
    with pytest.raises(RuntimeError, match="no-such"):
        poise.Controller(dodo, preset="no-such")
    # integer arrays are converted, not misread
    out = np.zeros(12)
    assert c.compute_into(dodo.timestep, q, np.zeros(dodo.nv, dtype=int), out) == poise.Status.OK


def read_log(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("from_simulation", [False, True], ids=["arrays", "simulation"])
def test_a_loop_closed_in_python_logs_what_poise_run_logs(dodo, tmp_path, from_simulation):
    """Dodo under a push, the controller driving the simulation tick by tick from Python,
    against `poise run` with the same push: the log's time, COM and torque columns agree
    to every printed digit at every tick, whether the controller is handed the state as
    arrays or reads poise's Simulation (compute_into(sim, tau))."""
    push = "force,dir=y,mag=10,start=1,dur=0.1"
    log = tmp_path / "run.csv"
    subprocess.run([BINARY, "run", "-r", DODO, "-p", "qp", "-t", "2", "--push", push, "--log",
                    str(log), "--log-no-timing", "--quiet"], check=True)
    rows = read_log(log)
    c = poise.Controller(dodo, preset="qp")
    sim = poise.Simulation(dodo, pushes=[push])
    tau = np.zeros(dodo.nu)
    names = dodo.actuator_names
    mismatches = []
    for k, row in enumerate(rows):
        t = sim.t
        if from_simulation:
            assert c.compute_into(sim, tau) == poise.Status.OK
        else:
            assert c.compute_into(t, sim.q, sim.v, tau, sim.ground_force) == poise.Status.OK
        mine = {"t": f"{t:.4f}"}
        for i, axis in enumerate("xyz"):
            mine[f"com_{axis}"] = f"{c.com[i]:.6g}"
        for i, n in enumerate(names):
            mine[f"tau_{n}"] = f"{tau[i]:.6g}"
        for key, value in mine.items():
            if row[key] != value:
                mismatches.append((k, key, row[key], value))
        sim.step(tau)
    assert len(rows) == 2000
    assert not mismatches, mismatches[:5]


def test_a_simulation_of_another_robot_is_refused(dodo):
    """compute(sim) on a Simulation of another Robot handle: a status and zero torques."""
    other = poise.Robot(DODO)
    c = poise.Controller(dodo)
    tau = c.compute(poise.Simulation(other))
    assert c.status == poise.Status.OTHER_ROBOT
    assert np.array_equal(tau, np.zeros(dodo.nu))


def test_run_returns_the_summary_the_command_line_writes(dodo, tmp_path):
    push = "force,dir=x,mag=12,start=1,dur=0.1"
    summary = tmp_path / "s.json"
    subprocess.run([BINARY, "run", "-r", DODO, "-p", "qp", "-t", "3", "--push", push,
                    "--summary", str(summary), "--quiet"], check=True)
    expected = json.loads(summary.read_text())
    got = poise.run(dodo, preset="qp", duration=3.0, pushes=[push])
    # the wall-time figures differ between any two runs; everything else is the same
    for d in (expected, got):
        d.pop("mean_control_us")
        d.pop("max_control_us")
    assert got == expected
    assert got["recovered"] and not got["fell"]


def test_push_limit_names_a_bad_field(dodo):
    with pytest.raises(ValueError, match="sideways"):
        poise.push_limit(dodo, direction="sideways")


def test_the_python_example_closes_the_loop_and_plots(tmp_path):
    out = tmp_path / "loop.png"
    example = os.path.join(SOURCE, "examples", "python", "balance_loop.py")
    r = subprocess.run([os.environ.get("POISE_PYTHON", "/usr/bin/python3"), example, "--out", str(out),
                        "--duration", "2"], capture_output=True, text=True,
                       env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    assert "torques within 0 N m" in r.stdout
    assert out.stat().st_size > 10000


def test_poise_serve_answers_a_python_client_as_the_controller_would(dodo):
    """`poise serve` in its own process, the example's client over loopback: every state's
    torques equal an in-process controller's, garbage and stale states are answered with
    their status, and a shutdown request ends the server with exit code 0."""
    import importlib.util
    import re

    spec = importlib.util.spec_from_file_location(
        "serve_client", os.path.join(SOURCE, "examples", "python", "serve_client.py"))
    client_module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(client_module)
    server = subprocess.Popen([BINARY, "serve", "-e", "tcp://127.0.0.1:*"], stdout=subprocess.PIPE,
                              text=True)
    try:
        endpoint = re.search(r"on (tcp://\S+)", server.stdout.readline()).group(1)
        client = client_module.Client(endpoint)
        assert client.describe()["nu"] == 12
        local = poise.Controller(dodo)
        sim = poise.Simulation(dodo, pushes=["force,dir=x,mag=10,start=0.5,dur=0.1"])
        for _ in range(1000):
            status, tau, _ = client.compute(sim.t, sim.q, sim.v, sim.ground_force)
            assert status == 0
            assert np.array_equal(tau, local.compute(sim.t, sim.q, sim.v, sim.ground_force))
            sim.step(tau)
        status, _, tau, _, text = client.ask(b"not a request", True)
        assert status == 100 and tau is None and "PSRQ" in text
        # a state sent again under an old sequence number: stale
        stale = client_module.compute_request(1, sim.t, sim.q, sim.v)
        status, _, _, _, text = client.ask(stale, True)
        assert status == 102 and "not after" in text
        assert client.shutdown() == 0
        assert server.wait(timeout=10) == 0
    finally:
        if server.poll() is None:
            server.kill()


def test_a_known_push_is_used_and_checked(dodo):
    c = poise.Controller(dodo)
    q, v = dodo.standing_q, np.zeros(dodo.nv)
    for k in range(500):
        c.compute(k * dodo.timestep, q, v)
    c.set_push_estimate([0.0, 6.0])
    c.compute(500 * dodo.timestep, q, v)
    assert np.array_equal(c.push_estimate, [0.0, 6.0])
    fy = sum(c.planned_wrenches[6 * i + 1] for i in range(len(dodo.contact_names)))
    assert abs(fy + 6.0) < 0.3  # the ground pushes back at once
    with pytest.raises(ValueError, match="2 entries"):
        c.set_push_estimate([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="not finite"):
        c.set_push_estimate([math.inf, 0.0])
    c.clear_push_estimate()
