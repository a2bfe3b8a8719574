"""Importer generality: outputs written here in the style real LLMs answer the paper's prompt with.

Each test covers one failure class (declared ``signal`` fields beside short symbols, common error and
per-foot names, the new registry signals, symmetric ranges on signed errors, partial conjunctions of
predicate names); names, casing, Unicode operators and missing fields vary on purpose.
"""

from __future__ import annotations

from specloco.llm.importers import import_llm_output


def _specs(result):
    return {s.name: s for s in result.spec_set.specs}


def _row(result, name):
    return next(p for p in result.report.predicates if p.name == name)


# -- an unreadable symbolic form falls back to the declared fields -------------------------------------


def test_unreadable_form_is_rebuilt_from_declared_fields():
    data = {"gait_templates": [{"gait_family": "bound-like", "gait_specification": {
        "predicates": [{
            "predicate_name": "pair_lag",
            "symbolic_form": "Pair_phase_offset ≈ π (mod 2π), kept inside a band",
            "signal": "Pair_phase_offset", "operator": "between",
            "symbolic_parameters": ["lag_lo", "lag_hi"],
            "reason": "front and hind pairs alternate",
        }],
        "formula": "G_[0,H](lag_lo <= Pair_phase_offset <= lag_hi)",
    }}]}
    r = import_llm_output(data, "mg")
    specs = _specs(r)
    assert specs["pair_lag"].formula == "G[0,H](lag_lo <= front_hind_phase <= lag_hi)"
    assert specs["pair_lag"].mode == "bound"
    row = _row(r, "pair_lag")
    assert row.original.startswith("Pair_phase_offset ≈ π")
    assert any("cannot be read" in n and "rebuilt from" in n for n in row.notes)
    # the group formula's conjunct is the same predicate: it gives the window, not a second spec
    assert len(r.spec_set.specs) == 1 and r.report.counts()["unmapped"] == 0


# -- a. the declared `signal` field beside a short symbol ---------------------------------------------


def test_declared_signal_field_names_the_short_symbol():
    data = {"shared_specifications": {"tracking_specification": {"predicates": [
        # the symbol means nothing by itself; the declared field is an existing alias
        {"predicate_name": "Track_Forward", "symbolic_form": "trk_fwd <= eps_fwd",
         "signal": "Forward_Velocity_Error", "operator": "<=", "symbolic_parameters": ["eps_fwd"],
         "reason": "Follow the commanded forward speed."},
        # no operator and no parameter list; the symbol is named like a parameter (q_err)
        {"predicate_name": "upright", "symbolic_form": "q_err ≤ q_err_max", "signal": "body tilt"},
        # the declared field lists two signals; the reason says which one the symbol is
        {"predicate_name": "turn", "symbolic_form": "e3 <= tol3", "signal": "vx_error, wz_error",
         "symbolic_parameters": ["tol3"], "reason": "Bound the yaw-rate error while turning."},
    ], "formula": "G_[0,H](trk_fwd <= eps_fwd) ∧ G_[0,H](q_err ≤ q_err_max) ∧ G_[0,H](e3 <= tol3)"}}}
    r = import_llm_output(data, "mg")
    specs = _specs(r)
    assert specs["track_forward"].formula == "G[0,H](vx_error <= eps_fwd)"
    assert specs["track_forward"].group == "tracking"
    assert specs["upright"].formula == "G[0,H](tilt <= q_err_max)"
    assert specs["turn"].formula == "G[0,H](wz_error <= tol3)"
    assert any("declared signal" in n and "trk_fwd" in n for n in _row(r, "Track_Forward").notes)
    assert any("reason" in n for n in _row(r, "turn").notes)
    assert len(r.spec_set.specs) == 3 and r.report.counts()["unmapped"] == 0


