name: acm_and_frames
world:
  collision_objects:
    - id: cup
      header: {frame_id: panda_link8, stamp: {secs: 0, nsecs: 0}}
      primitives: [{type: cylinder, dimensions: [0.1, 0.03]}]
      primitive_poses: [{position: [0, 0, 0.1], orientation: [0, 0, 0, 1]}]
    - id: tray
      header: {frame_id: panda_link0}
      meshes:
        - vertices: [[0, 0, 0], [0.2, 0, 0], [0, 0.2, 0], [0, 0, 0.2]]
          triangles: [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
      mesh_poses: [{position: [0.5, 0, 0.2], orientation: [0, 0, 0, 1]}]
allowed_collision_matrix:
  entry_names: [panda_link8, cup]
  entry_values:
    - enabled: [false, true]
    - enabled: [true, false]
  default_entry_names: [tray]
  default_entry_values: [true]
