"""Tables (exact text) and plots (PNG written, non-empty) from small synthetic EvalResults."""

from __future__ import annotations

import csv
import io
import math

import numpy as np
import pytest

from specloco.eval import gait_classifier as gc
from specloco.eval import plots, tables
from specloco.eval.errors import EvalError
from specloco.eval.metrics import EvalResult, SpeedResult

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def sp(cmd, cot, std, surv, succ, match=gc.NO_GAIT, dominant=None, share=math.nan):
    return SpeedResult(cmd_vx=cmd, n_rollouts=20, cot_mean=cot, cot_std=std, n_cot_valid=20, survival_rate=surv,
                       success_rate=succ, vx_mean=cmd, vx_std=0.0, energy_mean=1.0, distance_mean=1.0,
                       steps_mean=500.0, dominant_gait=dominant, gait_share=share, gait_match=match)


def mg_results():
    oracle = EvalResult("Expert Oracle", "mg", (
        sp(0.3, 0.92, 0.02, 1.0, 1.0, gc.MATCH_SUCCESS, gc.WALKING_TROT, 0.9),
        sp(1.9, 1.33, 0.01, 0.95, 0.0, gc.MATCH_NA, gc.BOUND, 0.7)))
    gpt = EvalResult("GPT-MG", "mg", (
        sp(0.3, 1.96, 0.04, 1.0, 1.0, gc.MATCH_SUCCESS, gc.WALKING_TROT, 1.0),
        sp(1.9, math.nan, math.nan, 0.0, 0.0, gc.MATCH_NA)))
    return [oracle, gpt]


def test_speed_table_markdown_exact():
    text = tables.speed_table(mg_results(), "markdown")
    assert text.splitlines() == [
        "| vx (m/s) | CoT ↓ | Survival ↑ | Success ↑ | Gait match ↑ |",
        "|---:|---:|---:|---:|:---|",
        "| **Expert Oracle** | | | | |",
        "| 0.3 | 0.92 ± 0.02 | 100% | 100% | Success |",
        "| 1.9 | 1.33 ± 0.01 | 95% | 0% | NA |",
        "| **GPT-MG** | | | | |",
        "| 0.3 | 1.96 ± 0.04 | 100% | 100% | Success |",
        "| 1.9 | — | 0% | 0% | NA |",
    ]


def test_speed_table_ga_has_no_gait_column_and_optional_dominant():
    ga = [EvalResult("GPT-GA", "ga", (sp(0.3, 1.16, 0.01, 1.0, 1.0, dominant=gc.BOUND, share=0.85),))]
    assert tables.speed_table(ga).splitlines() == [
        "| vx (m/s) | CoT ↓ | Survival ↑ | Success ↑ |",
        "|---:|---:|---:|---:|",
        "| **GPT-GA** | | | |",
        "| 0.3 | 1.16 ± 0.01 | 100% | 100% |",
    ]
    lines = tables.speed_table(ga, dominant_column=True).splitlines()
    assert lines[0] == "| vx (m/s) | CoT ↓ | Survival ↑ | Success ↑ | Dominant gait |"
    assert lines[3] == "| 0.3 | 1.16 ± 0.01 | 100% | 100% | bound (85%) |"


def test_speed_table_latex():
    text = tables.speed_table(mg_results(), "latex", caption="Multi-gait results, 20 rollouts", label="tab:mg")
    lines = text.splitlines()
    assert lines[:7] == [
        r"\begin{table}[t]", r"\centering", r"\caption{Multi-gait results, 20 rollouts}", r"\label{tab:mg}",
        r"\begin{tabular}{c c c c c}", r"\toprule",
        r"$v_x$ (m/s) & CoT $\downarrow$ & Survival $\uparrow$ & Success $\uparrow$ & Gait Match $\uparrow$ \\",
    ]
    assert r"\multicolumn{5}{l}{\textbf{Expert Oracle}} \\" in lines
    assert r"0.3 & $0.92 \pm 0.02$ & $100\%$ & $100\%$ & Success \\" in lines
    assert r"1.9 & — & $0\%$ & $0\%$ & NA \\" in lines
    assert lines[-3:] == [r"\bottomrule", r"\end{tabular}", r"\end{table}"]
    assert text.count(r"\midrule") == 2  # after the header and between the two blocks


