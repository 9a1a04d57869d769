# SPDX-License-Identifier: BSD-3-Clause
# The same request as request_block.yaml in flow style with keys in another order.
{goal_constraints: [{joint_constraints: [{position: 1.2, joint_name: panda_joint1, tolerance_above: 0.001, tolerance_below: 0.001},
   {position: -0.3, joint_name: panda_joint2}, {joint_name: panda_joint4, position: -2.0}]}],
 start_state: {joint_state: {name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1],
   position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.035]}},
 allowed_planning_time: 5, planner_id: RRTConnectkConfigDefault, group_name: panda_arm, trajectory_constraint: {}}
