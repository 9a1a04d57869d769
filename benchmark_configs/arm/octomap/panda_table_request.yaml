# SPDX-License-Identifier: BSD-3-Clause
# moveit_msgs/MotionPlanRequest for moveit_panda_octomap.cfg (written for ompl_portfolio): the start
# of data/moveit/panda_table_request.yaml, and a goal with the hand reaching out to the right over
# the table. That request's own goal puts panda_link6 about a centimetre from the right box: against
# the true boxes it is free, against the 2 cm octree (occupied voxels reach up to a voxel beyond a
# surface, docs/results/sensing.md) it collides.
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
      - {joint_name: panda_joint1, position: -0.7}
      - {joint_name: panda_joint2, position: 0.3}
      - {joint_name: panda_joint3, position: 0.0}
      - {joint_name: panda_joint4, position: -1.3}
      - {joint_name: panda_joint5, position: 0.0}
      - {joint_name: panda_joint6, position: 1.6}
      - {joint_name: panda_joint7, position: 0.785398}
