#!/usr/bin/python3
"""A client of `poise serve` in plain Python (pyzmq, struct, numpy): the wire format of
docs/serve.md written out by hand, as a loop in any language would. It asks the server what
robot it controls, then drives a simulation with the torques it answers, tick by tick: here
poise's own simulation (the `poise` module) stands in for the other simulator, and Dodo is
pushed sideways at 1 s.

    build/poise serve -e tcp://127.0.0.1:5555 &
    PYTHONPATH=build/python /usr/bin/python3 examples/python/serve_client.py --shutdown
"""

import argparse
import json
import os
import struct
import sys

import numpy as np
import zmq

VERSION = 1
COMPUTE, DESCRIBE, RESET, SHUTDOWN = 1, 2, 3, 4
STATUS = {0: "ok", 1: "wrong size", 2: "not finite", 3: "time not advancing", 4: "solver failed",
          5: "no contact", 100: "bad message", 101: "wrong version", 102: "stale"}


def request(kind, sequence, body=b""):
    return b"PSRQ" + struct.pack("<HHI", VERSION, kind, sequence) + body


def compute_request(sequence, t, q, v, ground_force=None):
    body = struct.pack("<dII", t, len(q), len(v))
    body += np.ascontiguousarray(q, dtype="<f8").tobytes() + np.ascontiguousarray(v, dtype="<f8").tobytes()
    if ground_force is None:
        body += b"\x00"
    else:
        body += b"\x01" + np.ascontiguousarray(ground_force, dtype="<f8").tobytes()
    return request(COMPUTE, sequence, body)


def read_reply(data, torques):
    """(status, sequence, tau or None, compute_us or None, text)"""
    if data[:4] != b"PSRP":
        raise ValueError("not a poise serve reply")
    version, status, sequence = struct.unpack_from("<HHI", data, 4)
    if version != VERSION:
        raise ValueError(f"reply of protocol version {version}")
    if torques and status < 100:
        (nu,) = struct.unpack_from("<I", data, 12)
        tau = np.frombuffer(data, dtype="<f8", count=nu, offset=16).copy()
        (compute_us,) = struct.unpack_from("<d", data, 16 + 8 * nu)
        return status, sequence, tau, compute_us, ""
    return status, sequence, None, None, data[12:].decode("utf-8", "replace")


class Client:
    def __init__(self, endpoint, timeout_ms=2000):
        self.socket = zmq.Context.instance().socket(zmq.REQ)
        self.socket.setsockopt(zmq.LINGER, 0)
        self.socket.setsockopt(zmq.RCVTIMEO, timeout_ms)
        self.socket.connect(endpoint)
        self.sequence = 0

    def ask(self, message, torques):
        self.socket.send(message)
        return read_reply(self.socket.recv(), torques)

    def describe(self):
        self.sequence += 1
        status, _, _, _, text = self.ask(request(DESCRIBE, self.sequence), False)
        if status != 0:
            raise RuntimeError(f"describe: {STATUS.get(status, status)}: {text}")
        return json.loads(text)

    def compute(self, t, q, v, ground_force=None):
        self.sequence += 1
        status, _, tau, compute_us, text = self.ask(compute_request(self.sequence, t, q, v, ground_force), True)
        if tau is None:
            raise RuntimeError(f"compute: {STATUS.get(status, status)}: {text}")
        return status, tau, compute_us

    def shutdown(self):
        self.sequence += 1
        return self.ask(request(SHUTDOWN, self.sequence), False)[0]


HERE = os.path.dirname(os.path.abspath(__file__))
DODO = os.path.join(HERE, "..", "..", "models", "dodo", "dodo.yaml")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--endpoint", default="tcp://127.0.0.1:5555")
    parser.add_argument("--robot", default=DODO, help="the simulated robot's config (the server's)")
    parser.add_argument("--duration", type=float, default=3.0, help="s of simulated time")
    parser.add_argument("--push", default="force,dir=y,mag=15,start=1,dur=0.1")
    parser.add_argument("--shutdown", action="store_true", help="stop the server at the end")
    args = parser.parse_args()

    import poise  # the stand-in simulator (build/python)

    client = Client(args.endpoint)
    info = client.describe()
    print(f"server: {info['robot']}, preset {info['preset']}, nq {info['nq']}, nv {info['nv']}, "
          f"nu {info['nu']}, timestep {info['timestep_s']} s")
    robot = poise.Robot(args.robot)
    if robot.name != info["robot"] or robot.nq != info["nq"] or robot.nu != info["nu"]:
        raise RuntimeError(f"the server controls {info['robot']}, the simulation is {robot.name}")
    sim = poise.Simulation(robot, pushes=[args.push])
    ticks, worst, fell = 0, 0.0, False
    while sim.t < args.duration:
        status, tau, compute_us = client.compute(sim.t, sim.q, sim.v, sim.ground_force)
        if status != 0:
            raise RuntimeError(f"t = {sim.t:.3f} s: {STATUS.get(status, status)}")
        worst = max(worst, compute_us)
        sim.step(tau)
        ticks += 1
        fell = fell or sim.q[2] < 0.6 * info["standing_q"][2]
    print(f"{ticks} states answered, the controller's longest tick {worst:.1f} us; "
          f"{'fell' if fell else 'standing'} at t = {sim.t:.3f} s")
    if args.shutdown:
        client.shutdown()
    return 1 if fell else 0


if __name__ == "__main__":
    sys.exit(main())
