"""Importer of recorded LLM outputs: the paper's two GPT-5.5 files and our own messy variants."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from specloco.catalog import SIGNALS, signal_names
from specloco.llm.errors import ImportFormatError
from specloco.llm.importers import import_llm_output, write_import
from specloco.llm.lenient import LenientParseError, parse_lenient
from specloco.stl import ast, format_formula, load_spec_set, parse_formula, validate_spec_set

SHARED = Path(__file__).resolve().parents[2] / ".." / "shared" / "reference" / "llm-outputs"
PAPER = {"ga": SHARED / "gpt55_gait_agnostic.json", "mg": SHARED / "gpt55_multi_gait.json"}
QWEN_MG = SHARED / "qwen36_multi_gait.json"
needs_shared = pytest.mark.skipif(not SHARED.is_dir(), reason="../shared (paper reference outputs) not present")


@pytest.fixture(scope="module")
def signals():
    return signal_names()


def _by_name(result):
    return {s.name: s for s in result.spec_set.specs}


def _report(result, name):
    return next(p for p in result.report.predicates if p.name == name)


# -- the bundled spec sets ----------------------------------------------------------------------------


@pytest.mark.parametrize("setting", ["ga", "mg"])
def test_bundled_paper_spec_sets_load_and_validate(setting, signals):
    ss = load_spec_set(f"paper-gpt55-{setting}")
    validate_spec_set(ss, signals)
    assert ss.setting == setting and ss.metadata["source"] == "llm-import"
    assert "gpt-5.5" in ss.metadata["model"] and "paper" in ss.metadata["origin"]
    assert all(r.value is None and r.fit == "auto" for s in ss.specs for r in s.params.values())


@needs_shared
@pytest.mark.parametrize("setting", ["ga", "mg"])
def test_reimport_matches_bundled(setting):
    result = import_llm_output(PAPER[setting], setting, name=f"paper-gpt55-{setting}")
    bundled = load_spec_set(f"paper-gpt55-{setting}")
    got = [(s.name, s.group, s.mode, s.formula, sorted(s.params)) for s in result.spec_set.specs]
    want = [(s.name, s.group, s.mode, s.formula, sorted(s.params)) for s in bundled.specs]
    assert got == want
    assert result.spec_set.metadata["source_sha256"] == bundled.metadata["source_sha256"]


def test_bundled_qwen_spec_sets_load_validate_and_are_fitted(signals):
    ss = load_spec_set("paper-qwen36-mg")
    validate_spec_set(ss, signals)
    assert ss.setting == "mg" and ss.metadata["source"] == "llm-import" and "qwen3.6" in ss.metadata["model"]
    assert ss.metadata["import_counts"] == {"mapped": 16, "approximate": 2, "unmapped": 0, "duplicate": 30}
    fitted = load_spec_set("paper-qwen36-mg-fitted")
    assert [s.name for s in fitted.specs] == [s.name for s in ss.specs]
    assert all(r.value is not None for s in fitted.specs for r in s.params.values())
    report = resolve_bundled("paper-qwen36-mg-fitted.filter-report.md").read_text()
    assert "Kept 18 of 18 specs" in report and "fit_bundled.py" in report
    assert "0 not mapped" in resolve_bundled("paper-qwen36-mg.import-report.md").read_text()


def resolve_bundled(name: str) -> Path:
    from specloco.stl import resolve_spec_set_path

    return resolve_spec_set_path("paper-qwen36-mg").with_name(name)


@needs_shared
def test_qwen_reimport_matches_bundled():
    result = import_llm_output(QWEN_MG, "mg", name="paper-qwen36-mg")
    bundled = load_spec_set("paper-qwen36-mg")
    got = [(s.name, s.group, s.mode, s.formula, sorted(s.params)) for s in result.spec_set.specs]
    want = [(s.name, s.group, s.mode, s.formula, sorted(s.params)) for s in bundled.specs]
    assert got == want
    assert result.spec_set.metadata["source_sha256"] == bundled.metadata["source_sha256"]
    # the prose form of the phase predicate is read from its declared fields
    row = next(p for p in result.report.predicates if p.name == "front_hind_phase_offset")
    assert row.formula == "G[0,H](phase_offset_min <= front_hind_phase <= phase_offset_max)"
    assert any("cannot be read" in n for n in row.notes)


@needs_shared
def test_paper_ga_mapping():
    r = import_llm_output(PAPER["ga"], "ga")
    specs = _by_name(r)
    assert r.report.counts() == {"mapped": 6, "approximate": 0, "unmapped": 0, "duplicate": 6}
    assert specs["forward_velocity_tracking"].formula == "G[0,H](vx_error <= eps_vx)"
    assert specs["yaw_rate_tracking"].formula == "G[0,H](wz_error <= eps_wz)"  # from e_wz = |omega_z - omega_z_cmd|
    assert specs["body_tilt_bound"].formula == "G[0,H](tilt <= theta_max)"  # from max(|roll|, |pitch|)
    assert specs["base_height_bounds"].formula == "G[0,H](z_min <= base_height <= z_max)"
    assert specs["stance_contact_count_bounds"].formula == "G[0,H](n_contact_min <= contact_count <= n_contact_max)"
    assert {s.group for s in specs.values()} == {"tracking", "safety"}


@needs_shared
def test_paper_mg_mapping(tmp_path, signals):
    r = import_llm_output(PAPER["mg"], "mg")
    specs = _by_name(r)
    c = r.report.counts()
    assert c["mapped"] + c["approximate"] == 28 and c["unmapped"] == 3
    unmapped = {p.name: p.reason for p in r.report.unmapped}
    assert set(unmapped) == {"walk_energy_efficiency", "trot_energy_efficiency", "bound_energy_efficiency"}
    assert all("energy efficiency" in why and "power" in why for why in unmapped.values())
    assert specs["bounded_roll"].formula == "G[0,H](abs(roll) <= theta_roll_max)"
    assert specs["bounded_joint_torque"].formula == "G[0,H](max_abs_torque <= tau_joint_max)"
    assert specs["bounded_velocity_tracking_error"].formula == "G[0,H](vel_error_norm <= e_vel_max)"
    assert specs["bounded_velocity_tracking_error"].group == "tracking"
    assert specs["minimum_support_for_walk"].mode == "walking_trot" and specs["minimum_support_for_walk"].group == "safety"
    assert specs["high_diagonal_two_contact_fraction"].mode == "trot"
    assert specs["high_diagonal_two_contact_fraction"].group == "pattern"
    assert specs["bounded_bound_pitch"].mode == "bound"
    # H_safety, H_walk, ... all become the one robustness horizon H
    assert all("H_" not in s.formula for s in specs.values())
    # the two-sided forms whose "operator" field says "<=" are imported two-sided, with a note
    rep = _report(r, "walk_duty_factor_range")
    assert rep.formula == "G[0,H](df_walk_min <= duty_factor <= df_walk_max)"
    assert any("disagrees with the two-sided form" in n for n in rep.notes)
    assert _report(r, "bounded_smoothness").status == "approximate"
    assert _report(r, "front_hind_phase_offset").status == "approximate"
    yaml_path, md, js = write_import(r, tmp_path / "mg.yaml")
    validate_spec_set(load_spec_set(yaml_path), signals)
    text = md.read_text()
    assert "## Not mapped" in text and "walk_energy_efficiency" in text
    assert json.loads(js.read_text())["counts"]["unmapped"] == 3


@pytest.mark.parametrize("setting", ["ga", "mg"])
def test_bundled_spec_sets_fit_and_filter(setting, tmp_path):
    """Every parameter of the imported spec sets gets a value from (synthetic) expert data."""
    import numpy as np

    from specloco.data import RegimeData, SignalInfo, build_meta, load_dataset, write_dataset
    from specloco.fitting.filtering import FilterConfig, filter_spec_set
    from specloco.fitting.thresholds import FitConfig, fit_spec_set
    from specloco.stl import variables_in

    ss = load_spec_set(f"paper-gpt55-{setting}")
    used = sorted({n for s in ss.specs for n in variables_in(s.ast)} & set(SIGNALS))
    rng = np.random.default_rng(0)
    n, t = 2, 40
    data = {}
    for regime in ("walking_trot", "trot", "bound"):
        sig = {name: rng.uniform(0.0, 1.0, (n, t, *SIGNALS[name].shape)).astype(np.float32) for name in used}
        data[regime] = RegimeData(regime, sig, np.zeros((n, t, 3), np.float32), np.zeros((n, t, 4), np.float32),
                                  np.zeros((n, t), bool), np.arange(n, dtype=np.int64))
    info = {name: SignalInfo(name, SIGNALS[name].unit, tuple(SIGNALS[name].shape), SIGNALS[name].kind) for name in used}
    write_dataset(tmp_path / "ds", data, build_meta(info, data, expert={"id": "synthetic"}))
    ds = load_dataset(tmp_path / "ds")
    fitted = fit_spec_set(ss, ds, FitConfig(horizon=5, warmup=0)).spec_set
    assert all(r.value is not None for s in fitted.specs for r in s.params.values())
    result = filter_spec_set(fitted, ds, FilterConfig(horizon=5, warmup=0))
    assert len(result.spec_set.specs) == len(ss.specs)


# -- our own messy variants ---------------------------------------------------------------------------

QWEN_LIKE = {
    "gait_aware_specs": {
        "walking_trot": {
            "predicates": [
                {"name": "no_flight", "formula": "always_[0,H] (P_flight ≤ p_fl_max)"},
                {"name": "duty", "expression": "duty_factor between d_lo and d_hi"},
                {"name": "support", "signal": "Contact_count", "operator": "geq", "parameters": ["n_min"]},
            ]
        },
        "trot": {
            "predicates": [
                {"name": "diag", "symbolic_form": "P_diag2 ∈ [p_d_lo, p_d_hi]"},
                {"name": "sync", "symbolic_form": "Diag_sync_err < e_sync_max"},
                {"name": "phase", "symbolic_form": "front_hind_phase ≈ phi0 ± dphi"},
            ]
        },
        "bound": {
            "predicates": [
                {"name": "pair_sum", "symbolic_form": "P_front_pair + P_hind_pair >= p_pair_min"},
                {"name": "phase_clock", "symbolic_form": "Gait_phase <= phase_max"},
                {"name": "broken", "symbolic_form": "P_flight >= "},
            ]
        },
        "gallop": {"predicates": [{"name": "gallop_flight", "symbolic_form": "P_flight >= p_gallop_min"}]},
    },
    "shared": {
        "safety_constraints": {
            "predicates": [
                {"name": "torque", "symbolic_form": "max(|tau_j|) <= tau_max"},
                {"name": "upright", "symbolic_form": "G_[t-H, t](max(|roll|, |pitch|) <= θ_max)"},
                {"name": "com_band", "symbolic_form": "z_com >= z_min AND z_com <= z_max"},
                {"name": "signed_roll_band", "symbolic_form": "-roll_lim <= Roll <= roll_lim"},
                {"name": "energy", "symbolic_form": "Energy <= e_max"},
            ]
        },
        "tracking": {
            "formula": "G[0,H](vel_track)",
            "predicates": [
                {
                    "predicate_name": "vel_track",
                    "symbolic_form": "e_v <= eps_v",
                    "symbolic_parameters": ["e_v = |v_x - v_x^{cmd}| + |v_y - v_y^{cmd}|", "eps_v"],
                }
            ],
        },
    },
}


def test_qwen_like_variant(signals):
    r = import_llm_output(QWEN_LIKE, "mg", name="variant")
    specs = _by_name(r)
    assert specs["no_flight"].formula == "G[0,H](p_flight <= p_fl_max)" and specs["no_flight"].mode == "walking_trot"
    assert specs["duty"].formula == "G[0,H](d_lo <= duty_factor <= d_hi)"
    assert specs["support"].formula == "G[0,H](contact_count >= n_min)"  # rebuilt from signal/operator/params
    assert specs["diag"].formula == "G[0,H](p_d_lo <= p_diag2 <= p_d_hi)" and specs["diag"].mode == "trot"
    assert specs["phase"].formula == "G[0,H](phi0 - dphi <= front_hind_phase <= phi0 + dphi)"
    assert specs["pair_sum"].formula == "G[0,H](p_front_pair + p_hind_pair >= p_pair_min)"
    assert specs["torque"].formula == "G[0,H](abs(joint_torque) <= tau_max)"
    assert specs["upright"].formula == "G[0,H](tilt <= theta_max)"
    assert specs["com_band"].formula == "G[0,H](com_height >= z_min and com_height <= z_max)"
    # a symmetric band on the signed signal is a bound on its magnitude (robustness roll_lim - |roll| either way)
    assert specs["signed_roll_band"].formula == "G[0,H](abs(roll) <= roll_lim)"
    assert specs["vel_track"].formula == "G[0,H](vx_error + vy_error <= eps_v)"
    assert specs["vel_track"].group == "tracking" and specs["torque"].group == "safety"
    assert specs["no_flight"].group == "pattern"
    why = {p.name: p.reason for p in r.report.unmapped}
    assert "diag_sync_error" in why["sync"]  # unknown signal, with the closest registry name
    assert "gait-phase" in why["phase_clock"] or "gait phase" in why["phase_clock"]
    assert "cannot be read" in why["broken"]
    assert "gait family" in why["gallop_flight"]
    assert "energy" in why["energy"]
    validate_spec_set(r.spec_set, signals)
    for s in r.spec_set.specs:
        assert format_formula(parse_formula(s.formula)) == s.formula


def test_own_schema_in_prose_and_fences(signals):
    text = (
        "Sure! Here is the specification set.\n```json\n"
        + json.dumps({"specs": [
            {"name": "roll", "group": "safety", "mode": None, "formula": "G[0,H](abs(roll) <= roll_max)"},
            {"name": "walk_3plus", "group": "gait", "mode": "walk", "formula": "G[0,H](p_3plus >= p3_min)"},
        ]})
        + "\n```\nHope this helps."
    )
    r = import_llm_output(text, "mg")
    specs = _by_name(r)
    assert specs["roll"].formula == "G[0,H](abs(roll) <= roll_max)"
    assert specs["walk_3plus"].mode == "walking_trot" and specs["walk_3plus"].group == "pattern"


def test_gait_agnostic_import_drops_gait_specific():
    r = import_llm_output(QWEN_LIKE, "ga")
    why = {p.name: p.reason for p in r.report.unmapped}
    assert "gait-agnostic" in why["no_flight"]
    assert all(s.mode is None for s in r.spec_set.specs)
    assert "torque" in _by_name(r)


def test_operator_spellings_and_forms():
    data = {"rules": {"predicates": [
        {"name": "a", "symbolic_form": "vx_error ≤ ε_vx"},
        {"name": "b", "symbolic_form": "NOT (tilt > θ_lim)"},
        {"name": "c", "symbolic_form": "leq(base_height, h_max)"},
        {"name": "d", "symbolic_form": "between(com_height, z_lo, z_hi)"},
        {"name": "e", "symbolic_form": "vx_error <= eps_a ⇒ tilt <= tilt_b"},
        {"name": "f", "symbolic_form": r"\mathbf{G}_{[0,H]}(|v_x - v_x^{cmd}| \leq \epsilon_{x})"},
        {"name": "g", "symbolic_form": "range(duty_factor, df_lo, df_hi)"},
        {"name": "h", "symbolic_form": "contact_fl + contact_fr + contact_hl + contact_hr geq n_min"},
        {"name": "i", "symbolic_form": "foot_slip == slip_ref"},
        {"name": "j", "symbolic_form": "G[0,H](p_flight <= pf_max) or F[0,H](p_3plus >= p3_min)"},
        {"name": "k", "symbolic_form": "vx_error^2 <= eps_sq"},
        {"name": "l", "symbolic_form": "sqrt(vx_error) <= q"},
    ]}}
    r = import_llm_output(data, "ga")
    f = {s.name: s.formula for s in r.spec_set.specs}
    assert f["a"] == "G[0,H](vx_error <= eps_vx)"
    assert f["b"] == "G[0,H](not (tilt >= theta_lim))"
    assert f["c"] == "G[0,H](base_height <= h_max)"
    assert f["d"] == "G[0,H](z_lo <= com_height <= z_hi)"
    assert f["e"] == "G[0,H](vx_error <= eps_a -> tilt <= tilt_b)"
    assert f["f"] == "G[0,H](vx_error <= eps_x)"
    assert f["g"] == "G[0,H](df_lo <= duty_factor <= df_hi)"
    assert f["h"] == "G[0,H](contact_count >= n_min)"
    assert f["i"] == "G[0,H](abs(foot_slip - slip_ref) <= slip_ref_tol)"
    assert _report(r, "i").status == "mapped" and any("bounded range" in n for n in _report(r, "i").notes)
    assert f["j"] == "G[0,H](p_flight <= pf_max) or F[0,H](p_3plus >= p3_min)"
    assert f["k"] == "G[0,H](vx_error * vx_error <= eps_sq)"
    assert "sqrt" in _report(r, "l").reason


def test_group_formula_adds_atoms_and_predicate_refs():
    data = {"safety_specification": {
        "predicates": [{"name": "roll_ok", "symbolic_form": "Roll <= r_max"}],
        "formula": "G_[0,H_s](roll_ok ∧ Pitch <= p_max ∧ unknown_pred)",
    }}
    r = import_llm_output(data, "ga")
    specs = _by_name(r)
    assert specs["roll_ok"].formula == "G[0,H](abs(roll) <= r_max)"
    extra = [s for s in specs.values() if "pitch" in s.formula]
    assert extra and extra[0].formula == "G[0,H](abs(pitch) <= p_max)" and extra[0].group == "safety"
    assert any("neither a predicate name" in (p.reason or "") for p in r.report.unmapped)


def test_not_json_and_empty(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("the model said no")
    with pytest.raises(ImportFormatError, match="not JSON"):
        import_llm_output(bad, "mg")
    with pytest.raises(ImportFormatError, match="no predicates or formulas"):
        import_llm_output({"hello": {"world": 1}}, "mg")
    with pytest.raises(ImportFormatError, match="cannot read"):
        import_llm_output(tmp_path / "missing.json", "mg")


def test_nothing_mappable_gives_report_but_no_spec_set(tmp_path):
    r = import_llm_output({"predicates": [{"name": "e", "symbolic_form": "Energy_efficiency <= e_max"}]}, "ga")
    assert r.spec_set is None and r.report.counts()["unmapped"] == 1
    yaml_path, md, _ = write_import(r, tmp_path / "none.yaml")
    assert yaml_path is None and md.exists() and not (tmp_path / "none.yaml").exists()


@pytest.mark.parametrize(
    "text",
    ["x <= ", "(a <= b", "a <= x >= b", "G[0,H+1](a <= b)", "foo(x) <= 1", "|a - b <= c"],
)
def test_lenient_parser_errors_are_typed(text):
    with pytest.raises(LenientParseError):
        parse_lenient(text)


def test_lenient_parser_never_crashes_on_garbage():
    pytest.importorskip("hypothesis")
    from hypothesis import given, settings
    from hypothesis import strategies as st

    alphabet = st.sampled_from(list("ab_xz01 .()[]{}|<>=≤≥∧∨¬→±≈,-+*/^GF") + ["and", "or", "G_", "between"])

    @settings(max_examples=300, deadline=None)
    @given(st.lists(alphabet, max_size=30).map("".join))
    def run(s):
        try:
            parsed = parse_lenient(s)
        except LenientParseError:
            return
        assert isinstance(parsed.node, (*ast.FORMULA_TYPES, *ast.EXPR_TYPES))
        assert all(isinstance(n, str) and n for n in parsed.notes)

    run()


def test_import_never_crashes_on_odd_json():
    """Any JSON: either an ImportResult (with a report) or ImportFormatError, never another exception."""
    pytest.importorskip("hypothesis")
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    forms = st.sampled_from([
        "Roll <= theta", "|v_x - v_x_cmd| <= eps", "a <= b <= c", "G_[0,H](x)", "P_flight ≥ p", "between",
        "", "z_min <= z_base", "e = |a|", "Energy <= e", "G(p1 ∧ p2)", "max(|roll|,", "x ≈ y ± z", "1 <= 2",
    ])
    keys = st.sampled_from(["predicates", "formula", "symbolic_form", "signal", "operator", "symbolic_parameters",
                            "name", "gait_family", "safety_specification", "gait_templates", "trot", "walk",
                            "mode", "group", "combined_symbolic_stl", "definitions", "specs", "x"])
    leaves = st.one_of(forms, st.integers(-3, 3), st.none(), st.booleans())
    data = st.recursive(leaves, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                         st.dictionaries(keys, inner, max_size=5)), max_leaves=25)

    @settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(st.dictionaries(keys, data, min_size=1, max_size=4))
    def run(d):
        for setting in ("ga", "mg"):
            try:
                r = import_llm_output(d, setting)
            except ImportFormatError:
                continue
            r.report.to_markdown()
            if r.spec_set is not None:
                for s in r.spec_set.specs:
                    parse_formula(s.formula)

    run()


@pytest.mark.parametrize(
    "pred,formula",
    [
        ({"signal": "Base_height", "operator": "<= <=", "symbolic_parameters": ["h_min", "h_max"]},
         "G[0,H](h_min <= base_height <= h_max)"),
        ({"signal": "Duty_factor", "operator": "range", "symbolic_parameters": ["df_lo", "df_hi"]},
         "G[0,H](df_lo <= duty_factor <= df_hi)"),
        ({"signal": "P_flight", "operator": "leq", "symbolic_parameters": ["pf_max"]}, "G[0,H](p_flight <= pf_max)"),
        ({"signal": "Swing_clearance", "operator": "geq", "symbolic_parameters": ["c_min"]},
         "G[0,H](swing_clearance >= c_min)"),
        ({"signal": "Contact_count", "operator": "≥", "symbolic_parameters": ["n_min"]}, "G[0,H](contact_count >= n_min)"),
    ],
    ids=["le-le", "range", "leq", "geq", "unicode"],
)
def test_predicates_without_symbolic_form(pred, formula):
    r = import_llm_output({"safety_specification": {"predicates": [{"predicate_name": "p", **pred}]}}, "ga")
    assert r.spec_set.specs[0].formula == formula
    assert any("rebuilt from signal" in n for n in r.report.predicates[0].notes)
