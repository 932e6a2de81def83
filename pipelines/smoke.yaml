# Tiny run for tests and first contact: 96 px, 8 spp, small drapes.
run:
  seed: 7
  n: 8
  shard_size: 4
  renders_per_drape: 4
render:
  resolution: 96
  samples: 8
  max_bounces: 3
  diffuse_bounces: 3
lighting:
  n_point_lights: [10, 20]
stitching:
  probability: 0.8
drape:
  settle_frames: 15
  transition_frames: 10
  hold_frames: 2
  resolution_m: 0.045
