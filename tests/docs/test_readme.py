"""The README's commands and example stay true."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def _opening_commands() -> list[str]:
    block = re.search(r"```sh\n(.*?)```", README, re.S)
    assert block, "README must open with a sh block of commands"
    return [line for line in block.group(1).splitlines() if line.strip()]


def test_readme_when_reading_the_opening_then_two_commands_install_and_run() -> None:
    main_job, tests = _opening_commands()
    assert "pip install" in main_job and "stvm sim" in main_job
    assert "pip install" in tests and "pytest" in tests


def test_readme_when_ci_runs_then_it_runs_the_readme_test_command_verbatim() -> None:
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert _opening_commands()[1] in ci.splitlines()


def test_readme_when_running_the_python_example_then_it_works(monkeypatch) -> None:
    code = re.search(r"```python\n(.*?)```", README, re.S).group(1)
    monkeypatch.chdir(ROOT)
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)  # noqa: S102 - the README's own example
    plc, trace = namespace["plc"], namespace["trace"]
    assert plc.sfc("GraphInst").active_steps == ("STATE0",)
    assert plc.memory["%MF130"] == 42.0
    plc.scan(n=3)
    assert len(trace) == 3 and list(trace["%MW0"]) == [1, 1, 1]  # STATE0's bit in %MW0


def test_readme_when_reading_the_hmi_table_then_it_matches_the_controller_docs() -> None:
    controller = (ROOT / "docs" / "controller.md").read_text(encoding="utf-8")
    table = re.search(r"## HMI fields \(for the README\)\n(.*?)\n## ", controller, re.S).group(1)
    assert table.strip() in README
