#!/usr/bin/env python3
"""Reads a locbench rosbag2 directory with two independent ROS 2 readers and checks it
against the JSON sidecar the Rust test wrote.

1. `mcap` + `mcap-ros2-support`: decodes every message of the MCAP file from its `ros2msg`
   schema and CDR payload.
2. `rosbags`: opens the rosbag2 directory through its `metadata.yaml`, builds a type store
   from each connection's message definition and decodes every message.

Usage: read_bag.py BAG_DIR SIDECAR.json. Exits 0 when every topic's message count and every
listed value match in both readers, 1 otherwise (printing what differed).

Sidecar: {"counts": {topic: n}, "profile": "ros2",
          "checks": [{"topic": t, "index": i, "path": "a.b.3", "value": v, "tol": x}]}
where `value` is a number, a string, or "inf"; `path` walks attributes and list indices.
"""

import json
import math
import sys
from pathlib import Path

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore


def walk(msg, path):
    v = msg
    for part in path.split("."):
        v = v[int(part)] if part.isdigit() else getattr(v, part)
    return v


def check(reader, msgs, checks, failures):
    for c in checks:
        got_list = msgs.get(c["topic"], [])
        if c["index"] >= len(got_list):
            failures.append(f"{reader}: {c['topic']} has no message {c['index']}")
            continue
        try:
            got = walk(got_list[c["index"]], c["path"])
        except (AttributeError, IndexError, TypeError) as e:
            failures.append(f"{reader}: {c['topic']}[{c['index']}].{c['path']}: {e}")
            continue
        want = c["value"]
        if want == "inf":
            ok = math.isinf(float(got)) and float(got) > 0  # numpy float32 from rosbags
        elif isinstance(want, str):
            ok = got == want
        else:
            ok = abs(float(got) - float(want)) <= c.get("tol", 0.0)
        if not ok:
            failures.append(
                f"{reader}: {c['topic']}[{c['index']}].{c['path']} = {got!r}, expected {want!r}"
            )


def read_mcap(bag_dir):
    files = sorted(Path(bag_dir).glob("*.mcap"))
    if len(files) != 1:
        raise SystemExit(f"{bag_dir}: expected one .mcap file, found {len(files)}")
    msgs = {}
    with open(files[0], "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        header = reader.get_header()
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            if schema.encoding != "ros2msg" or channel.message_encoding != "cdr":
                raise SystemExit(f"{channel.topic}: {schema.encoding}/{channel.message_encoding}")
            msgs.setdefault(channel.topic, []).append(decoded)
    return header.profile, msgs


def read_rosbags(bag_dir):
    store = get_typestore(Stores.EMPTY)
    msgs = {}
    with Reader(bag_dir) as reader:
        for conn in reader.connections:
            store.register(get_types_from_msg(conn.msgdef.data, conn.msgtype))
        for conn, _t, raw in reader.messages():
            msgs.setdefault(conn.topic, []).append(store.deserialize_cdr(raw, conn.msgtype))
        counts = {c.topic: c.msgcount for c in reader.connections}
    return counts, msgs


def main():
    bag_dir, sidecar = sys.argv[1], sys.argv[2]
    want = json.loads(Path(sidecar).read_text())
    failures = []
    profile, m = read_mcap(bag_dir)
    if profile != want["profile"]:
        failures.append(f"mcap: profile {profile!r}, expected {want['profile']!r}")
    meta_counts, r = read_rosbags(bag_dir)
    for name, got in (("mcap", m), ("rosbags", r)):
        counts = {t: len(v) for t, v in got.items()}
        if counts != want["counts"]:
            failures.append(f"{name}: counts {counts} != {want['counts']}")
        check(name, got, want["checks"], failures)
    if meta_counts != want["counts"]:
        failures.append(f"metadata.yaml counts {meta_counts} != {want['counts']}")
    for f in failures:
        print(f)
    total = sum(want["counts"].values())
    print(f"decoded {total} messages on {len(want['counts'])} topics with mcap-ros2-support and rosbags; "
          f"{len(want['checks'])} checks; {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
