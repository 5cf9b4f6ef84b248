"""The README's Python examples as written, in this virtual environment:
"Use it from Python" (Testing/Python/readme_example.py) prints what the
README says it prints, here with pip vtk and with the Debian build's C++
filter, and every python block of the "pip / PyVista" section runs and
prints what the README says it prints."""
import os
import re
import subprocess
import sys

import pytest

from conftest import SYSTEM_PYTHON, build_site_packages
import pip_cases

README = os.path.join(pip_cases.ROOT, "README.md")
EXAMPLE = os.path.join(pip_cases.ROOT, "Testing", "Python", "readme_example.py")


def run(python, script, cwd, env=None):
    result = subprocess.run([python, "-c", script], cwd=cwd, capture_output=True, text=True,
                            timeout=300, env=env)
    assert result.returncode == 0, result.stdout + result.stderr
    return result.stdout


def section(title):
    with open(README, encoding="utf-8") as f:
        text = f.read()
    parts = re.split(r"^## ", text, flags=re.M)
    matching = [p for p in parts if p.startswith(title + "\n")]
    assert matching, "README.md has no section " + title
    return matching[0]


def test_use_it_from_python_prints_what_the_readme_says_with_pip_vtk(tmp_path):
    with open(EXAMPLE) as f:
        example = f.read()
    printed = re.findall(r"```python\n(.*?)```\n+It prints `([^`]*)`", section("Use it from Python"), re.S)
    assert printed and printed[0][0] == example, "the README shows readme_example.py and what it prints"
    ours = run(sys.executable, example, str(tmp_path))
    env = dict(os.environ, PYTHONPATH=build_site_packages())
    env.pop("SURFACEGEODESICS_IMPLEMENTATION", None)
    theirs = run(SYSTEM_PYTHON, example, str(tmp_path), env=env)
    assert ours.strip() == printed[0][1]
    assert theirs.strip() == printed[0][1]
    assert os.path.exists(os.path.join(str(tmp_path), "path.vtp"))


@pytest.mark.parametrize("index", range(3))
def test_pip_section_examples_print_what_the_readme_says(index):
    """Each python block is followed by a line "It prints `...`"."""
    blocks = re.findall(r"```python\n(.*?)```\n+(?:It prints|Prints) `([^`]*)`", section("pip / PyVista"), re.S)
    assert len(blocks) == 3, "expected three python examples with their output in the pip section"
    code, printed = blocks[index]
    assert run(sys.executable, code, pip_cases.ROOT).strip() == printed
