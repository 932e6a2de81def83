"""Loaders: shard/cache streams with identity-keeping crops, {I_real}/{S_real} folder sets,
image files, renderer-free stand-in shards for tests and benchmarks."""
