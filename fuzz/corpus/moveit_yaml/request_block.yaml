# SPDX-License-Identifier: BSD-3-Clause
# ompl_portfolio test request (moveit_msgs/MotionPlanRequest, block style), with an anchor.
group_name: panda_arm
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 5.0
num_planning_attempts: 1
workspace_parameters:
  header: {frame_id: panda_link0}
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: &start [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.035]
goal_constraints:
  - name: goal
    joint_constraints:
      - joint_name: panda_joint1
        position: 1.2
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - {joint_name: panda_joint2, position: -0.3}
      - {joint_name: panda_joint4, position: -2.0}
    position_constraints: []
    orientation_constraints: []
path_constraints:
  name: ""
  joint_constraints: []
max_velocity_scaling_factor: 1.0
trajectory_constraint: {}
