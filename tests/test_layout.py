"""The package's structure, checked as a newcomer would read it: each stage in its own
module or package, imports flowing one way (no cycle between modules, counting the imports
inside functions too), no private name taken from outside its own package, and the
renderer working without numba."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import vecblend

PACKAGE = Path(vecblend.__file__).resolve().parent


def _modules() -> dict[str, Path]:
    out = {}
    for p in sorted(PACKAGE.rglob("*.py")):
        parts = p.relative_to(PACKAGE.parent).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


def _package_of(module: str, path: Path) -> str:
    return module if path.name == "__init__.py" else module.rpartition(".")[0]


def _imports(module: str, path: Path) -> list[tuple[str, list[str], int]]:
    """(imported module, names taken from it, line) for every import in the file."""
    pkg = _package_of(module, path)
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(a.name, [], node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            out.append((target, [a.name for a in node.names], node.lineno))
    return out


def _graph() -> dict[str, set[str]]:
    mods = _modules()
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, path in mods.items():
        for target, names, _line in _imports(m, path):
            for name in names or [""]:
                # "from . import x" names a submodule; otherwise the module itself
                sub = f"{target}.{name}" if name and f"{target}.{name}" in mods else target
                if sub in mods and sub != m and not (m.startswith(sub + ".") and path.name != "__init__.py"):
                    graph[m].add(sub)
    return graph


def test_no_import_cycles() -> None:
    graph = _graph()
    # a package's __init__ importing its own modules is how it exposes them, not a cycle
    for m in graph:
        graph[m] = {t for t in graph[m] if not t.startswith(m + ".")}
    state: dict[str, int] = {}
    cycle: list[str] = []

    def visit(m: str, stack: list[str]) -> bool:
        state[m] = 1
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                cycle.extend(stack[stack.index(t):] + [m, t] if t in stack else [m, t])
                return True
            if t not in state and visit(t, stack + [m]):
                return True
        state[m] = 2
        return False

    for m in sorted(graph):
        if m not in state and visit(m, []):
            break
    assert not cycle, "import cycle: " + " -> ".join(cycle)


def test_no_private_name_crosses_a_package() -> None:
    mods = _modules()
    bad = []
    for m, path in mods.items():
        pkg = _package_of(m, path)
        for target, names, line in _imports(m, path):
            if not target.startswith("vecblend"):
                continue
            tpath = mods.get(target)
            tpkg = _package_of(target, tpath) if tpath else target.rpartition(".")[0]
            private = [n for n in names if n.startswith("_") and not n.startswith("__")]
            private += [part for part in target.split(".") if part.startswith("_") and not part.startswith("__")]
            if private and tpkg != pkg and target != pkg:
                bad.append(f"{path.relative_to(PACKAGE.parent)}:{line} takes {', '.join(private)} from {target}")
    assert not bad, "\n".join(bad)


def test_the_stages_are_where_the_readme_says() -> None:
    for stage in ("svg/read.py", "svg/write.py", "geometry/polygon.py", "correspondence/pairing.py",
                  "correspondence/result.py", "morph/plan.py", "morph/sample.py", "morph/transfer.py",
                  "interpolate/paths.py", "render/raster.py", "render/animation.py", "render/containers.py"):
        assert (PACKAGE / stage).is_file(), stage


def test_rendering_never_imports_numba(tmp_path) -> None:
    """Reading, rendering and writing a drawing (and ``vecblend render``) never load numba:
    only correspondence and morphing need the kernels."""
    svg = tmp_path / "a.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg" width="20" height="20"><circle cx="10" cy="10" r="8"/></svg>')
    code = ("import sys, vecblend\n"
            "from vecblend.cli import main\n"
            f"d = vecblend.read_svg({str(svg)!r})\n"
            "vecblend.render_png(d, 32); vecblend.to_svg(d)\n"
            f"assert main(['render', {str(svg)!r}, '-o', {str(tmp_path / 'a.png')!r}]) == 0\n"
            "assert 'numba' not in sys.modules, 'numba was imported'\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_readme_python_example_runs(tmp_path, monkeypatch) -> None:
    """The README's first Python example, as a user would paste it (from the checkout)."""
    import re

    root = PACKAGE.parent
    readme = (root / "README.md").read_text()
    block = re.findall(r"```python\n(.*?)```", readme, re.S)[0]
    monkeypatch.chdir(root)
    exec(compile(block, "README.md", "exec"), {})
