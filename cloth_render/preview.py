"""`python -m cloth_render.preview`: contact sheets and a dataset card. The code is in
cloth_render/dataset/preview.py; this entry point gives it the texture library for the card."""

import sys

from cloth_render.dataset.preview import main
from cloth_render.textures import load_library

if __name__ == "__main__":
    sys.exit(main(load_textures=load_library))
