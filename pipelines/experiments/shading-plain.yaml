# Denoised against plain labels (issue "The shading half of the proof", item 2): the shading
# experiment's training split again, the very same drapes, textures, lights and cameras (same seeds),
# with plain 256-spp labels (render.denoise=none) instead of denoised 64-spp ones; ClothInNet trained
# the same way. Its checkpoint is then scored beside the shading experiment's on the validation photos
# at that experiment's chosen input size. Run it from the shading experiment's checkout, so the drapes
# come from the drape cache:
#   cd ~/cloth-runs/src-shading && PYTHONPATH=$PWD python -m train.experiment \
#       /path/to/pipelines/experiments/shading-plain.yaml --out ~/cloth-runs/shading-plain
# Cost: Cycles at 4x the samples (~2 h on 2 cores for the 768 training renders); val and test are
# one drape each (the comparison is on the real validation photos).
render:
  config: pipelines/clointrinsics.yaml
  resolution: 256
  samples: 256
  renders_per_drape: 16
  shard_size: 32
  set: [render.denoise=none]
  splits:
    train: {n: 768, seed: 1101}
    val: {n: 16, seed: 2202}
    test: {n: 16, seed: 3303}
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
  models: [clothinnet]
  steps: 800
  threads: 2
  keep_every: 100        # validation curves (the curves stage): the length is read off them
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
  baselines: []          # the comparison is model against model
  mit: null
  max_side: null
  max_side_candidates: [128, 256, 384, 512]
  validation_tables: false
  limit: null
report:
  qualitative: 6
