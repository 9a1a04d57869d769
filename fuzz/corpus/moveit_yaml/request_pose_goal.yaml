group_name: arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2]
    position: [0.0, -0.785398]
goal_constraints:
  - position_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_link8
        target_point_offset: {x: 0, y: 0, z: 0.1}
        constraint_region:
          primitives: [{type: sphere, dimensions: [0.01]}]
          primitive_poses: [{position: [0.4, 0.1, 0.4], orientation: [0, 0, 0, 1]}]
        weight: 1.0
    orientation_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_link8
        orientation: {x: 1, y: 0, z: 0, w: 0}
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 3.14
        parameterization: 0
        weight: 1.0
