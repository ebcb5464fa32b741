#!/usr/bin/python3
"""Example robot bridge for safe-ite (protocol 1, see docs/robot-bridge.md).

This is a STAND-IN for a real robot: it makes up a speed and a safety value
from the trial's params and descriptor. To drive a real robot, replace the
body of run_trial() below (and only that) with code that sends the controller
to the robot, runs it, and measures the speed (m/s) and the safety value(s).

Standard library only; runs with any Python 3.6+.

    stdin/stdout:  python3 scripts/example_bridge.py
    TCP:           python3 scripts/example_bridge.py --tcp 5555
    then:          safe-ite adapt ... --robot-mode bridge --robot-cmd "python3 scripts/example_bridge.py"
              or:  safe-ite adapt ... --robot-mode bridge --robot-cmd tcp://127.0.0.1:5555

A request with a "revalidation": k key (safe-ite adapt --revalidate N) asks to run the trial's gait
once more, re-run k of the re-validation: run_trial() runs it like any trial (with fresh made-up
noise here) and the answer echoes the key.

Protocol lines go to stdout (or the socket) only; everything else to stderr.
"""

import argparse
import json
import math
import os
import random
import socket
import sys
import time

PROTOCOL = 1


def log(text):
    sys.stderr.write("example_bridge: " + text + "\n")
    sys.stderr.flush()


def run_trial(trial, cell, params, descriptor, args, rerun=0):
    """Runs one trial and returns (speed_m_per_s, [safety values], ok, message). rerun > 0: the
    same gait again, re-run `rerun` of the re-validation (run it exactly as a trial).

    REAL ROBOT: put your code here. For instance, with YARP or ROS: send
    `params` (each in [0, 1]) to the controller on the robot, start it, wait
    for the episode to end, reset the robot, and return the measured speed and
    the safety statistic(s) in the map's units (e.g. the 95th percentile of the
    summed contact force, in body weights). If the trial cannot be run
    (operator abort, robot fault), return ok=False and a message.
    """
    if args.delay > 0:
        time.sleep(args.delay)
    rng = random.Random(args.seed * 1000003 + trial + 7919 * rerun)
    mean_param = sum(params) / len(params) if params else 0.5
    # Made-up "robot": faster for larger mean params, rougher for a larger last descriptor entry.
    roughness = descriptor[-1] if descriptor else mean_param
    speed = 0.05 + 0.3 * mean_param * (1.0 - 0.5 * abs(roughness - 0.5)) + rng.gauss(0.0, 0.005)
    safety = [1.0 + 1.5 * roughness + 0.2 * i + rng.gauss(0.0, 0.02) for i in range(args.safety_count)]
    return speed, safety, True, ""


def check_request(request):
    """Returns an error text for a malformed request, or None."""
    if not isinstance(request, dict):
        return "request must be a JSON object"
    for key in ("trial", "cell", "params", "descriptor"):
        if key not in request:
            return "request has no \"%s\" key" % key
    if not isinstance(request["params"], list) or not isinstance(request["descriptor"], list):
        return "\"params\" and \"descriptor\" must be lists"
    rerun = request.get("revalidation", 0)
    if not isinstance(rerun, int) or isinstance(rerun, bool) or rerun < 0:
        return "\"revalidation\" must be a re-run number >= 1"
    return None


def answer_line(line, args):
    """One request line in, one answer line out (always an answer, never an exception)."""
    try:
        request = json.loads(line)
    except ValueError as e:
        return json.dumps({"ok": False, "message": "request is not JSON: %s" % e})
    problem = check_request(request)
    if problem:
        return json.dumps({"ok": False, "message": "bad request: " + problem})
    trial = request["trial"]
    rerun = request.get("revalidation", 0)
    speed, safety, ok, message = run_trial(trial, request["cell"], request["params"], request["descriptor"],
                                           args, rerun)
    key = {"trial": trial, "revalidation": rerun} if rerun else {"trial": trial}
    if not ok:
        return json.dumps(dict(key, ok=False, message=message))
    if not (math.isfinite(speed) and all(math.isfinite(s) for s in safety)):
        return json.dumps(dict(key, ok=False, message="measurement is not finite"))
    answer = dict(key, speed=speed, safety=safety, ok=True)
    if message:
        answer["message"] = message
    if not args.quiet:
        what = "re-run %d of trial %d" % (rerun, trial) if rerun else "trial %d" % trial
        log("%s cell %s: speed %.4f m/s, safety %s"
            % (what, request["cell"], speed, ", ".join("%.3f" % s for s in safety)))
    return json.dumps(answer, allow_nan=False)


def hello_line(args):
    return json.dumps({"hello": "safe-ite-bridge", "protocol": PROTOCOL, "robot": args.robot_name})


def serve_stream(read_line, write_line, args):
    """Serves one session until the other side closes its end."""
    if not args.no_hello:
        write_line(hello_line(args))
    while True:
        line = read_line()
        if not line:
            return  # end of input: safe-ite is done (or died); stop the robot here
        line = line.strip()
        if line:
            write_line(answer_line(line, args))


def serve_stdio(args):
    def write_line(text):
        sys.stdout.write(text + "\n")
        sys.stdout.flush()

    serve_stream(sys.stdin.readline, write_line, args)


def serve_tcp(args):
    server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    server.bind((args.host, args.tcp))
    server.listen(1)
    port = server.getsockname()[1]
    log("listening on tcp://%s:%d" % (args.host, port))
    if args.port_file:
        with open(args.port_file + ".tmp", "w") as f:
            f.write("%d\n" % port)
        os.replace(args.port_file + ".tmp", args.port_file)
    while True:
        conn, peer = server.accept()
        log("connection from %s:%d" % peer)
        with conn:
            stream = conn.makefile("rw", encoding="utf-8", newline="\n")

            def write_line(text):
                stream.write(text + "\n")
                stream.flush()

            try:
                serve_stream(stream.readline, write_line, args)
            except (BrokenPipeError, ConnectionResetError):
                pass
        log("connection closed")
        if args.once:
            return


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tcp", type=int, metavar="PORT", help="listen on TCP PORT (0: any free port)")
    parser.add_argument("--host", default="127.0.0.1",
                        help="address to listen on with --tcp (default 127.0.0.1)")
    parser.add_argument("--port-file", help="with --tcp: write the port number to this file once listening")
    parser.add_argument("--once", action="store_true", help="with --tcp: exit after the first connection")
    parser.add_argument("--safety-count", type=int, default=1, help="safety values per answer (default 1)")
    parser.add_argument("--delay", type=float, default=0.0,
                        help="seconds each made-up trial takes (default 0)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the made-up measurement noise")
    parser.add_argument("--robot-name", default="example", help="name sent in the hello line")
    parser.add_argument("--quiet", action="store_true", help="do not log each trial on stderr")
    parser.add_argument("--no-hello", action="store_true", help="do not send the optional hello line")
    args = parser.parse_args()
    if args.safety_count < 1:
        parser.error("--safety-count must be >= 1")
    try:
        if args.tcp is not None:
            serve_tcp(args)
        else:
            serve_stdio(args)
    except KeyboardInterrupt:
        pass
    except BrokenPipeError:
        pass  # safe-ite went away mid-answer


if __name__ == "__main__":
    main()