def test_speed_table_csv():
    rows = list(csv.DictReader(io.StringIO(tables.speed_table(mg_results(), "csv"))))
    assert len(rows) == 4
    assert rows[0] == {"method": "Expert Oracle", "horizon": "", "setting": "mg", "cmd_vx": "0.3", "cot_mean": "0.92",
                       "cot_std": "0.02", "cot_flagged": "0", "cot_flagged_pct": "0.0", "survival_pct": "100.0", "success_pct": "100.0", "gait_match": "Success",
                       "prescribed_gait": "", "dominant_gait": "walking_trot", "gait_share_pct": "90.0"}
    assert rows[3]["cot_mean"] == "" and rows[3]["gait_match"] == "NA"


def ablation():
    def res(method, w, cots, survs, succs):
        return EvalResult(method, "ga", tuple(sp(v, c, 0.0, s, u) for v, c, s, u in
                                              zip((0.3, 1.0, 2.0), cots, survs, succs)), horizon=w)
    return [res("GPT-GA", 5, (1.0, 1.0, 1.0), (1, 1, 1), (1, 1, 1)),
            res("GPT-GA", 1, (0.9, 1.0, 1.1), (1, 1, 1), (1, 1, 0)),
            res("Qwen-GA", 1, (1.2, 1.1, math.nan), (1, 1, 0), (1, 0, 0))]


def test_horizon_table_markdown_exact():
    assert tables.horizon_table(ablation()).splitlines() == [
        "| Method | H | CoT ↓ | Survival ↑ | Success ↑ |",
        "|:---|---:|---:|---:|---:|",
        # GPT-GA, H=1: CoT (0.9 + 1.0 + 1.1)/3 = 1.00; success 2 of 3 speeds = 66.7 %
        "| GPT-GA | 1 | 1.00 | 100% | 66.7% |",
        "|  | 5 | 1.00 | 100% | 100% |",
        # Qwen-GA: CoT over the two defined speeds (1.2 + 1.1)/2 = 1.15; survival 2/3; success 1/3
        "| Qwen-GA | 1 | 1.15 | 66.7% | 33.3% |",
    ]


def test_horizon_table_latex_and_csv():
    tex = tables.horizon_table(ablation(), "latex").splitlines()
    assert r"\multirow{2}{*}{GPT-GA} & 1 & $1.00$ & $100\%$ & $66.7\%$ \\" in tex
    assert r" & 5 & $1.00$ & $100\%$ & $100\%$ \\" in tex
    rows = list(csv.DictReader(io.StringIO(tables.horizon_table(ablation(), "csv"))))
    assert [(r["method"], r["horizon"]) for r in rows] == [("GPT-GA", "1"), ("GPT-GA", "5"), ("Qwen-GA", "1")]
    assert rows[2]["cot"] == "1.15" and rows[2]["n_speeds"] == "3"


def test_block_names_disambiguate_horizons():
    assert tables.block_names(ablation()) == ["GPT-GA (H=5)", "GPT-GA (H=1)", "Qwen-GA"]


def test_formatting_helpers():
    assert [tables.fmt_speed(v) for v in (0.3, 1.0, 2.1, 0.25)] == ["0.3", "1.0", "2.1", "0.25"]
    assert [tables.fmt_pct(v) for v in (1.0, 0.95, 5 / 9, 0.994, math.nan)] == ["100%", "95%", "55.6%", "99.4%", "—"]
    assert tables.fmt_pct(0.5, latex=True) == r"$50\%$"
    assert tables.latex_escape("a_b & 5%") == r"a\_b \& 5\%"


