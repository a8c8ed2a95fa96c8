"""Example 03: a network client smooths an entity's position. The server sends a timestamped
sample every 50 ms; each arrives 100 ms later, give or take 15 ms of jitter. The client draws at
60 Hz, sampling the stream a little in the past: TPS needs one sample interval of delay, CR two.
The same example, printing the same numbers, is in examples/cpp and examples/js."""

import math

import numpy as np

import threepoint as tp


def truth(t: float) -> np.ndarray:
    """The entity's true path: a circle of radius 5, one radian per second."""
    return np.array([5 * math.cos(t), 5 * math.sin(t)])


send_dt, latency, jitter, frame = 0.05, 0.100, 0.015, 1.0 / 60
for method in ("tps", "catmull_rom"):
    net = tp.Stream(2, times=True, method=method)
    # render at server time now - latency - jitter - (1 + latency_points) sample intervals
    delay = latency + jitter + (1 + net.latency_points) * send_dt
    x = 1  # a small deterministic generator (ZX81), the same in every language
    sent = frames = extrapolated = 0
    next_arrival, max_err, sum_err = latency, 0.0, 0.0
    f = 0
    while f * frame < 4.0:
        now = f * frame
        while next_arrival <= now:  # deliver every sample that has arrived
            ts = sent * send_dt
            net.push(truth(ts), time=ts)
            sent += 1
            x = (75 * x + 74) % 65537
            next_arrival = sent * send_dt + latency + jitter * (2.0 * x / 65537.0 - 1.0)
        f += 1
        t = now - delay
        if sent < 2 or t < net.domain_begin:
            continue
        p = net.evaluate(t)
        if t > net.ready_until:
            extrapolated += 1
        err = float(np.linalg.norm(p - truth(t)))
        max_err = max(max_err, err)
        sum_err += err
        frames += 1
    name = "three-point (times)" if method == "tps" else "catmull-rom (times)"
    print(f"{name:<22} delay {delay * 1000:.0f} ms  frames {frames}  extrapolated {extrapolated}"
          f"  error mean {sum_err / frames:.6f} max {max_err:.6f}")
