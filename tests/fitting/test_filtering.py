"""Expert-consistency filter: median at / just above / just below 0, regimes, report, CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from specloco._io import sha256_file
from specloco.cli import main
from specloco.data import content_sha256
from specloco.fitting import FilterConfig, FitConfig, FitError, filter_spec_set, fit_spec_set, render_report
from specloco.stl import save_spec_set
from specloco.stl.errors import SpecSetError
from specloco.stl.specset import load_spec_set, spec_set_from_dict
from synthetic_datasets import TWO_REGIME_SPEC_SET


def _set(specs, horizon=0, setting="mg"):
    return spec_set_from_dict({"name": "t", "setting": setting, "horizon": horizon, "specs": specs})


def _ceiling(name="c", value=1.0, mode=None):
    return {"name": name, "group": "safety", "mode": mode, "formula": "G[0,H](x <= p)", "params": {"p": value}}


def _x(values, repeat=1):
    """[1, T] trace: the values repeated."""
    return np.asarray([list(values) * repeat], np.float32)


@pytest.mark.parametrize(
    "middle, ge0, gt0",
    [
        (0.75, True, True),    # robustness 0.5, 0.25, -0.5 -> median 0.25 (just above 0)
        (1.0, True, False),    # 0.5, 0, -0.5 -> median exactly 0: kept by ge0 only
        (1.25, False, False),  # 0.5, -0.25, -0.5 -> median -0.25 (just below 0)
    ],
)
def test_median_rule_at_and_around_zero(make_dataset, middle, ge0, gt0):
    ds = make_dataset({"trot": {"x": _x([0.5, middle, 1.5], repeat=3)}})
    for rule, expected in (("ge0", ge0), ("gt0", gt0)):
        res = filter_spec_set(_set([_ceiling()]), ds, FilterConfig(rule=rule, warmup=0))
        (st,) = res.stats
        assert st.kept is expected, (rule, middle)
        assert st.median == pytest.approx(1.0 - middle)
        assert res.spec_set.spec("c").status == ("active" if expected else "dropped")


def test_statistics_q05_and_satisfaction(make_dataset):
    # x = 0..99 against p = 89.5 -> robustness 89.5 - x = 89.5 .. -9.5
    ds = make_dataset({"trot": {"x": np.arange(100, dtype=np.float32)[None]}})
    res = filter_spec_set(_set([_ceiling(value=89.5)]), ds, FilterConfig(warmup=0))
    (st,) = res.stats
    assert st.samples == 100
    assert st.median == pytest.approx(40.0)       # 89.5 - 49.5
    assert st.q05 == pytest.approx(89.5 - 94.05)  # 5 % quantile of robustness = p - q95(x), q95 = 0.95 * 99
    assert st.satisfaction == pytest.approx(0.90)  # x <= 89 for 90 of 100 steps


def test_window_valid_times_and_done(make_dataset):
    # G[0,2] reads 2 past steps: valid times start at max(warmup 0, lookback 2) = 2.
    x = _x([5.0, 5.0, 0.0, 0.0, 0.0, 5.0, 5.0, 5.0, 5.0])
    done = np.zeros(x.shape, bool)
    done[0, 4] = True  # steps 5.. are after termination
    ds = make_dataset({"trot": {"x": x}}, dones={"trot": done})
    spec = {"name": "w", "group": "safety", "formula": "G[0,2](x <= p)", "params": {"p": 1.0}}
    res = filter_spec_set(_set([spec]), ds, FilterConfig(warmup=0))
    (st,) = res.stats
    # t = 2: window {5, 5, 0} -> -4; t = 3: {5, 0, 0} -> -4; t = 4: {0, 0, 0} -> 1; steps 5.. excluded
    assert st.samples == 3 and st.median == pytest.approx(-4.0) and not st.kept


def test_mode_specific_spec_is_judged_on_its_regime_only(make_dataset):
    ds = make_dataset({"walking_trot": {"x": _x([0.0] * 10)}, "trot": {"x": _x([9.0] * 10)}})
    specs = [_ceiling("walk_only", mode="walking_trot"), _ceiling("shared"), _ceiling("trot_only", mode="trot")]
    res = filter_spec_set(_set(specs), ds, FilterConfig(warmup=0))
    by = {s.name: s for s in res.stats}
    assert by["walk_only"].kept and by["walk_only"].regimes == ("walking_trot",)
    assert not by["trot_only"].kept
    # shared: 10 values of +1 and 10 of -8 -> pooled median (1 + -8) / 2 = -3.5; per regime medians 1 and -8:
    # gait-aware, it stays active in walking_trot only
    assert by["shared"].median == pytest.approx(-3.5)
    assert by["shared"].kept and by["shared"].active_modes == ("walking_trot",)
    assert by["shared"].per_regime["walking_trot"].median == pytest.approx(1.0)
    assert by["shared"].per_regime["trot"].median == pytest.approx(-8.0)


def test_dropped_specs_stay_in_the_output_with_their_statistics(make_dataset, tmp_path):
    ds = make_dataset({"trot": {"x": _x([0.0, 2.0, 2.0])}})
    res = filter_spec_set(_set([_ceiling("good", 3.0), _ceiling("bad", 1.0)]), ds, FilterConfig(warmup=0))
    out = res.spec_set
    assert [s.name for s in out.specs] == ["good", "bad"]
    bad = out.spec("bad")
    assert bad.status == "dropped" and bad.filter["decision"] == "dropped"
    assert bad.filter["median"] == pytest.approx(-1.0) and "dropped: median robustness -1" in bad.filter["reason"]
    assert bad.filter["regimes"]["trot"]["samples"] == 3 and bad.filter["data"] == ds.data_hash
    assert out.spec("good").status == "active"
    assert out.metadata["filter"]["dropped"] == ["bad"]
    # the round trip through YAML keeps the decisions
    save_spec_set(out, tmp_path / "f.yaml")
    again = load_spec_set(tmp_path / "f.yaml")
    assert again.spec("bad").status == "dropped" and [s.name for s in again.active_specs] == ["good"]


def test_report_lists_every_spec_decision_and_regime(make_dataset):
    ds = make_dataset({"walking_trot": {"x": _x([0.0] * 4)}, "trot": {"x": _x([9.0] * 4)}})
    res = filter_spec_set(_set([_ceiling("walk_only", mode="walking_trot"), _ceiling("shared"),
                                _ceiling("trot_only", mode="trot")]), ds, FilterConfig(warmup=0))
    md = render_report(res, ds)
    assert "| `walk_only` | safety | walking_trot | p=1 | — | 4 | 1 |" in md  # a hand-written set: no scale
    assert "**kept**" in md and "**dropped**" in md
    assert "| `shared` | safety | walking_trot | p=1 |" in md  # active in walking_trot only
    assert "## Per regime" in md and "| `shared` | 1 (100 %) | -8 (0 %) ✗ |" in md
    assert "dropped: `trot_only`" in md


def test_unfitted_spec_is_an_error(make_dataset):
    ds = make_dataset({"trot": {"x": _x([0.0] * 4)}})
    spec = {"name": "u", "group": "safety", "formula": "G[0,H](x <= p)", "params": {"p": {"fit": "auto"}}}
    with pytest.raises(FitError, match=r"spec 'u'.*specloco fit"):
        filter_spec_set(_set([spec]), ds, FilterConfig(warmup=0))
    with pytest.raises(FitError, match="unknown filter rule"):
        FilterConfig(rule="median")


def test_nan_robustness_is_reported(make_dataset):
    ds = make_dataset({"trot": {"x": _x([0.0, 1.0]), "y": _x([0.0, 1.0])}})
    spec = {"name": "div", "group": "safety", "formula": "G[0,H](x / y <= p)", "params": {"p": 1.0}}
    with pytest.raises(FitError, match=r"spec 'div'.*NaN/inf.*trajectory 0, step 0"):
        filter_spec_set(_set([spec]), ds, FilterConfig(warmup=0))


# --------------------------------------------------------------------------------------------
# CLI: fit then filter; corrupted data leaves no output.


def test_cli_fit_and_filter(make_dataset, tmp_path, capsys):
    rng = np.random.default_rng(0)
    ds = make_dataset({
        "walking_trot": {"x": rng.normal(0, 1, (3, 80)).astype(np.float32)},
        "trot": {"x": rng.normal(5, 1, (3, 80)).astype(np.float32)},
    })
    spec_file = tmp_path / "s.yaml"
    spec_file.write_text(yaml.safe_dump(TWO_REGIME_SPEC_SET))
    fitted, filtered, report = tmp_path / "fitted.yaml", tmp_path / "filtered.yaml", tmp_path / "r.md"
    assert main(["fit", str(spec_file), "--data", str(ds.path), "--out", str(fitted), "--warmup", "10"]) == 0
    ss = load_spec_set(fitted)
    assert ss.horizon == 3 and all(r.value is not None for s in ss.specs for r in s.params.values())
    code = main(["filter", str(fitted), "--data", str(ds.path), "--out", str(filtered), "--report", str(report),
                 "--warmup", "10"])
    assert code == 0
    out = load_spec_set(filtered)
    assert out.spec("too_strict").status == "dropped" and out.spec("walk_x").status == "active"
    text = report.read_text()
    for name in ("walk_x", "shared_floor", "too_strict"):
        assert f"`{name}`" in text
    assert "kept 2 of 3" in capsys.readouterr().out
    # the statistics as data beside the Markdown: the filtered set's own records, in its order
    doc = json.loads((tmp_path / "r.json").read_text())
    assert doc["format"] == "specloco-filter-report" and doc["setting"] == "mg" and doc["filter"]["horizon"] == 3
    assert [e["name"] for e in doc["specs"]] == ["walk_x", "shared_floor", "too_strict"]
    for e in doc["specs"]:
        spec = out.spec(e["name"])
        assert {k: e[k] for k in spec.filter} == json.loads(json.dumps(dict(spec.filter)))
        assert e["status"] == spec.status and e["scale"] == spec.scale and set(e["params"]) == set(spec.params)
    assert doc["specs"][2]["decision"] == "dropped" and doc["specs"][1]["regimes"].keys() == {"walking_trot", "trot"}


def test_cli_errors_leave_no_output(make_dataset, tmp_path, capsys):
    ds = make_dataset({"trot": {"x": _x([0.0] * 60)}})
    fitted = tmp_path / "fitted.yaml"
    # human-mg needs signals the synthetic data does not have: exit 2, clear message, no file.
    assert main(["fit", "human-mg", "--data", str(ds.path), "--out", str(fitted)]) == 2
    err = capsys.readouterr().err
    assert "unknown signal" in err and "no such signal" in err and not fitted.exists()
    # a dataset folder that does not exist
    assert main(["fit", "human-mg", "--data", str(tmp_path / "nope"), "--out", str(fitted)]) == 2
    assert not fitted.exists()
    # an unfitted spec set in filter: no spec set and no report written
    spec_file = tmp_path / "s.yaml"
    spec_file.write_text(yaml.safe_dump({"name": "u", "setting": "ga", "specs": [
        {"name": "u", "group": "safety", "formula": "G[0,H](x <= p)", "params": {"p": {"fit": "auto"}}}]}))
    out, report = tmp_path / "o.yaml", tmp_path / "o.md"
    assert main(["filter", str(spec_file), "--data", str(ds.path), "--out", str(out), "--report", str(report)]) == 2
    assert not out.exists() and not report.exists() and not (tmp_path / "o.json").exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_skipped_specs_are_dropped_with_the_fitters_reason(make_dataset):
    x = _x([0.0] * 60)
    done = np.zeros(x.shape, bool)
    done[0, 20] = True  # the only bound trajectory dies before the warm-up ends
    ds = make_dataset({"trot": {"x": x}, "bound": {"x": x}}, dones={"bound": done})
    specs = [
        {"name": "bound_x", "group": "pattern", "mode": "bound", "formula": "G[0,H](x <= a)",
         "params": {"a": {"fit": "auto"}}},
        {"name": "shared_x", "group": "safety", "formula": "G[0,H](x <= b)", "params": {"b": {"fit": "auto"}}},
    ]
    with pytest.raises(FitError, match=r"spec 'bound_x': no valid samples.*1 of 1 trajectories end before step 50"):
        fit_spec_set(_set(specs, horizon=2), ds, FitConfig())
    res = fit_spec_set(_set(specs, horizon=2), ds, FitConfig(skip_unfittable=True))
    assert res.spec_set.spec("bound_x").params["a"].value is None
    assert "no valid samples" in res.spec_set.spec("bound_x").params["a"].provenance["skipped"]
    assert len(res.warnings) == 1
    # the shared spec is fitted on the regimes that have valid samples only
    assert res.spec_set.spec("shared_x").params["b"].provenance["regimes"] == ["trot"]
    out = filter_spec_set(res.spec_set, ds, FilterConfig())
    by = {s.name: s for s in out.stats}
    assert not by["bound_x"].kept and by["bound_x"].median is None
    assert by["bound_x"].reason.startswith("dropped: not fitted, no valid samples")
    assert by["shared_x"].kept and by["shared_x"].regimes == ("trot",)
    md = render_report(out, ds)
    assert "| `bound_x` | pattern | bound | — | — | 0 | — | — | — | **dropped** | not fitted" in md


@pytest.mark.parametrize("corruption", ["truncate", "nan"])
def test_cli_corrupted_data_is_a_clear_error_without_outputs(make_dataset, tmp_path, capsys, corruption):
    ds = make_dataset({"trot": {"x": _x([0.0] * 60)}})
    file = ds.path / "trot.npz"
    if corruption == "truncate":
        file.write_bytes(file.read_bytes()[:100])
        expected = "trot.npz: cannot be read (truncated"
    else:
        with np.load(file) as z:
            arrays = {k: z[k] for k in z.files}
        arrays["signals/x"] = arrays["signals/x"].copy()
        arrays["signals/x"][0, 7] = np.nan
        with open(file, "wb") as fh:
            np.savez_compressed(fh, **arrays)
        meta = json.loads((ds.path / "meta.json").read_text())
        meta["regimes"]["trot"].update(sha256=sha256_file(file), content_sha256=content_sha256(arrays))
        (ds.path / "meta.json").write_text(json.dumps(meta))
        expected = "signal 'x' has 1 NaN/inf value(s), first at trajectory 0, step 7"
    spec_file = tmp_path / "s.yaml"
    spec_file.write_text(yaml.safe_dump({"name": "u", "setting": "ga", "specs": [
        {"name": "u", "group": "safety", "formula": "G[0,H](x <= p)", "params": {"p": {"fit": "auto"}}}]}))
    out = tmp_path / "fitted.yaml"
    assert main(["fit", str(spec_file), "--data", str(ds.path), "--out", str(out)]) == 2
    assert expected in capsys.readouterr().err
    assert not out.exists()
    report = tmp_path / "r.md"
    assert main(["filter", str(spec_file), "--data", str(ds.path), "--out", str(out), "--report", str(report)]) == 2
    assert expected in capsys.readouterr().err
    assert not out.exists() and not report.exists()


# ------------------------------------------------------------------------------------------
# gait-aware sets: shared specs are judged per regime (issue 13, item 1)


def _floor_spec(name="support", value=2.0):
    return {"name": name, "group": "safety", "mode": None, "formula": "G[0,H](n >= n_min)", "params": {"n_min": value}}


def test_mg_shared_spec_is_inactive_where_its_regime_violates_it(make_dataset):
    # walk and trot keep >= 2 feet down; the bound has flight phases: n = 0,0,2,2,0 -> median -2 at n_min = 2.
    # Pooled (15 samples: ten 2s... ) the median is 0 >= 0 and the old filter kept it in every mode.
    ds = make_dataset({
        "walking_trot": {"n": _x([2, 3, 2, 4, 2])},
        "trot": {"n": _x([2, 2, 2, 2, 2])},
        "bound": {"n": _x([0, 0, 2, 2, 0])},
    })
    res = filter_spec_set(_set([_floor_spec()]), ds, FilterConfig(warmup=0))
    (st,) = res.stats
    assert st.median == 0.0  # pooled: would have kept it everywhere
    assert st.kept and st.active_modes == ("walking_trot", "trot")
    spec = res.spec_set.spec("support")
    assert spec.status == "active" and spec.modes == ("walking_trot", "trot")
    assert "inactive in bound" in st.reason and "median -2 < 0" in st.reason
    report = render_report(res, ds)
    assert "| `support` | safety | walking_trot, trot |" in report
    assert "-2 (40 %) ✗" in report  # bound column: median -2, 2 of 5 steps satisfied


def test_mg_shared_spec_dropped_only_when_no_regime_passes(make_dataset):
    ds = make_dataset({"trot": {"n": _x([0, 1, 0])}, "bound": {"n": _x([0, 0, 1])}})
    (st,) = filter_spec_set(_set([_floor_spec()]), ds, FilterConfig(warmup=0)).stats
    assert not st.kept and st.active_modes is None
    assert st.reason.startswith("dropped: inconsistent with every regime's expert")


def test_ga_shared_spec_stays_pooled(make_dataset):
    ds = make_dataset({"trot": {"n": _x([2, 2, 2, 2, 2])}, "bound": {"n": _x([0, 0, 2, 2, 0])}})
    (st,) = filter_spec_set(_set([_floor_spec()], setting="ga"), ds, FilterConfig(warmup=0)).stats
    assert st.kept and st.active_modes is None  # pooled median 2 - 2 = 0 >= 0, as the paper


def test_active_modes_round_trip_and_are_validated(make_dataset, tmp_path):
    ds = make_dataset({"trot": {"n": _x([2, 2])}, "bound": {"n": _x([0, 0])}})
    res = filter_spec_set(_set([_floor_spec()]), ds, FilterConfig(warmup=0))
    save_spec_set(res.spec_set, tmp_path / "f.yaml")
    assert load_spec_set(tmp_path / "f.yaml").spec("support").active_modes == ("trot",)
    with pytest.raises(SpecSetError, match="active_modes"):
        _set([{**_floor_spec(), "active_modes": ["trot"]}], setting="ga")
    with pytest.raises(SpecSetError, match="active_modes"):
        _set([{**_floor_spec(), "active_modes": ["gallop"]}])


def test_degenerate_spec_is_flagged(make_dataset):
    # the walk never flies: flight <= 0 has robustness exactly 0 at every step -> kept, but it can only penalise
    ds = make_dataset({"walking_trot": {"flight": _x([0, 0, 0, 0])}})
    spec = {"name": "no_flight", "group": "pattern", "mode": "walking_trot", "formula": "G[0,H](flight <= f_max)",
            "params": {"f_max": 0.0}}
    res = filter_spec_set(_set([spec]), ds, FilterConfig(warmup=0))
    (st,) = res.stats
    assert st.kept and st.flags == ("degenerate",)
    assert res.spec_set.spec("no_flight").filter["flags"] == ["degenerate"]
    assert "**kept** (degenerate)" in render_report(res, ds)


def test_the_filter_reports_json_sits_beside_the_markdown_and_is_written_with_it(tmp_path):
    from specloco.fitting.filter_report import json_path, report_data, write_report

    assert json_path(tmp_path / "x.filter-report.md") == tmp_path / "x.filter-report.json"
    assert json_path(tmp_path / "gpt55.H10.filtered.md") == tmp_path / "gpt55.H10.filtered.json"
    assert json_path(tmp_path / "r.json") == tmp_path / "r.json.json"  # never the report itself
    filtered = load_spec_set("human-mg-fitted")
    md, js = write_report(tmp_path / "r.md", "# report\n", filtered)
    assert md.read_text() == "# report\n" and js == tmp_path / "r.json"
    assert json.loads(js.read_text()) == report_data(filtered)
    assert [e["name"] for e in report_data(filtered)["specs"]] == [s.name for s in filtered.specs]
    assert report_data(spec_set_from_dict({"name": "u", "setting": "ga", "specs": [
        {"name": "u", "group": "safety", "formula": "G[0,H](x <= p)", "params": {"p": {"fit": "auto"}}}]}))["specs"] == []
