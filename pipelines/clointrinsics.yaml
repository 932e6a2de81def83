# The paper's setting (CloIntrinsics training set): 5000 ray-traced images at 1024 x 1024,
# a hemisphere light plus 10-20 point lights on the upper hemisphere with random intensity.
run:
  seed: 2021
  n: 5000
  shard_size: 32
  # 16 textures/lights/cameras per simulated drape (313 drapes for 5000 images): a drape costs
  # 10-30 s of cloth sim on the CPUs Cycles uses; at 16 it is < 10 % of a drape's render time
  # (benchmarks/render_throughput.py)
  renders_per_drape: 16
  # Shares of DRAPES (not images) per split: every render of a drape gets its drape's split, in
  # the sample JSON and index.json ("split"); train.fit reads train by default (docs/training.md
  # "Splits"). 313 drapes: ~16 val and ~16 test drapes, ~250 images each. Not in the run id.
  split: {train: 0.9, val: 0.05, test: 0.05}
render:
  resolution: 1024
  # 64 spp + denoised shading (cloth_render/dataset/denoise.py): in benchmarks/render_quality.py
  # (docs/render_quality/, 8 of these scenes at 512², 1024-spp reference) its shading PSNR is
  # above plain 512 spp at 7.7x the images/hour, its label noise 3x below plain at equal time.
  # The stored image is albedo x denoised shading (exact by construction). Plain: denoise: none,
  # samples: 512.
  samples: 64
  max_bounces: 6
  diffuse_bounces: 6
  precision: half
  compression: zip
  denoise: shading
lighting:
  n_point_lights: [10, 20]
  point_power_w: [20, 300]
  hemisphere_strength: [0.1, 1.0]
camera:
  azimuth_deg: [-75, 75]
  elevation_deg: [-5, 25]
  focal_mm: [35, 85]
textures:
  single_colour_fraction: 0.2
stitching:
  # visible thread beside seams and along hems on 80 % of garments, a quarter of them in a
  # contrasting colour (cloth_render/scene/stitching.py; docs/garments.md "Stitching")
  probability: 0.8
drape:
  # a third of the old cost (40 settle frames, 5 solver and 5 collision steps a frame) on the
  # 48-draw side-by-side run: median 111 -> 36 s an outfit, gates 45/48 both, fold detail kept
  # (docs/drape_profile.md "Side by side")
  settle_frames: 20
  quality_steps: 3
  collision_quality: 2
  transition_frames: 30
  hold_frames: 8
  resolution_m: 0.02