def test_table_errors():
    with pytest.raises(EvalError, match="format 'html'"):
        tables.speed_table(mg_results(), "html")
    with pytest.raises(EvalError, match="no evaluation results"):
        tables.horizon_table([])


def test_write_tables(tmp_path):
    paths = tables.write_speed_tables(mg_results(), tmp_path, "table2_mg", caption="c")
    assert sorted(p.name for p in paths.values()) == ["table2_mg.csv", "table2_mg.md", "table2_mg.tex"]
    assert r"\caption{c}" in paths["latex"].read_text() and "caption" not in paths["markdown"].read_text()
    wpaths = tables.write_horizon_tables(ablation(), tmp_path, "table3_ga")
    assert wpaths["markdown"].read_text().startswith("| Method | H |")


def assert_png(res):
    assert res.ok, res.message
    data = res.path.read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 1000


def test_result_plots(tmp_path):
    assert_png(plots.plot_cot_vs_speed(mg_results(), tmp_path / "cot.png"))
    assert_png(plots.plot_rates_vs_speed(mg_results(), tmp_path / "rates.png"))
    assert not plots.plot_cot_vs_speed([], tmp_path / "none.png").ok


def test_gait_diagram(tmp_path):
    c = gc.synthesize_contacts((0, 0, 0.4, 0.4), 0.35, 0.3, 200)
    assert_png(plots.plot_gait_diagram(c, tmp_path / "gait.png", title="bound"))
    bad = plots.plot_gait_diagram(np.zeros((5, 3)), tmp_path / "bad.png")
    assert not bad.ok and "[T, 4]" in bad.message and not (tmp_path / "bad.png").exists()


def test_robustness_plot(tmp_path):
    t = np.arange(300) * 0.02
    rob = {"safety/roll": np.sin(t), "track/vx": np.cos(t) - 0.2, "pattern/duty": 0.1 * t}
    assert_png(plots.plot_robustness(rob, tmp_path / "rob.png", done_step=250))
    res = plots.plot_robustness(rob, tmp_path / "rob_track.png", specs=["track/*"])
    assert_png(res)
    assert not plots.plot_robustness({}, tmp_path / "r0.png").ok
    assert "no spec matches" in plots.plot_robustness(rob, tmp_path / "r1.png", specs=["zzz"]).message


def test_training_curves(tmp_path):
    p = tmp_path / "metrics.csv"
    p.write_text("step,eval/episode_reward,stl/track,note\n0,1.0,-0.5,a\n1000,2.0,,b\n2000,3.5,0.2,c\n")
    res = plots.plot_training_curves(p, tmp_path / "train.png")
    assert_png(res)
    assert res.message is None  # the text column 'note' is all NaN and silently skipped
    assert_png(plots.plot_training_curves(p, tmp_path / "train_stl.png", metrics=["stl/*"]))


@pytest.mark.parametrize("content,expect", [
    (None, "does not exist"),
    ("", "is empty"),
    ("step,reward\n", "only a header"),
    ("step,reward\n\n\n", "only a header"),
])
def test_training_curves_without_data(tmp_path, content, expect):
    p = tmp_path / "metrics.csv"
    if content is not None:
        p.write_text(content)
    res = plots.plot_training_curves(p, tmp_path / "train.png")
    assert not res.ok and expect in res.message
    assert not (tmp_path / "train.png").exists()


def test_training_curves_odd_files(tmp_path):
    p = tmp_path / "m.csv"
    p.write_text("reward,loss\n1,2\n3\n")  # no step column, a short row
    res = plots.plot_training_curves(p, tmp_path / "t.png")
    assert_png(res)
    assert "no 'step' column" in res.message
    p.write_text("step,note\n0,abc\n")
    assert "no numeric metric columns" in plots.plot_training_curves(p, tmp_path / "t2.png").message


