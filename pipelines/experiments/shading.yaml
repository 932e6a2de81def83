# The shading half of the proof (issue "The shading half of the proof"): ClothInNet trained on the
# main job's own labels. `python -m train.experiment shading --out ~/cloth-runs/shading`
#
# Renders: the main config as it is (pipelines/clointrinsics.yaml: 64 spp, render.denoise: shading,
# stitching on, the full 17-type wardrobe), 16 renders per drape as the main job, at 256².
#   train 768 (48 drapes), val 128 (8), test 128 (8): 64 drapes, 1024 renders, no drape in two
#   splits (render:disjoint checks it). On 2 cores the cloth simulation still sets the pace: ~40-60 s
#   a drape at the main config's drape settings (docs/drape_profile.md), so ~1 h of drapes plus
#   ~1 h of Cycles; every split resumes.
# Training settings are chosen on the real validation photos (0451-0500), never on the test photos.
render:
  config: pipelines/clointrinsics.yaml
  resolution: 256
  samples: 64
  renders_per_drape: 16
  shard_size: 32
  set: []
  splits:
    train: {n: 768, seed: 1101}
    val: {n: 128, seed: 2202}
    test: {n: 128, seed: 3303}
# Garment scale: in the first 256² renders of this run garments are 78-93 px (inner layer) and
# 192-221 px (outer layer) tall; in the validation photos at 256 px (longer side) the median garment
# is 75 px (tops 80, trousers 81, dresses 112). A 192² cache brings the renders to ~0.75 of that,
# close to the photo scale; the published 80² cache had them at a third.
cache_size: 192
real:
  source: ccp:../shared/data/ccp
  labels: train/realdata/labels/ccp_single_colour.csv
  train_photos: 0001-0450
  val_photos: 0451-0500
  test_photos: 0501-0700
train:
  models: [unet-clo, unet-clo-ad, clothinnet]
  steps: 800
  threads: 2
  keep_every: 100        # validation curves (the curves stage): the length is read off them
  # Recipe changes, each trained like ClothInNet with one setting changed and scored beside it on
  # the validation photos (select:variants); kept only where validation F_S rises (docs/results.md):
  variants:
    clothinnet-sreal-bright:   # {S_real} without its darkest half (mean Y < 0.03: shading under JPEG noise)
      model: clothinnet
      set: [data.real_shading_min_luminance=0.03]
    clothinnet-ad03:           # adversarial weight x3 (the paper's 0.1 is for 80 epochs at 256²)
      model: clothinnet
      set: [loss.lambda_ad=0.3]
    clothinnet-grad03:         # gradient constraint x3
      model: clothinnet
      set: [loss.lambda_grad=0.3]
  set:
    - data.size=128
    - data.batch_size=8
    - data.workers=0
    - data.real_workers=0
    - data.shuffle_buffer=64
    - model.width=16
    - model.max_width=256
    - model.disc_width=32
    - optim.epochs=1000
    - run.log_every=10
    - run.image_every=250
    - run.ckpt_every=250
evaluate:
  baselines: [retinex, retinex-color, image-as-R, grey-as-S]
  mit: ../shared/data/mit_intrinsic
  max_side: null
  max_side_candidates: [128, 256, 384, 512]
  validation_tables: false
  limit: null
report:
  qualitative: 6
