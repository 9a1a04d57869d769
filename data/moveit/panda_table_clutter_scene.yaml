# SPDX-License-Identifier: BSD-3-Clause
# Example moveit_msgs/PlanningScene for data/robots/panda (written for ompl_portfolio): the table of
# data/moveit/panda_table_scene.yaml on four legs, its two boxes and a can, eight primitives, as
# many as a scene of the arm data set has (6-14), for data/moveit/panda_table_request.yaml.
name: panda_table_clutter
robot_model_name: panda_arm
world:
  collision_objects:
    - id: table
      header: {frame_id: panda_link0}
      pose:
        position: [0.65, 0.0, 0.0]
        orientation: [0, 0, 0, 1]
      primitives:
        - {type: box, dimensions: [0.6, 1.2, 0.04]}   # top, its surface at z = 0.2
        - {type: box, dimensions: [0.05, 0.05, 0.18]}  # the four legs
        - {type: box, dimensions: [0.05, 0.05, 0.18]}
        - {type: box, dimensions: [0.05, 0.05, 0.18]}
        - {type: box, dimensions: [0.05, 0.05, 0.18]}
      primitive_poses:
        - {position: [0.0, 0.0, 0.18], orientation: [0, 0, 0, 1]}
        - {position: [0.25, 0.55, 0.09], orientation: [0, 0, 0, 1]}
        - {position: [0.25, -0.55, 0.09], orientation: [0, 0, 0, 1]}
        - {position: [-0.25, 0.55, 0.09], orientation: [0, 0, 0, 1]}
        - {position: [-0.25, -0.55, 0.09], orientation: [0, 0, 0, 1]}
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
    - id: can
      header: {frame_id: panda_link0}
      primitives:
        - {type: cylinder, dimensions: [0.12, 0.03]}  # height, radius
      primitive_poses:
        - {position: [0.8, 0.05, 0.26], orientation: [0, 0, 0, 1]}
      operation: ADD
