"""kinegen: generated, verified kinematics and calibration for serial robot arms.

    import kinegen
    arm = kinegen.Robot("ta40")            # compiled-in robot, robot file, or URDF (base=, tip=)
    T = arm.fk([0] * 6)                    # (4, 4); arm.fk(Q) for Q of shape (N, 6) gives (N, 4, 4)
    J = arm.jacobian(Q)                    # (N, 6, 6): linear rows, then angular
    res = kinegen.calibrate(arm, Q, P)     # P: (N, 3) positions or (N, 6) with rotation vectors
    res = kinegen.calibrate_sensor_frames(arm, [(Q1, P1), (Q2, P2)])  # in each tracker's own frame
    m = kinegen.read_measurements(arm, "export.csv", format="tracker.yaml")  # {"Q", "P", sigmas, "notes"}
    res = kinegen.calibrate_tool_points(arm, [m])  # a format of several points per pose (positions): m["points"]
    res = kinegen.calibrate_points(arm, Q, names, distances=[("s0", "s1", 50)])  # no instrument: fixed points
    res = kinegen.calibrate_loop("tree.urdf", "camera_optical_frame", "right_board", "poses.csv")  # a tree's loop
    cv = kinegen.cross_validate_sessions(arm, [(Q1, P1), (Q2, P2), (Q3, P3)])  # each session held out in turn
    res = kinegen.calibrate_tree("tree.urdf", "mocap.csv", format="mocap.yaml", frame="sensor")  # markers on several links

Radians and the robot file's length unit everywhere (docs/python.md).
"""
from ._kinegen import (Calibration, IkSolution, LoopCalibration, Robot, calibrate, calibrate_loop,  # noqa: F401
                       cross_validate_placements, cross_validate_sessions, calibrate_points, calibrate_sensor_frames, calibrate_tool_points, plan_point_poses, plan_poses, read_measurements, robots,
                       simulate, validate, validate_loop, validate_points)
from ._kinegen import calibrate_tree, validate_tree  # noqa: F401

__all__ = ["Calibration", "IkSolution", "LoopCalibration", "Robot", "calibrate", "calibrate_loop", "calibrate_points",
           "cross_validate_placements", "cross_validate_sessions",
           "calibrate_sensor_frames", "calibrate_tool_points", "plan_point_poses", "plan_poses", "read_measurements", "robots", "simulate", "validate",
           "validate_loop", "validate_points", "calibrate_tree", "validate_tree"]
