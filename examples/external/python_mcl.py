#!/usr/bin/env python3
"""A small Monte Carlo localizer speaking locbench's external-localizer protocol (version 1).

Standard library only, so it runs wherever python3 does:

    locbench run my.yaml --localizer-cmd "python3 examples/external/python_mcl.py"

It reads the map the harness writes (ROS map_server YAML + PGM), builds a likelihood field,
and runs MCL (Probabilistic Robotics Table 8.2) with the odometry motion model (Table 5.6),
correcting after 0.2 m or 0.2 rad of motion as Nav2 does. Between corrections it reports the
last corrected estimate composed with the odometry since, so every estimate is valid at the
odometry pose of its tick: the contract every locbench localizer keeps.

Protocol: one JSON object per line on stdin (from the harness) and stdout (to it); logs go to
stderr. See docs/EXTERNAL_PROTOCOL.md.
"""

import json
import math
import random
import sys

PARTICLES_TRACKING = 400
PARTICLES_GLOBAL = 3000
ALPHA = (0.1, 0.1, 0.1, 0.1)  # Table 5.6's alpha1..4
BEAMS = 30
SIGMA_HIT = 0.2
Z_HIT, Z_RAND = 0.8, 0.2
MAX_DIST = 2.0
UPDATE_MIN_D, UPDATE_MIN_A = 0.2, 0.2


def log(*args):
    print("python_mcl:", *args, file=sys.stderr, flush=True)


