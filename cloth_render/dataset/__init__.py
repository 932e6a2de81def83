"""The on-disk dataset contract that train/ reads: pass table, EXR codec, the identity check,
atomic WebDataset shards + index, and the tools over them (validate, preview)."""
