"""`python -m cloth_render.validate`: check every sample of a dataset, or say which and why. The code is in cloth_render/dataset/validate.py."""

import sys

from cloth_render.dataset.validate import main

if __name__ == "__main__":
    sys.exit(main())
