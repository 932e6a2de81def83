"""`python -m cloth_render.preview`: contact sheets and a dataset card. The code is in cloth_render/dataset/preview.py."""

import sys

from cloth_render.dataset.preview import main

if __name__ == "__main__":
    sys.exit(main())