def test_declared_signal_field_that_disagrees_with_the_symbol():
    data = {"safety_specification": {"predicates": [
        # the reason names the declared signal: it breaks the tie
        {"name": "nose", "symbolic_form": "tilt <= a_max", "signal": "pitch",
         "reason": "Keep the nose-down pitch small."},
        # the reason names neither: the symbolic form is kept, and the report says so
        {"name": "slide", "symbolic_form": "foot_slip <= s_max", "signal": "swing_clearance", "reason": "be safe"},
        # several declared signals and a reason that names none of them: unmapped, with why
        {"name": "vague", "symbolic_form": "z7 <= k_max", "signal": "vx_error / vy_error", "reason": "track it"},
    ]}}
    r = import_llm_output(data, "ga")
    specs = _specs(r)
    assert specs["nose"].formula == "G[0,H](abs(pitch) <= a_max)"
    assert specs["slide"].formula == "G[0,H](foot_slip <= s_max)"
    assert any("disagrees" in n and "swing_clearance" in n for n in _row(r, "slide").notes)
    why = _row(r, "vague").reason
    assert _row(r, "vague").status == "unmapped" and "vx_error" in why and "vy_error" in why


# -- b. common error and per-foot names, casing, Unicode operators ------------------------------------


def test_common_error_and_per_foot_names_resolve():
    preds = [
        ("a", "vel_err_x ≤ eps_a", "G[0,H](vx_error <= eps_a)"),
        ("b", "Vel_Err_Y <= eps_b", "G[0,H](vy_error <= eps_b)"),
        ("c", "velocity_error_yaw <= eps_c", "G[0,H](wz_error <= eps_c)"),
        ("d", "err_wz ≤ eps_d", "G[0,H](wz_error <= eps_d)"),
        ("e", "yawRateErr <= eps_e", "G[0,H](wz_error <= eps_e)"),
        ("f", "orientation_error ≤ eps_f", "G[0,H](orientation_error <= eps_f)"),
        ("g", "Tilt <= eps_g", "G[0,H](tilt <= eps_g)"),
        ("h", "foot_force_RL ≥ f_h", "G[0,H](foot_force_hl >= f_h)"),
        ("i", "GRF_rear_right >= f_i", "G[0,H](foot_force_hr >= f_i)"),
        ("j", "force_FL <= f_j", "G[0,H](foot_force_fl <= f_j)"),
        ("k", "contact_RR ≥ c_k", "G[0,H](contact_hr >= c_k)"),
        ("l", "RL_contact >= c_l", "G[0,H](contact_hl >= c_l)"),
        ("m", "FootForce_LH <= f_m", "G[0,H](foot_force_hl <= f_m)"),
    ]
    data = {"safety_specification": {"predicates": [{"name": n, "symbolic_form": f} for n, f, _ in preds]}}
    r = import_llm_output(data, "ga")
    got = {s.name: s.formula for s in r.spec_set.specs}
    assert got == {n: want for n, _, want in preds}, r.report.to_markdown()
    assert any("alias" in x for x in _row(r, "h").notes)


def test_unicode_temporal_operators_with_windows():
    data = {"gait_specification": {"gait_family": "trot", "predicates": [
        {"name": "diag_ok", "symbolic_form": "P_diag2 ≥ pd_min"},
        {"name": "flight_ok", "symbolic_form": "P_flight ≤ pf_max"},
    ], "formula": "□_[0,H](diag_ok ∧ flight_ok) ∧ ◇_{[0,H]}(P_3plus ≥ p3_min)"}}
    r = import_llm_output(data, "mg")
    specs = _specs(r)
    assert specs["diag_ok"].formula == "G[0,H](p_diag2 >= pd_min)"
    extra = [s for s in specs.values() if "p_3plus" in s.formula]
    assert [s.formula for s in extra] == ["F[0,H](p_3plus >= p3_min)"] and extra[0].mode == "trot"


def test_alias_documentation_lists_the_name_rules():
    from specloco.llm.aliases import alias_table_markdown

    text = alias_table_markdown()
    assert "foot_force_hl" in text and "orientation_error" in text and "RL" in text and "rear" in text


# -- c. the new registry signals ----------------------------------------------------------------------


def test_new_signals_are_catalogued_with_units():
    from specloco.catalog import SIGNALS

    for foot in ("fl", "fr", "hl", "hr"):
        info = SIGNALS[f"foot_force_{foot}"]
        assert info.unit == "N" and info.shape == () and info.kind == "step" and "normal" in info.description
    assert SIGNALS["orientation_error"].unit == "rad"
    assert SIGNALS["wz_error"].unit == "rad/s"  # the yaw-rate error was already catalogued


# -- d. symmetric ranges on a signed error ------------------------------------------------------------


