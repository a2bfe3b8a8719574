"""The package's layering: no import cycle between specloco's top-level parts, the layers import only
downwards (stl -> env -> rewards -> train -> eval -> pipeline), no stage reads another stage's Markdown,
and the signal catalogue and the STL parser/spec sets import without JAX."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
import textwrap
from collections import defaultdict
from pathlib import Path

import specloco

SRC = Path(specloco.__file__).resolve().parent
ROOT = "specloco"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(SRC.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _part(module: str) -> str:
    """The top-level part a module belongs to: ``specloco.env.joystick`` -> ``env``; the package's own
    ``__init__`` is ``specloco``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ROOT


def _targets(node: ast.AST, module: str, is_package: bool) -> list[str]:
    """Absolute specloco modules named by one import statement (relative imports resolved)."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names if a.name.split(".")[0] == ROOT]
    assert isinstance(node, ast.ImportFrom)
    base = node.module or ""
    if node.level:
        package = module.split(".") if is_package else module.split(".")[:-1]
        anchor = package[: len(package) - (node.level - 1)]
        base = ".".join(anchor + ([base] if base else []))
    if base.split(".")[0] != ROOT:
        return []
    # ``from specloco import env`` names a part; ``from specloco import __version__`` the package itself
    return [f"{base}.{a.name}" for a in node.names] if base == ROOT else [base]


def import_edges():
    """``(path, module, target module, line)`` of every specloco import statement (any nesting level:
    module top, functions, ``TYPE_CHECKING`` blocks)."""
    for path in sorted(SRC.rglob("*.py")):
        module = _module_name(path)
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                for target in _targets(node, module, path.name == "__init__.py"):
                    yield path, module, target, node.lineno


def import_graph() -> dict[str, dict[str, list[str]]]:
    """part -> imported part -> ``file:line`` of every import statement making that edge."""
    parts = {p.stem if p.is_file() else p.name for p in SRC.iterdir()
             if (p.suffix == ".py" or (p / "__init__.py").is_file()) and p.name != "__init__.py"}
    graph: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    for path, module, target, line in import_edges():
        src_part, dst = _part(module), _part(target)
        if target.count(".") == 1 and dst not in parts:
            dst = ROOT  # a name defined in specloco/__init__.py
        if dst != src_part:
            graph[src_part][dst].append(f"{path.relative_to(SRC.parent)}:{line}")
    return graph


def find_cycle(graph: dict[str, dict[str, list[str]]], within: set[str] | None = None) -> list[str] | None:
    """One cycle ``[a, b, ..., a]`` of the graph (restricted to the nodes ``within``), or None."""
    nodes = set(graph) | {m for ms in graph.values() for m in ms}
    nodes = nodes if within is None else nodes & within
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in sorted(set(graph.get(n, {})) & nodes):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(nodes):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def tangles(graph: dict[str, dict[str, list[str]]]) -> list[set[str]]:
    """The groups of parts that import each other (strongly connected components of 2 or more)."""
    nodes = sorted(set(graph) | {m for ms in graph.values() for m in ms})
    reach = {n: _reachable(graph, n) for n in nodes}
    groups: list[set[str]] = []
    for n in nodes:
        group = {m for m in reach[n] if n in reach[m]} | {n}
        if len(group) > 1 and group not in groups:
            groups.append(group)
    return groups


def _reachable(graph: dict[str, dict[str, list[str]]], start: str) -> set[str]:
    seen: set[str] = set()
    todo = [start]
    while todo:
        for m in graph.get(todo.pop(), {}):
            if m not in seen:
                seen.add(m)
                todo.append(m)
    return seen


def test_cycle_finder_and_relative_imports():
    g = {"a": {"b": ["x"]}, "b": {"c": ["y"]}, "c": {"a": ["z"]}, "d": {"a": ["w"]}}
    assert find_cycle(g) == ["a", "b", "c", "a"]
    assert tangles(g) == [{"a", "b", "c"}]
    assert find_cycle({"a": {"b": ["x"]}, "b": {}}) is None and tangles({"a": {"b": ["x"]}}) == []
    rel = ast.parse("from ..stl import ast\nfrom . import gaits\nfrom .. import vocab").body
    assert _targets(rel[0], "specloco.env.joystick", False) == ["specloco.stl"]
    assert _targets(rel[1], "specloco.env", True) == ["specloco.env"]
    assert _targets(rel[2], "specloco.env.joystick", False) == ["specloco.vocab"]


def test_no_import_cycle_between_parts():
    graph = import_graph()
    assert graph, "no specloco imports found: the walker is broken"
    report = []
    for group in tangles(graph):
        cycle = find_cycle(graph, group)
        edges = "\n".join(f"    {a} -> {b}: {', '.join(graph[a][b][:3])}" for a, b in zip(cycle, cycle[1:]))
        report.append(f"  {' -> '.join(cycle)} (parts importing each other: {', '.join(sorted(group))})\n{edges}")
    assert not report, "import cycle(s) between specloco's parts:\n" + "\n".join(report)


def module_graph() -> dict[str, dict[str, list[str]]]:
    """module -> imported module -> lines of the imports making that edge; a name imported from a
    package's ``__init__`` counts as that package, and a module's own package (or its ancestors) is not
    an edge (importing a submodule runs its package's ``__init__`` anyway)."""
    modules = {_module_name(p) for p in SRC.rglob("*.py")}
    graph: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    for _, module, target, line in import_edges():
        while target not in modules and "." in target:
            target = target.rsplit(".", 1)[0]
        if target != module and not module.startswith(target + "."):
            graph[module][target].append(str(line))
    return graph


def test_no_import_cycle_between_modules():
    """Inside a part too, modules do not import each other (a deferred import inside a function counts:
    it hides a cycle, it does not remove it)."""
    graph = module_graph()
    assert graph["specloco.campaign.run"], "no module-level imports found: the walker is broken"
    report = []
    for group in tangles(graph):
        cycle = find_cycle(graph, group)
        report.append("  " + " -> ".join(cycle))
    assert not report, "import cycle(s) between specloco's modules:\n" + "\n".join(report)


def test_catalogue_and_stl_import_without_jax():
    code = textwrap.dedent("""
        import sys
        sys.modules["jax"] = None  # any import of jax now raises ImportError
        from specloco import catalog
        from specloco.stl import load_spec_set, parse_formula, validate_spec_set
        import specloco.stl.parse, specloco.stl.specset

        names = catalog.signal_names()
        assert names and names == tuple(catalog.SIGNALS) and "vx" in names, names
        assert catalog.signal_names("window") and catalog.scalar_signal_names()
        validate_spec_set(load_spec_set("human-mg"), catalog.SIGNALS)
        parse_formula("G[0,H](abs(vx - vx_cmd) <= eps)")
        print("ok")
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr


LAYERS = ("stl", "env", "rewards", "train", "eval", "pipeline")
"""The pipeline's layers, lowest first: each imports only the ones before it (docs/architecture.md)."""


def test_layers_import_only_downwards():
    graph = import_graph()
    upward = [f"  {a} -> {b}: {', '.join(graph[a][b][:3])}" for i, a in enumerate(LAYERS) for b in LAYERS[i + 1:]
              if graph.get(a, {}).get(b)]
    assert not upward, "a layer imports one above it (order: " + " -> ".join(LAYERS) + "):\n" + "\n".join(upward)


MARKDOWN_READERS_ALLOWED = ("specloco.eval.report",)
"""Modules that may read Markdown: eval's report writing shows the filter reports it links."""

MARKDOWN_READERS_TO_REPLACE = {
    "specloco.llm.evidence._read_markdown_filter_report": "the fallback for filter reports written before "
                                                          "filtering wrote its statistics as JSON (issue 29 item 4); "
                                                          "read_filter_report reads the JSON beside a newer report",
}
"""Known readers of another stage's Markdown, each with the reason it is still here. The test fails when
one is gone (remove it from this list) or when a new one appears."""

_MARKDOWN_TEXT = re.compile(r"\.md\b")


def _reads_a_file(call: ast.Call) -> bool:
    """``x.read_text()``, ``x.read_bytes()``, ``x.readlines()``, or ``open(...)`` / ``x.open(...)`` not
    for writing."""
    f = call.func
    if isinstance(f, ast.Attribute) and f.attr in ("read_text", "read_bytes", "readlines"):
        return True
    if not ((isinstance(f, ast.Name) and f.id == "open") or (isinstance(f, ast.Attribute) and f.attr == "open")):
        return False
    args = call.args[1:] if isinstance(f, ast.Name) else call.args
    mode = next((kw.value for kw in call.keywords if kw.arg == "mode"), args[0] if args else None)
    return not (isinstance(mode, ast.Constant) and isinstance(mode.value, str) and re.search(r"[wax+]", mode.value))


def markdown_readers(tree: ast.AST, module: str) -> list[str]:
    """``module.function`` of each function that reads a file and names Markdown: a ``.md`` path or a
    Markdown table row (a string starting with ``|``)."""
    found = []
    for fn in ast.walk(tree):
        if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        nodes = list(ast.walk(fn))
        reads = any(isinstance(n, ast.Call) and _reads_a_file(n) for n in nodes)
        names_md = any(isinstance(n, ast.Constant) and isinstance(n.value, str)
                       and (_MARKDOWN_TEXT.search(n.value) or n.value.startswith("|")) for n in nodes)
        if reads and names_md:
            found.append(f"{module}.{fn.name}")
    return found


def test_markdown_reader_finder_fails_on_a_planted_reader():
    planted = ast.parse(textwrap.dedent('''
        def read_summary(run_dir):
            return (run_dir / "filter-report.md").read_text(encoding="utf-8")

        def parse_table(path):
            with open(path, encoding="utf-8") as fh:
                return [ln for ln in fh if ln.startswith("| Spec |")]

        def write_report(out, text):
            (out / "report.md").write_text(text)
            with open(out / "notes.md", "w") as fh:
                fh.write(text)
            with (out / "more.md").open(mode="a") as fh:
                fh.write(text)

        def read_config(path):
            return path.read_text()
    '''))
    assert markdown_readers(planted, "specloco.x") == ["specloco.x.read_summary", "specloco.x.parse_table"]


def test_no_stage_reads_another_stages_markdown():
    """Stages hand each other structured data (YAML, JSON, CSV, npz); Markdown is for people."""
    found = set()
    for path in sorted(SRC.rglob("*.py")):
        module = _module_name(path)
        if module not in MARKDOWN_READERS_ALLOWED:
            found.update(markdown_readers(ast.parse(path.read_text(encoding="utf-8")), module))
    new = sorted(found - set(MARKDOWN_READERS_TO_REPLACE))
    assert not new, ("reads another stage's Markdown (hand the data over as YAML/JSON instead): " + ", ".join(new))
    gone = sorted(set(MARKDOWN_READERS_TO_REPLACE) - found)
    assert not gone, f"no longer reads Markdown, remove from MARKDOWN_READERS_TO_REPLACE: {', '.join(gone)}"
