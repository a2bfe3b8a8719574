"""report.html (no browser): well-formed, every local reference exists, the tables are there and
sortable; and no report (md or html) names a machine path.

``make_run`` builds a small run folder the way ``specloco run`` lays it out (evaluations with saved
rollouts, a spec set with its filter report, a training run, pipeline.json); the browser test
(test_html_browser.py) reuses it.
"""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlparse

import numpy as np

from specloco.eval import gait_classifier as gc
from specloco.eval import html
from specloco.eval.metrics import EvalResult, RolloutMetrics, RolloutTrace, aggregate_speed
from specloco.eval.report import ReportConfig, build_report
from specloco.eval.rollout import speed_tag

SPEEDS = (0.5, 1.0)
FILTER_REPORT = """# Expert-consistency filter: `fake` (mg)

- Data: `{root}/mg/data` (hash `0123`)
- Kept 1 of 2 specs; dropped `b`

| Spec | Group | Median ρ | Satisfied | Decision | Reason |
|---|---|---:|---:|---|---|
| `a` | safety | 0.05 | 92.3 % | **kept** | median >= 0 |
| `b` | pattern | -0.2 | 10.0 % | **dropped** | median < 0 |
"""


def _eval_dir(d: Path, method: str, *, spec_set: Path | None, horizon: int | None, qpos0: np.ndarray | None) -> Path:
    rolls = [RolloutMetrics(energy=10.0, distance=2.0, cot=1.0 + 0.1 * i, cot_valid=True, survived=True, steps=150,
                            mean_vx=1.0, success=i % 2 == 0) for i in range(4)]
    speeds = tuple(aggregate_speed(vx, rolls, setting="mg") for vx in SPEEDS)
    d.mkdir(parents=True)
    EvalResult(method=method, setting="mg", speeds=speeds, horizon=horizon, spec_set=None if spec_set is None else
               str(spec_set), protocol={"rollouts": 4, "steps": 150, "warmup": 50, "seed": 0},
               meta={"refs": [str(d.parent.parent / "train" / "x")]}).write_json(d / "metrics.json")
    t = 150
    for vx in SPEEDS:
        rob = {"safety/roll": np.sin(np.arange(t) * 0.1), "pattern/duty": np.linspace(-0.2, 0.3, t)} if spec_set else None
        RolloutTrace(torque=np.ones((t, 12)), joint_vel=np.ones((t, 12)), torso_xy=np.c_[np.arange(t) * 0.02 * vx,
                     np.zeros(t)], vx_body=np.full(t, vx), contacts=gc.synthesize_contacts((0, 0.5, 0.5, 0), 0.6, 0.4, t),
                     done=np.zeros(t, bool), robustness=rob).save_npz(d / "traces" / f"{speed_tag(vx)}.npz")
        if qpos0 is not None:
            np.save(d / "traces" / f"{speed_tag(vx)}.qpos.npy", np.tile(qpos0, (40, 1)))
    return d


def make_run(root: Path, *, video: bool = False) -> Path:
    """A run folder under ``root`` and its report (``root/report``); returns report.md's path."""
    qpos0 = None
    if video:
        from specloco.robot.model import load_model

        qpos0 = np.asarray(load_model().qpos0)
    specs = root / "mg" / "specs"
    specs.mkdir(parents=True)
    spec = specs / "gpt55.H10.filtered.yaml"
    spec.write_text("name: fake\nspecs: []\n")
    (specs / "gpt55.H10.filtered.md").write_text(FILTER_REPORT.format(root=root))
    run = root / "mg" / "train" / "gpt55-H10-s0"
    run.mkdir(parents=True)
    (run / "metrics.csv").write_text("step,eval/episode_reward\n0,1.0\n1000,2.0\n2000,3.5\n")
    (run / "config.yaml").write_text(f"train:\n  seed: 0\nreward:\n  ref: stl:{spec}\n  config:\n    horizon: 10\n")
    (root / "pipeline.json").write_text(json.dumps({"out": str(root), "methods": ["gpt55", "oracle"]}, indent=1))
    evals = [_eval_dir(root / "mg" / "eval" / "gpt55-H10", "GPT-MG", spec_set=spec, horizon=10, qpos0=qpos0),
             _eval_dir(root / "mg" / "eval" / "oracle", "Expert Oracle", spec_set=None, horizon=None, qpos0=qpos0)]
    cfg = ReportConfig(title="test run", gait_speeds=SPEEDS, video=video, video_speeds=(1.0,), video_every=4,
                       video_size=(160, 128), notes=(f"`mg/filter` failed: see {specs}/gpt55.H10.filtered.md",),
                       preset_note="Produced by a test.")
    return build_report(evals, root / "report", runs=[run], config=cfg)


