# The paper's Table 1 at CPU scale: `python -m train.experiment table1 --out runs/table1`
# (docs/results.md). Every stage is resumable and skipped when its outputs exist.
#
# Default scale: <= 2.5 h of wall time on a 2-core CPU (measured stage times in docs/results.md).
#   renders  416 at 256² / 32 spp (train 320, val 32, test 64; 8 renders per drape -> 52 drapes):
#            ~3 s an image; 256² leaves a 144² cache with 2x supersampling for 128² crops
#   training 128² crops, batch 8, a 2.6 M-parameter generator (width 16: fp16 weights ~5 MB),
#            the same step budget and seed for all three models
#   real     CCP photos 0001-0450 give {I_real} / {S_real}, 0451-0500 the validation photos,
#            0501-0700 the weakly annotated real test set: no photo on two sides
# `--paper` applies the `paper:` overrides below: the paper's 5000 renders at 1024², 256² training,
# 80 epochs, the full-width generator - for a GPU machine or a cluster.
render:
  config: pipelines/clointrinsics.yaml
  resolution: 256
  samples: 32
  renders_per_drape: 8
  shard_size: 32
  splits:
    train: {n: 320, seed: 101}
    val: {n: 32, seed: 202}
    test: {n: 64, seed: 303}
cache_size: 144
real:
  source: ccp:../shared/data/ccp
  labels: train/realdata/labels/ccp_single_colour.csv
  train_photos: 0001-0450
  val_photos: 0451-0500
  test_photos: 0501-0700
train:
  models: [unet-clo, unet-clo-ad, clothinnet]
  steps: 1500
  threads: 2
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
  max_side: 512          # models run at most at this size on real photos (trained at 128²)
  limit: null            # score only the first N images of each test set (null: all)
report:
  qualitative: 6         # real test photos in the qualitative figure
paper:
  - render.resolution=1024
  - render.samples=512
  - render.renders_per_drape=16
  - render.splits.train.n=5000
  - render.splits.val.n=250
  - render.splits.test.n=500
  - cache_size=288
  - train.steps=50000
  - train.threads=0
  - train.set=[data.size=256, data.workers=4, data.real_workers=1, data.shuffle_buffer=256, optim.epochs=80, run.log_every=20, run.image_every=500, run.ckpt_every=1000]
  - evaluate.max_side=1024
