import pytest

# Under CI (CI=true: .ci/run) a skip for a missing declared dependency fails (tests/helpers/ci_skips.py).
from tests.helpers.ci_skips import pytest_make_collect_report, pytest_runtest_makereport  # noqa: F401


@pytest.fixture(scope="session")
def reference_run(tmp_path_factory):
    """An uninterrupted 4-sample run (2 drapes x 2 renders, 2 shards) and its drape cache.

    Later runs that share the cache only render, so fault and resume tests stay quick.
    """
    pytest.importorskip("bpy")
    from tests.helpers.generate_helpers import generate

    base = tmp_path_factory.mktemp("reference")
    r = generate(base / "out", 4, cache=base / "cache")
    assert r.returncode == 0, r.stdout + r.stderr
    return base / "out", base / "cache"


@pytest.fixture(scope="session")
def smoke_setup():
    """The smoke pipeline's config and its loaded libraries (pure data, no Blender)."""
    from cloth_render import config
    from cloth_render.sample.spec import Libraries

    cfg = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml")
    return cfg, Libraries.load(cfg)
