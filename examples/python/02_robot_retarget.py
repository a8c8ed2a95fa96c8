"""Example 02 (figure 6 of the paper): a robot follows recursive TPS (beta = 0.5) and centripetal
CR through waypoints. Halfway toward the third waypoint it sees that an obstacle blocks it,
retargets through an evasion point instead (paper sect. 4) and reaches its goal without stopping.
The same example, printing the same numbers, is in examples/cpp and examples/js."""

import numpy as np

import threepoint as tp

waypoints = np.array([[0, 0], [2, 1.5], [4, 0.5], [6, 2], [8, 0.5], [10, 1.5]])
n = 6
evasion = np.array([3.5, -1.0])  # replaces the blocked waypoints[2]
dt = 0.01
for method in ("tps", "catmull_rom"):
    # parameter-driven clock: a segment lasts |D|^0.5
    robot = tp.Stream(2, beta=0.5, method=method)
    print("recursive three-point spline (beta 0.5)" if method == "tps" else "centripetal catmull-rom")
    # the planner hands over a waypoint whenever the robot enters the newest final segment
    next_ = 0
    while robot.segments < 1:
        robot.push(waypoints[next_])
        next_ += 1
    retargeted = False
    min_speed = 1e300
    i = 0
    while True:
        t = i * dt
        if next_ < n and t >= robot.segment_data()[0][robot.segments - 1]:
            robot.push(waypoints[next_])
            next_ += 1
        if next_ == n and robot.lag > 0:
            robot.finish()  # CR: the goal needs no point after it
        p, v, _ = robot.kinematics(t)
        speed = float(np.linalg.norm(v))
        if i > 0 and speed < min_speed:
            min_speed = speed
        if i % 50 == 0:
            print(f"  t = {t:5.2f}  at ({p[0]:8.4f}, {p[1]:8.4f})  speed {speed:.4f}")
        # halfway along the segment toward waypoints[2] the obstacle is seen
        if not retargeted and robot.ready_until > 0 and next_ >= 3:
            t0, h, _ = robot.segment_data()
            ends = robot.segment_ends()
            for s in range(robot.segments):
                if np.max(np.abs(ends[s] - waypoints[2])) < 1e-9 and t >= t0[s] + 0.5 * h[s]:
                    robot.retarget(evasion, at=t)  # the plan after this point is dropped
                    retargeted = True
                    next_ = 3  # continue with waypoints[3] after the evasion point
                    print(
                        f"  t = {t:5.2f}  obstacle at ({waypoints[2][0]:.1f}, {waypoints[2][1]:.1f}): retarget through "
                        f"({evasion[0]:.1f}, {evasion[1]:.1f}) at ({p[0]:.4f}, {p[1]:.4f})"
                    )
                    break
        if next_ == n and robot.lag == 0 and t >= robot.ready_until:
            print(f"  goal ({p[0]:.4f}, {p[1]:.4f}) at t = {t:.2f}, lowest speed on the way {min_speed:.4f}")
            break
        i += 1
