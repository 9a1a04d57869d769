# SPDX-License-Identifier: BSD-3-Clause
# Example moveit_msgs/MotionPlanRequest for panda_table_scene.yaml (written for ompl_portfolio):
# from the ready pose to the hand low beside the right box (the boxes block the straight line).
group_name: arm
planner_id: RRTConnect
allowed_planning_time: 10.0
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: -0.6}
      - {joint_name: panda_joint2, position: 0.6}
      - {joint_name: panda_joint3, position: 0.0}
      - {joint_name: panda_joint4, position: -1.6}
      - {joint_name: panda_joint5, position: 0.0}
      - {joint_name: panda_joint6, position: 2.4}
      - {joint_name: panda_joint7, position: 0.785398}
