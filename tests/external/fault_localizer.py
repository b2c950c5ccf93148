#!/usr/bin/env python3
"""A localizer process for the harness's fault tests: it reports the odometry pose as its
estimate (odom = map at the start in these tests' scenarios is not assumed; the pose is only
needed to be finite) until tick AT, where it does what MODE says:

  crash     write a line to stderr and exit 3
  hang      stop answering (sleep far past any time limit)
  garbage   print a line that is not JSON
  nan       answer with a NaN x (Python's json writes the non-JSON token NaN)
  wrong_seq answer the tick with another seq
  exit      exit 0 quietly before the run is over
  version   (at hello) answer protocol version 99
  refuse    (at init) answer error
  ok        behave to the end

usage: fault_localizer.py MODE AT
"""

import json
import sys
import time

mode, at = sys.argv[1], int(sys.argv[2])


def send(m):
    sys.stdout.write(json.dumps(m) + "\n")
    sys.stdout.flush()


for line in sys.stdin:
    msg = json.loads(line)
    t = msg["type"]
    if t == "hello":
        send({"type": "hello", "protocol_version": 99 if mode == "version" else 1,
              "name": "fault", "version": mode})
    elif t == "map":
        send({"type": "ready"})
    elif t == "init":
        if mode == "refuse":
            send({"type": "error", "message": "this localizer cannot start " + msg["mode"]})
        else:
            send({"type": "ready"})
    elif t == "tick":
        seq = msg["seq"]
        o = msg["odom"]
        if seq == at:
            print(f"fault_localizer: {mode} at tick {seq}", file=sys.stderr, flush=True)
            if mode == "crash":
                sys.exit(3)
            if mode == "hang":
                time.sleep(3600)
            if mode == "garbage":
                sys.stdout.write("this is not json\n")
                sys.stdout.flush()
                continue
            if mode == "nan":
                send({"type": "estimate", "seq": seq, "pose": {"x": float("nan"), "y": 0, "yaw": 0}})
                continue
            if mode == "wrong_seq":
                send({"type": "none", "seq": seq + 1})
                continue
            if mode == "exit":
                sys.exit(0)
        send({"type": "estimate", "seq": seq, "pose": {"x": o["x"], "y": o["y"], "yaw": o["yaw"]},
              "corrected": True})
    elif t == "bye":
        break