def send(msg):
    sys.stdout.write(json.dumps(msg) + "\n")
    sys.stdout.flush()


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def compose(a, b):
    """a (+) b for planar poses (x, y, yaw)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], wrap(a[2] + b[2]))


def inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-c * a[0] - s * a[1], s * a[0] - c * a[1], wrap(-a[2]))


def read_yaml(path):
    """The flat `key: value` map_server YAML (origin as a [x, y, yaw] list)."""
    out = {}
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if ":" not in line:
                continue
            k, v = (s.strip() for s in line.split(":", 1))
            out[k] = v
    out["origin"] = [float(x) for x in out["origin"].strip("[]").split(",")]
    return out


def read_pgm(path):
    """A binary (P5) 8-bit PGM: (width, height, pixels top row first)."""
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos : pos + 1].isspace():
            pos += 1
        if data[pos : pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end : end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P5" or int(fields[3]) > 255:
        raise ValueError(f"{path}: not an 8-bit binary PGM")
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[pos + 1 : pos + 1 + w * h]


class Map:
    def __init__(self, msg):
        meta = read_yaml(msg["yaml"])
        w, h, pixels = read_pgm(msg["image"])
        occ_t, free_t = float(meta["occupied_thresh"]), float(meta["free_thresh"])
        negate = int(meta.get("negate", "0"))
        self.w, self.h, self.res = w, h, float(meta["resolution"])
        self.ox, self.oy = meta["origin"][0], meta["origin"][1]
        occupied, self.free = [], []
        # Row 0 of the image is the top of the map: flip to row 0 = lowest y.
        self.state = [0] * (w * h)  # 0 free, 1 occupied, 2 unknown
        for iy in range(h):
            row = h - 1 - iy
            for ix in range(w):
                p = pixels[row * w + ix]
                occ = p / 255.0 if negate else (255 - p) / 255.0
                i = iy * w + ix
                if occ > occ_t:
                    self.state[i] = 1
                    occupied.append(i)
                elif occ < free_t:
                    self.free.append(i)
                else:
                    self.state[i] = 2
        self.loglik = self._likelihood_field(occupied)
        m = msg["laser_mount"]
        self.mount = (m["x"], m["y"], m["yaw"])
        self.inverted = m["inverted"]

    def _likelihood_field(self, occupied):
        """log p(z | x) per cell for an endpoint there, from a brushfire distance transform
        (8-neighbour chamfer 1 / sqrt 2, cut at MAX_DIST)."""
        w, h, res = self.w, self.h, self.res
        cap = MAX_DIST / res
        dist = [cap] * (w * h)
        frontier = list(occupied)
        for i in occupied:
            dist[i] = 0.0
        steps = [(-1, 0, 1.0), (1, 0, 1.0), (0, -1, 1.0), (0, 1, 1.0),
                 (-1, -1, 1.4142), (1, -1, 1.4142), (-1, 1, 1.4142), (1, 1, 1.4142)]
        while frontier:
            nxt = []
            for i in frontier:
                ix, iy, d = i % w, i // w, dist[i]
                for dx, dy, c in steps:
                    jx, jy = ix + dx, iy + dy
                    if 0 <= jx < w and 0 <= jy < h:
                        j = jy * w + jx
                        nd = d + c
                        if nd < dist[j]:
                            dist[j] = nd
                            nxt.append(j)
            frontier = nxt
        floor = Z_RAND / 12.0
        k = 1.0 / (math.sqrt(2 * math.pi) * SIGMA_HIT)
        return [
            math.log(Z_HIT * k * math.exp(-0.5 * (d * res / SIGMA_HIT) ** 2) + floor)
            for d in dist
        ]

    def cell(self, x, y):
        ix, iy = int((x - self.ox) // self.res), int((y - self.oy) // self.res)
        if 0 <= ix < self.w and 0 <= iy < self.h:
            return iy * self.w + ix
        return -1

    def random_free_pose(self, rng):
        i = rng.choice(self.free)
        x = self.ox + (i % self.w + rng.random()) * self.res
        y = self.oy + (i // self.w + rng.random()) * self.res
        return (x, y, rng.uniform(-math.pi, math.pi))


class Mcl:
    def __init__(self, seed):
        self.rng = random.Random(seed)
        self.map = None
        self.particles = []
        self.odom_at_correction = None
        self.estimate_at_correction = None
        self.cov = [0.0] * 9

    def init(self, msg):
        mode = msg["mode"]
        if mode == "global":
            self.particles = [self.map.random_free_pose(self.rng) for _ in range(PARTICLES_GLOBAL)]
        elif mode == "tracking":
            m, c = msg["mean"], msg["covariance"]
            sx, sy, st = (math.sqrt(max(c[k], 0.0)) for k in (0, 4, 8))
            g = self.rng.gauss
            self.particles = [
                (g(m["x"], sx), g(m["y"], sy), wrap(g(m["yaw"], st)))
                for _ in range(PARTICLES_TRACKING)
            ]
        else:
            self.particles = [tuple(p) for p in msg["poses"]]
        self.odom_at_correction = None
        self.estimate_at_correction = None

    def sample_motion_model_odometry(self, prev, now):
        """Table 5.6: the same relative motion with noise, applied to every particle."""
        dx, dy = now[0] - prev[0], now[1] - prev[1]
        trans = math.hypot(dx, dy)
        rot1 = wrap(math.atan2(dy, dx) - prev[2]) if trans > 0.01 else 0.0
        if abs(rot1) > math.pi / 2:  # driving backwards: turn the other way
            rot1, trans = wrap(rot1 + math.pi), -trans
        rot2 = wrap(now[2] - prev[2] - rot1)
        a1, a2, a3, a4 = ALPHA
        g = self.rng.gauss
        s_r1 = math.sqrt(a1 * rot1 * rot1 + a2 * trans * trans)
        s_t = math.sqrt(a3 * trans * trans + a4 * (rot1 * rot1 + rot2 * rot2))
        s_r2 = math.sqrt(a1 * rot2 * rot2 + a2 * trans * trans)
        out = []
        for x, y, th in self.particles:
            r1 = rot1 - g(0.0, s_r1)
            t = trans - g(0.0, s_t)
            r2 = rot2 - g(0.0, s_r2)
            out.append((x + t * math.cos(th + r1), y + t * math.sin(th + r1), wrap(th + r1 + r2)))
        self.particles = out

    def weights(self, scan):
        m = self.map
        n = len(scan["ranges"])
        stride = max(1, n // BEAMS)
        beams = []
        for i in range(0, n, stride):
            r = scan["ranges"][i]
            if r is None or r < scan["range_min"] or r >= scan["range_max"]:
                continue
            b = scan["angle_min"] + i * scan["angle_increment"]
            bb = m.mount[2] - b if m.inverted else m.mount[2] + b
            beams.append((r, bb))
        logw = []
        mx, my = m.mount[0], m.mount[1]
        outside = math.log(Z_RAND / 12.0)
        for x, y, th in self.particles:
            c, s = math.cos(th), math.sin(th)
            sx, sy = x + c * mx - s * my, y + s * mx + c * my
            total = 0.0
            for r, bb in beams:
                a = th + bb
                j = m.cell(sx + r * math.cos(a), sy + r * math.sin(a))
                total += m.loglik[j] if j >= 0 else outside
            logw.append(total)
        top = max(logw)
        w = [math.exp(v - top) for v in logw]
        total = sum(w)
        return [v / total for v in w]

    def resample(self, w):
        """Low-variance sampling (Table 4.4)."""
        n = len(self.particles)
        out, r, c, i = [], self.rng.random() / n, w[0], 0
        for m in range(n):
            u = r + m / n
            while u > c and i < n - 1:
                i += 1
                c += w[i]
            out.append(self.particles[i])
        self.particles = out

    def summarize(self, w):
        mx = sum(wi * p[0] for wi, p in zip(w, self.particles))
        my = sum(wi * p[1] for wi, p in zip(w, self.particles))
        s = sum(wi * math.sin(p[2]) for wi, p in zip(w, self.particles))
        c = sum(wi * math.cos(p[2]) for wi, p in zip(w, self.particles))
        mt = math.atan2(s, c)
        d = [(p[0] - mx, p[1] - my, wrap(p[2] - mt)) for p in self.particles]
        self.cov = [sum(wi * a[r] * a[k] for wi, a in zip(w, d)) for r in range(3) for k in range(3)]
        return (mx, my, mt)

    def tick(self, msg):
        o = msg["odom"]
        odom = (o["x"], o["y"], o["yaw"])
        prev = self.odom_at_correction
        if prev is not None:
            moved = math.hypot(odom[0] - prev[0], odom[1] - prev[1])
            turned = abs(wrap(odom[2] - prev[2]))
            if moved < UPDATE_MIN_D and turned < UPDATE_MIN_A:
                est = compose(self.estimate_at_correction, compose(inverse(prev), odom))
                return self.answer(msg, est, corrected=False)
            self.sample_motion_model_odometry(prev, odom)
        w = self.weights(msg["scan"])
        est = self.summarize(w)
        self.resample(w)
        self.odom_at_correction, self.estimate_at_correction = odom, est
        return self.answer(msg, est, corrected=True)

    def answer(self, msg, est, corrected):
        out = {
            "type": "estimate",
            "seq": msg["seq"],
            "pose": {"x": est[0], "y": est[1], "yaw": est[2]},
            "covariance": self.cov,
            "corrected": corrected,
            "particle_count": len(self.particles),
        }
        if msg["want_particles"]:
            n = len(self.particles)
            step = max(1, n // 200)
            out["particles"] = [[p[0], p[1], p[2], 1.0 / n] for p in self.particles[::step]]
        return out


def main():
    mcl = None
    for line in sys.stdin:
        msg = json.loads(line)
        kind = msg["type"]
        if kind == "hello":
            if msg["protocol_version"] != 1:
                log("this localizer speaks protocol version 1 only")
            mcl = Mcl(msg["seed"])
            send({"type": "hello", "protocol_version": 1, "name": "python_mcl", "version": "0.1"})
        elif kind == "map":
            mcl.map = Map(msg)
            log(f"map {mcl.map.w}x{mcl.map.h} at {mcl.map.res} m, {len(mcl.map.free)} free cells")
            send({"type": "ready"})
        elif kind == "init":
            mcl.init(msg)
            send({"type": "ready"})
        elif kind == "tick":
            send(mcl.tick(msg))
        elif kind == "bye":
            return


if __name__ == "__main__":
    main()