def flagged_results():
    # 0.5 m/s: 12 of the 20 rollouts with a CoT covered less than half the commanded distance (marked);
    # 1.0 m/s: 10 of 20, not most (unmarked).
    import dataclasses

    return [EvalResult("Standing", "ga", (
        dataclasses.replace(sp(0.5, 3.46, 0.5, 1.0, 0.0), n_cot_flagged=12),
        dataclasses.replace(sp(1.0, 1.48, 0.1, 1.0, 1.0), n_cot_flagged=10)), horizon=5)]


def test_speed_table_marks_a_cot_that_is_not_comparable():
    lines = tables.speed_table(flagged_results()).splitlines()
    assert lines[3] == "| 0.5 | 3.46 ± 0.50† | 100% | 0% |"
    assert lines[4] == "| 1.0 | 1.48 ± 0.10 | 100% | 100% |"
    assert lines[-2:] == ["", tables.COT_FLAG_NOTE]
    assert tables.COT_FLAG_NOTE == ("† the robot covered less than half the commanded distance; its CoT divides "
                                    "by a small distance and is not comparable.")
    tex = tables.speed_table(flagged_results(), "latex").splitlines()
    assert r"0.5 & $3.46 \pm 0.50^{\dagger}$ & $100\%$ & $0\%$ \\" in tex
    assert tex[-2].startswith(r"\par\smallskip{\footnotesize $^{\dagger}$ the robot covered less than half")
    rows = list(csv.DictReader(io.StringIO(tables.speed_table(flagged_results(), "csv"))))
    # 12 / 20 = 60 % flagged: marked; 10 / 20 = 50 %: not.
    assert [(r["cot_flagged"], r["cot_flagged_pct"]) for r in rows] == [("1", "60.0"), ("0", "50.0")]
    # Without a mark there is no note.
    assert tables.COT_FLAG_NOTE not in tables.speed_table(mg_results())
    assert "dagger" not in tables.speed_table(mg_results(), "latex")


def test_horizon_table_marks_an_average_over_a_marked_speed():
    # CoT (3.46 + 1.48) / 2 = 2.47, one of the two speeds marked.
    lines = tables.horizon_table(flagged_results()).splitlines()
    assert lines[2] == "| Standing | 5 | 2.47† | 100% | 50% |"
    assert lines[-1] == tables.COT_FLAG_NOTE
    rows = list(csv.DictReader(io.StringIO(tables.horizon_table(flagged_results(), "csv"))))
    assert rows[0]["cot_flagged_pct"] == "50.0"
    assert tables.COT_FLAG_NOTE not in tables.horizon_table(ablation())


def test_html_tables_mark_and_explain_the_flag():
    from specloco.eval import html

    t = html.speed_table(flagged_results())
    assert t.rows[0][2] == ("3.46 ± 0.50†", 3.46) and t.rows[1][2] == ("1.48 ± 0.10", 1.48)
    assert t.footnote == tables.COT_FLAG_NOTE
    assert html.horizon_table(flagged_results()).footnote == tables.COT_FLAG_NOTE
    assert html.speed_table(mg_results()).footnote is None
    page = html.Page("p")
    page.table(t)
    assert '<p class="note">† the robot covered less than half' in page.render()


def test_report_explains_the_flag(tmp_path):
    from specloco.eval.report import ReportConfig, build_report

    d = tmp_path / "eval"
    d.mkdir()
    flagged_results()[0].write_json(d / "metrics.json")
    md = build_report([d], tmp_path / "report", config=ReportConfig(gait_speeds=(), video=False)).read_text()
    assert "| 0.5 | 3.46 ± 0.50† | 100% | 0% | — |" in md
    assert tables.COT_FLAG_NOTE in md and "net planar displacement" in md
    page = (tmp_path / "report" / "report.html").read_text()
    assert "† the robot covered less than half the commanded distance" in page
