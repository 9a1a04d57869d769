# SPDX-License-Identifier: BSD-3-Clause
# ompl_portfolio test scene (moveit_msgs/PlanningScene, block style): a table, a rotated box on
# it, an object with its own pose (newer MoveIt), a cone, a mesh, a plane and a removal.
name: block_scene
robot_model_name: panda
is_diff: false
robot_state:
  joint_state:
    header:
      frame_id: panda_link0
    name: [panda_joint1, panda_joint2, panda_finger_joint1]
    position: [0.1, -0.5, 0.04]
  multi_dof_joint_state:
    joint_names: []
    transforms: []
world:
  collision_objects:
    - id: table
      header:
        frame_id: panda_link0
      primitives:
        - type: box
          dimensions: [1.0, 1.2, 0.04]
      primitive_poses:
        - position: [0.6, 0.0, 0.3]
          orientation: [0, 0, 0, 1]
      operation: 0
    - id: rotated_box
      primitives:
        - type: 1
          dimensions: [0.1, 0.2, 0.3]
      primitive_poses:
        - position: {x: 0.5, y: 0.2, z: 0.47}
          orientation: {x: 0.0, y: 0.0, z: 0.7071067811865476, w: 0.7071067811865476}
    - id: posed_can
      pose:
        position: [1.0, 0.0, 0.0]
        orientation: [0, 0, 1, 0]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
        - type: sphere
          dimensions: [0.05]
      primitive_poses:
        - position: [0.1, 0.0, 0.4]
        - position: [0.0, 0.0, 0.6]
          orientation: [0, 0, 0, 1]
      operation: ADD
    - id: funnel
      primitives:
        - type: CONE
          dimensions: [0.2, 0.05]
      primitive_poses:
        - position: [0.3, -0.3, 0.42]
    - id: wedge
      meshes:
        - vertices:
            - [0, 0, 0]
            - {x: 0.1, y: 0, z: 0}
            - [0, 0.1, 0]
            - [0, 0, 0.1]
          triangles:
            - vertex_indices: [0, 1, 2]
            - vertex_indices: [0, 1, 3]
            - {vertex_indices: [0, 2, 3]}
            - [1, 2, 3]
      mesh_poses:
        - position: [0.4, 0.4, 0.32]
    - id: floor
      planes:
        - coef: [0, 0, 1, 0]
      plane_poses:
        - position: [0, 0, 0]
    - id: old_object
      operation: 1
allowed_collision_matrix:
  entry_names: [panda_hand, table, rotated_box]
  entry_values:
    - enabled: [false, true, false]
    - enabled: [true, false, false]
    - enabled: [false, false, false]
  default_entry_names: []
  default_entry_values: []
color_scheme: dark
