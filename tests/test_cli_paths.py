"""Every CLI path argument of the wrong kind is one clear line naming the flag and the path, and
nothing is written (docs/errors.md is this table). The checks live in cloth_render/pathargs.py."""

import pytest

from cloth_render.dataset import preview as preview_cli
from cloth_render.dataset import validate as validate_cli
from cloth_render.pipeline import generate as generate_cli
from tests.helpers.foreign_user import locked_down, run_unprivileged
from tests.helpers.generate_helpers import ROOT
from train import evaluate as evaluate_cli
from train import fit as fit_cli
from train import predict as predict_cli
from train import prepare as prepare_cli
from train.realdata import __main__ as realdata_cli

SMOKE = str(ROOT / "pipelines/smoke.yaml")
CLIS = {"generate": generate_cli.main, "validate": validate_cli.main, "preview": preview_cli.main,
        "prepare": prepare_cli.main, "fit": fit_cli.main, "evaluate": evaluate_cli.main,
        "realdata": realdata_cli.main, "predict": predict_cli.main}

# (cli, argv with {file} = an existing file, {dir} = an existing directory, expected message)
CASES = [
    ("generate", ["--config", SMOKE, "--out", "{file}"], "--out {file}: is a file, expected a directory"),
    ("generate", ["--config", SMOKE, "--out", "{file}/run"],
     "--out {file}/run: {file} is a file, so no directory can be made there"),
    ("generate", ["--config", "{dir}", "--out", "{dir}/out"], "--config {dir}: is a directory, expected a file"),
    ("generate", ["--config", "{dir}/none.yaml", "--out", "{dir}/out"], "--config {dir}/none.yaml: does not exist"),
    ("validate", ["{file}"], "DIR {file}: is a file, expected a directory"),
    ("validate", ["{dir}/none"], "DIR {dir}/none: does not exist"),
    ("preview", ["{file}"], "DIR {file}: is a file, expected a directory"),
    ("preview", ["{dir}", "--out", "{file}"], "--out {file}: is a file, expected a directory"),
    ("prepare", ["{dir}", "--size", "32", "--out", "{file}"], "--out {file}: is a file, expected a directory"),
    ("prepare", ["{dir}/none.tar", "--size", "32", "--out", "{dir}/c"], "{dir}/none.tar: shard not found"),
    ("fit", ["--config", "{dir}", "--data", "{dir}"], "--config {dir}: is a directory, expected a file"),
    ("fit", ["--config", "smoke", "--data", "{dir}", "--out", "{file}"],
     "--out {file}: is a file, expected a directory"),
    ("fit", ["--config", "smoke", "--data", "{dir}", "--out", "{dir}/o", "--real-images", "{file}"],
     "--real-images {file}: is a file, expected a directory"),
    ("fit", ["--config", "smoke", "--data", "{dir}", "--out", "{dir}/o", "--resume", "{dir}"],
     "--resume {dir}: is a directory, expected a file"),
    ("evaluate", ["--method", "retinex", "--data", "{file}", "--out", "{dir}/r.json"],
     "--data {file}: is a file, expected a directory"),
    ("evaluate", ["--method", "retinex", "--data", "{dir}", "--out", "{dir}"],
     "--out {dir}: is a directory, expected a file"),
    ("evaluate", ["--method", "clothinnet:{dir}", "--data", "{dir}", "--out", "{dir}/r.json"],
     "--method clothinnet:{dir}: is a directory, expected a file"),
    ("realdata", ["build", "--source", "ccp:{file}", "--out", "{dir}/real"],
     "--source ccp:{file}: is a file, expected a directory"),
    ("realdata", ["build", "--source", "ccp:{dir}", "--out", "{file}"],
     "--out {file}: is a file, expected a directory"),
    ("realdata", ["measure", "--source", "ccp:{dir}", "--labels", "{dir}"],
     "--labels {dir}: is a directory, expected a file"),
    ("predict", ["{dir}", "{file}", "--out", "{dir}/p"], "CHECKPOINT {dir}: is a directory, expected a file"),
    ("predict", ["{file}", "{file}", "--out", "{file}"], "--out {file}: is a file, expected a directory"),
    ("predict", ["{file}", "--model", "{dir}", "--out", "{dir}/p"],
     "--model {dir}: is a directory, expected a file"),
]


def snapshot(root):
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


@pytest.mark.parametrize("cli, argv, message", CASES, ids=[f"{c[0]}:{' '.join(c[1])}" for c in CASES])
def test_wrong_kind_of_path_is_one_line_and_writes_nothing(tmp_path, capsys, cli, argv, message):
    f = tmp_path / "a-file.txt"
    f.write_text("not a directory\n")
    d = tmp_path / "a-dir"
    d.mkdir()
    fill = {"file": str(f), "dir": str(d)}
    before = snapshot(tmp_path)
    rc = CLIS[cli]([a.format(**fill) for a in argv])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and err == [f"error: {message.format(**fill)}"], err
    assert snapshot(tmp_path) == before


@pytest.fixture
def locked(tmp_path):
    paths = locked_down(tmp_path)
    yield paths
    paths.close()


# Run where file permissions bite (a root without capabilities when the tests run as root):
# real EACCES from the kernel, one line each.
FOREIGN = [
    ("cloth_render.generate", ["--config", "{unreadable_file}", "--out", "{root}/out"],
     "--config {unreadable_file}: cannot be read (Permission denied)"),
    ("cloth_render.generate", ["--config", SMOKE, "--out", "{readonly_dir}/out"],
     "--out {readonly_dir}/out: cannot be written (in {readonly_dir}) (Permission denied)"),
    ("cloth_render.validate", ["{unreadable_dir}"], "DIR {unreadable_dir}: cannot be read (Permission denied)"),
    ("cloth_render.validate", ["{readonly_dir}", "--fix"], "DIR {readonly_dir}: cannot be written (Permission denied)"),
    ("cloth_render.preview", ["{root}", "--out", "{readonly_dir}/sheets"],
     "--out {readonly_dir}/sheets: cannot be written (in {readonly_dir}) (Permission denied)"),
    ("train.realdata", ["measure", "--source", "ccp:{root}", "--labels", "{unreadable_file}"],
     "--labels {unreadable_file}: cannot be read (Permission denied)"),
]


@pytest.mark.parametrize("module, argv, message", FOREIGN, ids=[f"{m}:{' '.join(a)}" for m, a, _ in FOREIGN])
def test_unreadable_input_and_read_only_target_are_one_line(locked, module, argv, message):
    fill = {k: str(getattr(locked, k)) for k in ("root", "unreadable_file", "unreadable_dir", "readonly_dir")}
    before = snapshot(locked.root)
    r = run_unprivileged(module, *[a.format(**fill) for a in argv])
    assert r.returncode == 2 and r.stderr.strip().splitlines() == [f"error: {message.format(**fill)}"], r.stderr
    assert snapshot(locked.root) == before
