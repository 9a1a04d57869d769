# SPDX-License-Identifier: BSD-3-Clause
# Example moveit_msgs/PlanningScene for data/robots/panda (written for ompl_portfolio): a table in
# front of the arm with two boxes on it. Read by robot::readPlanningSceneYaml.
name: panda_table_two_boxes
robot_model_name: panda_arm
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]
world:
  collision_objects:
    - id: table
      header: {frame_id: panda_link0}
      pose:
        position: [0.65, 0.0, 0.0]
        orientation: [0, 0, 0, 1]
      primitives:
        - {type: box, dimensions: [0.6, 1.2, 0.04]}   # top, its surface at z = 0.2
        - {type: box, dimensions: [0.05, 0.05, 0.18]}  # two of the legs, under the far edge
        - {type: box, dimensions: [0.05, 0.05, 0.18]}
      primitive_poses:
        - {position: [0.0, 0.0, 0.18], orientation: [0, 0, 0, 1]}
        - {position: [0.25, 0.55, 0.09], orientation: [0, 0, 0, 1]}
        - {position: [0.25, -0.55, 0.09], orientation: [0, 0, 0, 1]}
      operation: ADD
    - id: box_left
      header: {frame_id: panda_link0}
      primitives:
        - {type: box, dimensions: [0.1, 0.1, 0.2]}
      primitive_poses:
        - {position: [0.55, 0.3, 0.3], orientation: [0, 0, 0.3826834, 0.9238795]}  # yaw 45 deg
      operation: ADD
    - id: box_right
      header: {frame_id: panda_link0}
      primitives:
        - {type: box, dimensions: [0.15, 0.1, 0.12]}
      primitive_poses:
        - {position: [0.5, -0.3, 0.26], orientation: [0, 0, 0, 1]}
      operation: ADD
