"""`python -m cloth_render.generate`: plan a run, resume it, dispatch shards, summarise. The code is in cloth_render/pipeline/generate.py."""

import sys

from cloth_render.pipeline.generate import main

if __name__ == "__main__":
    sys.exit(main())