def test_symmetric_range_on_a_signed_error_reads_as_abs():
    data = {"tracking_specification": {"predicates": [
        {"name": "fwd", "symbolic_form": "-eps_x <= e_x <= eps_x",
         "symbolic_parameters": ["e_x = v_x - v_x_cmd", "eps_x"]},
        {"name": "yaw", "symbolic_form": "−ε_ω ≤ ω_z − ω_z^{cmd} ≤ ε_ω"},
        {"name": "lat", "symbolic_form": "-0.1 <= Lateral_Velocity_Error <= 0.1"},
        {"name": "roll_band", "symbolic_form": "eps_r >= Roll >= -eps_r"},
        {"name": "skewed", "symbolic_form": "-a_lo <= vx - vx_cmd <= a_hi"},
    ]}}
    r = import_llm_output(data, "ga")
    f = {s.name: s.formula for s in r.spec_set.specs}
    assert f["fwd"] == "G[0,H](vx_error <= eps_x)"
    assert f["yaw"] == "G[0,H](wz_error <= eps_omega)"
    assert f["lat"] == "G[0,H](vy_error <= 0.1)"
    assert f["roll_band"] == "G[0,H](abs(roll) <= eps_r)"
    assert f["skewed"] == "G[0,H](-a_lo <= vx - vx_cmd <= a_hi)"  # not symmetric: kept as written
    assert any("symmetric range" in n for n in _row(r, "fwd").notes)


# -- e. formulas that conjoin predicate names ---------------------------------------------------------

_PREDS = [
    {"predicate_name": "roll_ok", "symbolic_form": "Roll <= r_max"},
    {"predicate_name": "energy_ok", "symbolic_form": "Energy_efficiency <= e_max"},
    {"predicate_name": "flight_ok", "symbolic_form": "P_flight <= pf_max"},
]


def test_partial_conjunction_keeps_the_mapped_predicates():
    data = {"gait_specification": {"gait": "walk", "predicates": _PREDS,
                                   "formula": "G_[0,H](roll_ok) ∧ F_[0,H](energy_ok ∧ flight_ok)"}}
    r = import_llm_output(data, "mg")
    eventually = [p for p in r.report.predicates if p.formula and p.formula.startswith("F")]
    assert [p.formula for p in eventually] == ["F[0,H](p_flight <= pf_max)"]
    assert eventually[0].status == "approximate"
    assert any("energy_ok" in n and "not mapped" in n for n in eventually[0].notes)
    assert {p.name for p in r.report.unmapped} == {"energy_ok"}  # reported once, where it is defined


def test_combined_formula_names_predicates_of_other_groups():
    data = {
        "shared_specifications": {"safety_specification": {"predicates": _PREDS}},
        "gait_templates": [{
            "gait_family": "Trot",
            "gait_specification": {"predicates": [{"predicate_name": "diag", "symbolic_form": "P_diag2 >= d_min"}]},
            "combined_symbolic_stl": {"formula": "G_[0,H](roll_ok ∧ energy_ok ∧ flight_ok ∧ diag)"},
        }],
    }
    r = import_llm_output(data, "mg")
    assert r.report.counts() == {"mapped": 3, "approximate": 0, "unmapped": 1, "duplicate": 4}
    dup = {p.reason for p in r.report.predicates if p.status == "duplicate"}
    assert dup == {"repeats roll_ok", "repeats flight_ok", "repeats diag", "repeats unmapped predicate energy_ok"}


def test_spec_formula_of_names_from_another_group_with_one_unmapped():
    data = {
        "shared": {"safety_specification": {"predicates": _PREDS}},
        "specs": [{"name": "walk_spec", "mode": "walk", "formula": "□(roll_ok ∧ energy_ok) ∧ ◇_[0,H](flight_ok)"}],
    }
    r = import_llm_output(data, "mg")
    f = {s.name: s.formula for s in r.spec_set.specs}
    assert f["roll_ok"] == "G[0,H](abs(roll) <= r_max)" and f["flight_ok"] == "G[0,H](p_flight <= pf_max)"
    new = [s for s in r.spec_set.specs if s.mode == "walking_trot"]
    assert [s.formula for s in new] == ["F[0,H](p_flight <= pf_max)"]
    assert {p.name for p in r.report.unmapped} == {"energy_ok"}
    assert any(p.status == "duplicate" and "energy_ok" in (p.reason or "") for p in r.report.predicates)
