"""Write the MotionBenchMaker-format test folders (table, shelf of cans, cage of bars) for the Panda.

Each folder holds sceneNNNN.yaml (a moveit_msgs/PlanningScene) and requestNNNN.yaml (a
moveit_msgs/MotionPlanRequest with a joint goal), written in MoveIt's own conventions rather than by
harvestbench's exporter: obstacles in the robot's root frame `panda_link0`, an object pose with
primitive poses relative to it, numeric and named primitive types, cylinders as [height, radius],
quaternions, and the finger joints in the start state. Each problem moves the furniture a little
(seeded) and draws a start and a goal that are collision-free with 1-100 mm of clearance on the
shipped Panda's collision meshes with its fingers at the requests' opening (python-fcl, as MoveIt
tests the meshes) and joined by a path that RRT-Connect finds within 10 s on the meshes (so every
problem is known to be solvable; neither draw looks at the fast backend's spheres, whose verdicts
the tests then measure). Run from the repository root: python tests/data/mbm/make_mbm_folders.py
"""

from pathlib import Path

import numpy as np
import yaml

import harvestbench as hb
from harvestbench._moveit import matrix_quaternion

HERE = Path(__file__).parent
PROBLEMS = 20
FINGERS = {"panda_finger_joint1": 0.035, "panda_finger_joint2": 0.035}


def pose_msg(xyz, rpy=(0.0, 0.0, 0.0)):
    T = hb.pose(xyz, rpy)
    x, y, z, w = matrix_quaternion(T[:3, :3])
    return {"position": dict(zip("xyz", map(float, T[:3, 3]))), "orientation": {"x": x, "y": y, "z": z, "w": w}}


def box(size):
    return {"type": 1, "dimensions": [float(v) for v in size]}


def cylinder(height, radius):
    return {"type": "cylinder", "dimensions": [float(height), float(radius)]}


def table(rng):
    x, y = 0.55 + rng.uniform(-0.05, 0.05), rng.uniform(-0.1, 0.1)
    objects = [("table", pose_msg([x, y, 0.0]), [(box([0.6, 1.0, 0.05]), pose_msg([0, 0, 0.2]))])]
    for k in range(3):
        objects.append((f"block{k}", pose_msg([x + rng.uniform(-0.2, 0.2), y + rng.uniform(-0.4, 0.4), 0.225]),
                        [(box(rng.uniform(0.04, 0.12, 3)), pose_msg([0, 0, 0.06], [0, 0, rng.uniform(-1, 1)]))]))
    return objects


def shelf_cans(rng):
    x, y = 0.6 + rng.uniform(-0.04, 0.04), rng.uniform(-0.08, 0.08)
    boards = [(box([0.3, 0.8, 0.02]), pose_msg([0, 0, z])) for z in (0.2, 0.5, 0.8)]
    sides = [(box([0.3, 0.02, 0.8]), pose_msg([0, side * 0.4, 0.5])) for side in (-1, 1)]
    objects = [("shelf", pose_msg([x, y, 0.0]), boards + sides)]
    for k in range(6):
        level = (0.2, 0.5)[k % 2]
        objects.append((f"can{k}", pose_msg([x + rng.uniform(-0.08, 0.08), y + rng.uniform(-0.3, 0.3), level + 0.01]),
                        [(cylinder(0.12, 0.033), pose_msg([0, 0, 0.06]))]))
    return objects


def cage(rng):
    x, y = 0.5 + rng.uniform(-0.04, 0.04), rng.uniform(-0.08, 0.08)
    bars = []
    for cx in (-0.2, 0.2):
        for cy in (-0.25, 0.25):
            bars.append((cylinder(0.7, 0.012), pose_msg([cx, cy, 0.35])))
    for z in (0.1, 0.7):
        bars += [(box([0.4, 0.024, 0.024]), pose_msg([0, cy, z])) for cy in (-0.25, 0.25)]
        bars += [(box([0.024, 0.5, 0.024]), pose_msg([cx, 0, z])) for cx in (-0.2, 0.2)]
    return [("cage", pose_msg([x, y, 0.0], [0, 0, rng.uniform(-0.2, 0.2)]), bars)]


def scene_message(name, objects):
    collision_objects = []
    for oid, origin, prims in objects:
        collision_objects.append({"id": oid, "header": {"frame_id": "panda_link0"}, "pose": origin,
                                  "primitives": [p for p, _ in prims], "primitive_poses": [q for _, q in prims],
                                  "operation": 0})
    return {"name": name, "robot_model_name": "panda", "world": {"collision_objects": collision_objects},
            "is_diff": False}


def postures(checker, robot, rng, count=2):
    out = []
    while len(out) < count:
        q = robot.random_configurations(1, rng)[0]
        if checker.is_valid(q) and 0.001 <= checker.clearance(q) <= 0.1:
            out.append(q)
    return out


def request_message(robot, start, goal):
    names = list(robot.joint_names) + list(FINGERS)
    return {"group_name": "panda_arm", "num_planning_attempts": 1, "allowed_planning_time": 1.0,
            "start_state": {"joint_state": {"name": names, "position": [float(v) for v in start] + list(FINGERS.values())}},
            "goal_constraints": [{"joint_constraints": [
                {"joint_name": n, "position": float(v), "tolerance_above": 0.001, "tolerance_below": 0.001, "weight": 1.0}
                for n, v in zip(robot.joint_names, goal)]}]}


def main() -> None:
    from harvestbench._moveit import read_planning_scene

    robot = hb.load_robot("panda").with_locked_joints(FINGERS)  # the fingers as the requests give them
    for folder, build in (("table", table), ("shelf_cans", shelf_cans), ("cage", cage)):
        out = HERE / folder
        out.mkdir(exist_ok=True)
        rng = np.random.default_rng(len(folder))
        for n in range(1, PROBLEMS + 1):
            scene_path = out / f"scene{n:04d}.yaml"
            scene_path.write_text(yaml.safe_dump(scene_message(f"{folder}{n}", build(rng)), sort_keys=False))
            obstacles, _, _ = read_planning_scene(scene_path, robot)
            checker = hb.CollisionChecker(robot, hb.Scene(obstacles), backend="fcl")
            planner = hb.make_planner("rrt_connect", hb.PlanningContext(robot, hb.Scene(obstacles), backend="fcl"))
            while True:
                start, goal = postures(checker, robot, rng)
                if planner.plan(start, goal, time_limit_s=10.0, seed=n).success:
                    break
            (out / f"request{n:04d}.yaml").write_text(yaml.safe_dump(request_message(robot, start, goal), sort_keys=False))
        print(f"wrote {PROBLEMS} problems to {out}")


if __name__ == "__main__":
    main()
