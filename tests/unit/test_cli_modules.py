"""Every listed subcommand and bench section is a module: a missing one is an import error
when the CLI is built or the section is asked for, never silently left out."""

from __future__ import annotations

import argparse
import ast
import subprocess
import sys

import pytest

from slingdrone_server import cli
from slingdrone_server.cli import bench as bench_cli


@pytest.mark.parametrize("name", cli.SUBCOMMANDS)
def test_every_listed_subcommand_is_built(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_info:
        cli.build_parser().parse_args([name, "--help"])
    assert exit_info.value.code == 0
    assert capsys.readouterr().out.startswith(f"usage: slingdrone {name}")


def test_a_missing_subcommand_module_is_an_import_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(cli, "SUBCOMMANDS", (*cli.SUBCOMMANDS, "no_such_command"))
    with pytest.raises(ModuleNotFoundError, match="no_such_command"):
        cli.build_parser()


def test_a_missing_bench_section_module_is_an_import_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(bench_cli, "SECTIONS", ("no_such_section",))
    args = argparse.Namespace(only=["no_such_section"], json=True, quick=True)
    with pytest.raises(ModuleNotFoundError, match="no_such_section"):
        bench_cli.run(args)


def _run_cli(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)


def test_a_named_subcommand_imports_only_its_own_module() -> None:
    """`slingdrone configs` must not pay for the others' imports (scipy, the recorder: seconds at
    every start); without a name (`--help`) every module is imported, for the help lines."""
    listed = "sorted(m.rsplit('.', 1)[1] for m in sys.modules if m.startswith('slingdrone_server.cli.'))"
    named = _run_cli(f"import sys; from slingdrone_server.cli import main; rc = main(['configs']); print(rc, {listed})")
    assert named.returncode == 0, named.stderr
    assert named.stdout.splitlines()[-1] == "0 ['configs']"
    every = _run_cli(f"import sys; from slingdrone_server.cli import build_parser; build_parser(); print({listed})")
    assert set(cli.SUBCOMMANDS) <= set(ast.literal_eval(every.stdout.strip())), every.stderr


def test_a_reader_that_leaves_early_is_no_traceback() -> None:
    """`slingdrone configs | head -1`: the pipe closes before the output is written."""
    child = subprocess.Popen([sys.executable, "-m", "slingdrone_server", "configs"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert child.stdout is not None and child.stderr is not None
    child.stdout.close()  # before the interpreter has even started: every write meets a closed pipe
    _, err = child.communicate(timeout=60)
    assert child.returncode == 1 and b"Traceback" not in err, err
