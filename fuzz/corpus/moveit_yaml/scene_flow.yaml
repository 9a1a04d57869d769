# SPDX-License-Identifier: BSD-3-Clause
# The same scene as scene_block.yaml in flow style with keys in another order.
{allowed_collision_matrix: {entry_values: [[false, true, false], [true, false, false], [false, false, false]],
  entry_names: [panda_hand, table, rotated_box]},
 world: {collision_objects: [
   {operation: 0, primitive_poses: [{orientation: {w: 1, x: 0, y: 0, z: 0}, position: {z: 0.3, x: 0.6, y: 0}}],
    primitives: [{dimensions: [1.0, 1.2, 0.04], type: BOX}], id: table},
   {primitive_poses: [{orientation: [0, 0, 0.7071067811865476, 0.7071067811865476], position: [0.5, 0.2, 0.47]}],
    id: rotated_box, primitives: [{type: box, dimensions: [0.1, 0.2, 0.3]}]},
   {primitive_poses: [{position: [0.1, 0, 0.4]}, {position: [0, 0, 0.6]}], pose: {orientation: [0, 0, 1, 0], position: [1, 0, 0]},
    primitives: [{dimensions: [0.12, 0.03], type: 3}, {type: 2, dimensions: [0.05]}], id: posed_can},
   {id: funnel, primitive_poses: [{position: [0.3, -0.3, 0.42]}], primitives: [{type: 4, dimensions: [0.2, 0.05]}]},
   {mesh_poses: [{position: [0.4, 0.4, 0.32]}], id: wedge,
    meshes: [{triangles: [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]],
              vertices: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]}]},
   {id: floor, planes: [{coef: [0, 0, 1, 0]}], plane_poses: [{position: [0, 0, 0]}]},
   {operation: REMOVE, id: old_object}]},
 robot_state: {joint_state: {position: [0.1, -0.5, 0.04], name: [panda_joint1, panda_joint2, panda_finger_joint1]}},
 robot_model_name: panda, name: block_scene, color_scheme: dark}