class _Collect(HTMLParser):
    """Start tags with their attributes, and checks that every non-void element is closed in order."""

    VOID = {"meta", "img", "br", "hr", "link", "input", "source"}

    def __init__(self):
        super().__init__()
        self.tags: list[tuple[str, dict]] = []
        self.stack: list[str] = []
        self.errors: list[str] = []
        self.ths: list[str] = []
        self._in_th = False

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))
        if tag not in self.VOID:
            self.stack.append(tag)
        self._in_th = tag == "th"
        if self._in_th:
            self.ths.append("")

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes {self.stack[-1] if self.stack else 'nothing'}")
        else:
            self.stack.pop()
        if tag == "th":
            self._in_th = False

    def handle_data(self, data):
        if self._in_th:
            self.ths[-1] += data


def _refs(parser: _Collect) -> list[str]:
    return [a[k] for tag, a in parser.tags for k in ("src", "href") if k in a and a[k]]


def test_report_html_is_well_formed_has_the_tables_and_only_existing_references(tmp_path):
    md = make_run(tmp_path)
    page = md.with_name("report.html")
    text = page.read_text(encoding="utf-8")
    p = _Collect()
    p.feed(text)
    p.close()
    assert not p.errors and p.stack == [], (p.errors, p.stack)
    assert text.startswith("<!DOCTYPE html>") and "<script src" not in text and "<link" not in text
    for ref in _refs(p):
        u = urlparse(ref)
        if u.scheme or ref.startswith("#"):
            assert ref.startswith("#"), f"{ref}: the page must work offline"
            continue
        assert (page.parent / unquote(u.path)).exists(), f"{ref} does not exist"
    tables = [a for tag, a in p.tags if tag == "table"]
    assert len(tables) >= 3 and all(a.get("class") == "sortable" for a in tables)  # results, seeds, gait, filter
    assert {"Method", "vx (m/s)", "CoT ↓", "Survival ↑", "Success ↑", "Gait match ↑", "Decision"} <= set(p.ths)
    srcs = [a["src"] for tag, a in p.tags if tag == "img"]
    assert "plots/cot_vs_speed_mg.png" in srcs and "plots/seeds_vs_speed_mg.png" in srcs
    assert sum(s.startswith("plots/gait_") for s in srcs) == 4
    assert sum(s.startswith("plots/robustness_") for s in srcs) == 2
    assert "plots/training_gpt55-h10-s0.png" in srcs
    assert "<strong>dropped</strong>" in text and "Filter report of GPT-MG" in text  # the spec set's decisions
    assert "<details><summary>mg/train/gpt55-H10-s0/config.yaml</summary>" in text
    assert '<td class="n" data-v="0.5">0.5</td>' in text  # numbers sort by value


def test_no_machine_path_in_any_report(tmp_path):
    md = make_run(tmp_path)
    root = str(tmp_path)
    pkg = str(Path(html.__file__).resolve().parents[2])
    machine = re.compile(r"(?<![\w.])/(?:tmp|home|root|work|usr|opt|var|private|Users)/")
    for f in [md, md.with_name("report.html"), *sorted(md.parent.glob("tables/*"))]:
        text = f.read_text(encoding="utf-8")
        for bad in (root, str(tmp_path.resolve()), pkg):
            assert bad not in text, f"{f.name} names {bad}"
        assert not machine.search(text), f"{f.name}: {machine.search(text).group(0)}... in it"
    text = md.read_text(encoding="utf-8")
    assert "`mg/eval/gpt55-H10`, robustness of `mg/specs/gpt55.H10.filtered.yaml`" in text
    assert "see mg/specs/gpt55.H10.filtered.md" in text  # a note naming a path
    assert "[mg/specs/gpt55.H10.filtered.md](../mg/specs/gpt55.H10.filtered.md)" in text


def test_inline_markdown_and_escaping():
    assert html.inline("a <b> `c<d>` **e** [f](g.md)") == \
        'a &lt;b&gt; <code>c&lt;d&gt;</code> <strong>e</strong> <a href="g.md">f</a>'
    out = html.markdown_blocks("# T\n\n- x\n- y\n\n| a | b |\n|---|--:|\n| u | 1.5 % |\n\ntext\nmore\n")
    assert "<h3>T</h3>" in out and "<ul><li>x</li><li>y</li></ul>" in out and "<p>text more</p>" in out
    assert '<td class="n" data-v="1.5">1.5 %</td>' in out


def test_page_write_is_atomic_and_leaves_no_temp_file(tmp_path):
    page = html.Page("t")
    page.heading("A")
    page.table(html.Table(["x"], [[("1", 1.0)], [("—", float("nan"))]]))
    path = page.write(tmp_path / "r.html")
    assert path.read_text().count("<tr>") == 3 and 'data-v=""' in path.read_text()
    assert [p.name for p in tmp_path.iterdir()] == ["r.html"]
