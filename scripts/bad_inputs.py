"""Adversarial input campaign: a few hundred bad inputs, as a careless or hostile user gives them.

Every case runs in a forked child (the parent has imported upsetlab and compiled the models
once) with a wall-clock timeout and an address-space limit, through the CLI in-process
(``upsetlab.cli.main``) or through the Python API, and is classified:

``clear``      refused with one line naming the field (and the value) and what was expected
``flagged``    a result with a ``warning: ...`` line (UpsetlabWarning), or a trim printed as
               "NOT converged" with its reason and exit code 1
``ok``         a valid input that ran (control cases; a refusal there is counted ``misleading``)
``silent``     accepted without a word although the input is bad (silently wrong/absurd)
``traceback``  an internal error / a non-upsetlab exception
``misleading`` refused, but the message does not name the field or is not one line
``hang``       timeout or memory blow-up

Run: ``PYTHONPATH=src python scripts/bad_inputs.py [--only PREFIX[,PREFIX...]] [-v]``. Prints
the count by class and the cases that are not ``clear``/``flagged``/``ok``. The second campaign
(``_more_cases``, ``_more_spec_files``) adds the commands, files and API calls the first did not
try: scenario/sweep/control/export/import/db/compare, CSV contents, spec tables and
polynomials, and API arguments of the wrong type or shape.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import resource
import signal
import sys
import tempfile
import traceback
import warnings
from collections import Counter
from pathlib import Path

import yaml

TIMEOUT_S = 40
#: The option of ``linearize`` that writes A, B, C, D (``--save`` before the store landed).
SAVE = os.environ.get("UPSETLAB_BAD_INPUTS_WRITE", "--write")
OK = "<valid>"  # the hint of a spec file that is valid (a control case)
MEMORY_EXTRA = 1536 * 2**20  # bytes of address space a case may add to the parent's

EXPECT_WORDS = (
    "expected", "expect", "must", "give ", "one of", "need", "at most", "at least", "outside",
    "beyond", "between", "refused", "is not", "not a", "no ", "cannot", "only", "unknown",
    "does not exist", "larger", "smaller", "too ", "limit", ">", "<", "should", "twice",
    "invalid", "required", "choose", "raised",
)  # fmt: skip


# ----------------------------------------------------------------------------------------------
# cases
# ----------------------------------------------------------------------------------------------
def _spec_files(d: Path) -> list[tuple]:
    """(name, path, field hint) for bad spec files written into ``d``."""
    from upsetlab.catalog import _builtin_dir

    base = yaml.safe_load((_builtin_dir() / "gtm.yaml").read_text())
    out = []

    def put(name: str, text: str | bytes, hint: str) -> None:
        p = d / f"{name}.yaml"
        if isinstance(text, bytes):
            p.write_bytes(text)
        else:
            p.write_text(text)
        out.append((f"spec.{name}", str(p), hint))

    def mutate(name: str, hint: str, fn) -> None:
        data = json.loads(json.dumps(base))
        fn(data)
        put(name, yaml.safe_dump(data, sort_keys=False), hint)

    put("deep_list", "schema: upsetlab.aircraft/1\nname: x\nmass: " + "[" * 5000 + "]" * 5000,
        "nesting")  # fmt: skip
    put("deep_map", "a:\n" + "".join(" " * (i + 1) + "a:\n" for i in range(3000)), "nesting")
    put("deep_flow_map", "{a: " * 4000 + "1" + "}" * 4000, "nesting")
    bomb = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 10):
        bomb.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]")
    put("alias_bomb", "\n".join(bomb) + "\n", "alias")
    put("alias_small_bomb", "\n".join(bomb[:6]) + "\n", "alias")
    put("python_tag", "schema: upsetlab.aircraft/1\nname: !!python/object/apply:os.system [ls]\n",
        "tag")  # fmt: skip
    put("python_name", "!!python/name:os.system\n", "tag")
    put("custom_tag", "schema: upsetlab.aircraft/1\nname: !foo x\n", "tag")
    put("syntax_tab", "schema: upsetlab.aircraft/1\nname: x\n\tmass: 1\n", "line")
    put("syntax_unclosed", "schema: upsetlab.aircraft/1\nname: [x\nmass: 2\n", "line")
    put("syntax_colon", "schema: upsetlab.aircraft/1\nname: x: y: z\n", "line")
    put("empty", "", "top level")
    put("only_comment", "# nothing\n", "top level")
    put("top_list", "- 1\n- 2\n", "top level")
    put("top_scalar", "42\n", "top level")
    put("binary", os.urandom(4096), "")
    put("bad_utf8", b"schema: upsetlab.aircraft/1\nname: \xff\xfe\n", "utf")
    put("nul", b"schema: upsetlab.aircraft/1\x00\nname: x\n", "")
    put("utf16_bom", "schema: upsetlab.aircraft/1\n".encode("utf-16"), "")
    put("dup_keys", (_builtin_dir() / "gtm.yaml").read_text() + "name: other\n", "name")
    put("dup_mass", "schema: upsetlab.aircraft/1\nname: x\nname: y\n", "name")
    put("merge_key", "schema: upsetlab.aircraft/1\nbase: &b {name: x}\n<<: *b\n", "")
    put("long_line", "schema: upsetlab.aircraft/1\nname: " + "x" * 200000 + "\n", "name")
    put("huge_int", "schema: upsetlab.aircraft/1\nname: x\nmass: {mass: 1" + "0" * 5000 + "}\n",
        "line")  # fmt: skip
    mutate("mass_neg", "mass", lambda s: s["mass"].update(mass=-1.0))
    mutate("mass_zero", "mass", lambda s: s["mass"].update(mass=0.0))
    mutate("mass_str", "mass", lambda s: s["mass"].update(mass="1.5"))
    mutate("mass_nan", "mass", lambda s: s["mass"].update(mass=float("nan")))
    mutate("mass_inf", "mass", lambda s: s["mass"].update(mass=float("inf")))
    mutate("mass_bool", "mass", lambda s: s["mass"].update(mass=True))
    mutate("mass_1e400", "mass", lambda s: s["mass"].update(mass=1e308 * 10))
    mutate("Ixx_neg", "Ixx", lambda s: s["mass"]["inertia"].update(Ixx=-5.0))
    mutate("Ixx_zero", "Ixx", lambda s: s["mass"]["inertia"].update(Ixx=0.0))
    mutate(
        "inertia_triangle",
        "inertia",
        lambda s: s["mass"]["inertia"].update(Ixx=1.0, Iyy=1.0, Izz=50.0),
    )
    mutate("inertia_not_pd", "inertia", lambda s: s["mass"]["inertia"].update(Ixz=1e6))
    mutate("g_zero", "g", lambda s: s.update(gravity={"model": "constant", "g": 0.0}))
    mutate("g_neg", "g", lambda s: s.update(gravity={"model": "constant", "g": -32.2}))
    mutate("S_zero", "S", lambda s: s["geometry"].update(S=0.0))
    mutate("b_neg", "b", lambda s: s["geometry"].update(b=-1.0))
    mutate("eff_empty", "limits", lambda s: s["effectors"][1].update(min=1.0, max=-1.0))
    mutate("eff_dup", "used twice", lambda s: s["effectors"].append(dict(s["effectors"][1])))
    mutate("eff_reserved", "reserved", lambda s: s["effectors"][1].update(name="alpha"))
    mutate("unknown_field", "wingspan", lambda s: s.update(wingspan=3))
    mutate("schema_wrong", "schema", lambda s: s.update(schema="upsetlab.aircraft/2"))
    mutate("units_bad", "system", lambda s: s.update(units={"system": "imperial"}))
    mutate("atmo_bad", "atmosphere", lambda s: s.update(atmosphere={"model": "mars"}))
    mutate("coef_unknown", "CQ", lambda s: s["aerodynamics"]["coefficients"].update(CQ=[]))
    mutate("name_bad", "name", lambda s: s.update(name="1; rm -rf /"))
    mutate("cg_short", "cg", lambda s: s["mass"].update(cg=[0.0]))
    mutate("stuck_outside", "position", lambda s: s["effectors"][1].update(
        state={"mode": "stuck", "position": 5.0}))  # fmt: skip
    mutate("degraded_2", "effectiveness", lambda s: s["effectors"][1].update(
        state={"mode": "degraded", "effectiveness": 2.0}))  # fmt: skip
    mutate("rate_neg", "rate_limit", lambda s: s["effectors"][1].update(rate_limit=-1.0))
    mutate("min_airspeed_0", "min_airspeed", lambda s: s["aerodynamics"].update(min_airspeed=0))
    _more_spec_files(d, base, put, mutate)
    big = d / "big.yaml"
    with open(big, "wb") as f:  # sparse: cheap to make, huge to read
        f.truncate(3 * 2**30)
    out.append(("spec.big_sparse", str(big), "bytes"))
    fifo = d / "fifo.yaml"
    os.mkfifo(fifo)
    out.append(("spec.fifo", str(fifo), "regular"))
    out.append(("spec.dev_zero", "/dev/zero", "regular"))
    out.append(("spec.dev_urandom", "/dev/urandom", "regular"))
    out.append(("spec.dev_null", "/dev/null", "regular"))
    out.append(("spec.directory", str(d), "regular"))
    out.append(("spec.missing", str(d / "missing.yaml"), "exist"))
    out.append(("spec.proc_self", "/proc/self/status", "schema"))
    link = d / "loop.yaml"
    os.symlink(link, link)
    out.append(("spec.symlink_loop", str(link), ""))
    return out


def _more_spec_files(d: Path, base: dict, put, mutate) -> None:
    """Bad spec files the first campaign did not cover: tables, polynomials, sections."""
    T = {"kind": "table", "name": "t", "inputs": ["alpha"], "breakpoints": [[0.0, 0.1, 0.2]],
         "values": [0.0, 0.01, 0.02]}  # fmt: skip

    def table(**kw):
        return lambda s: s["aerodynamics"]["coefficients"]["CX"].append({**T, **kw})

    mutate("table_nonmonotone", "breakpoints", table(breakpoints=[[0.0, 0.2, 0.1]]))
    mutate("table_nan", "values", table(values=[0.0, float("nan"), 0.0]))
    mutate("table_shape", "shape", table(values=[0.0, 1.0]))
    mutate("table_str_value", "values", table(values=[0.0, "x", 0.0]))
    mutate("table_input_unknown", "wingspan", table(inputs=["wingspan"]))
    mutate("table_2axes_1input", "breakpoints", table(breakpoints=[[0.0, 0.1, 0.2], [0, 1]]))
    # a large 1-D table is valid data (files are bounded to MAX_SPEC_BYTES and 1e6 nodes)
    mutate("table_huge", OK, table(breakpoints=[list(range(200_000))],
                                         values=[0.0] * 200_000))  # fmt: skip
    mutate("table_interp", "interpolation", table(interpolation="cubic"))
    mutate("poly_power_neg", "powers", lambda s: s["aerodynamics"]["coefficients"]["CY"][1][
        "terms"].append({"coefficient": 1.0, "powers": {"alpha": -1}}))  # fmt: skip
    mutate("poly_power_float", "powers", lambda s: s["aerodynamics"]["coefficients"]["CY"][1][
        "terms"].append({"coefficient": 1.0, "powers": {"alpha": 1.5}}))  # fmt: skip
    mutate("poly_coef_nan", "coefficient", lambda s: s["aerodynamics"]["coefficients"]["CY"][1][
        "terms"].append({"coefficient": float("nan"), "powers": {"alpha": 1}}))  # fmt: skip
    mutate("poly_input_unknown", "flaps", lambda s: s["aerodynamics"]["coefficients"]["CY"][1][
        "terms"].append({"coefficient": 1.0, "powers": {"flaps": 1}}))  # fmt: skip
    mutate("blend_width_zero", "width", lambda s: s["aerodynamics"]["coefficients"]["CX"][0]
           .update(width=0.0))  # fmt: skip

    def reverse_centers(s):
        b = s["aerodynamics"]["coefficients"]["CX"][0]
        b["centers"] = b["centers"][::-1]

    mutate("blend_centers_order", "centers", reverse_centers)
    mutate("blend_pieces_short", "pieces", lambda s: s["aerodynamics"]["coefficients"]["CX"][0]
           ["pieces"].pop())  # fmt: skip
    mutate("coef_not_list", "CX", lambda s: s["aerodynamics"]["coefficients"].update(CX=5))
    mutate("kind_unknown", "kind", lambda s: s["aerodynamics"]["coefficients"]["CX"].append(
        {"kind": "neural"}))  # fmt: skip
    mutate("no_mass", "mass", lambda s: s.pop("mass"))
    mutate("no_geometry", "geometry", lambda s: s.pop("geometry"))
    # no aerodynamics is the spec's documented default (a body in ballistic flight)
    mutate("no_aero", OK, lambda s: s.pop("aerodynamics"))
    mutate("cbar_neg", "cbar", lambda s: s["geometry"].update(cbar=-0.9))
    mutate("S_str", "S", lambda s: s["geometry"].update(S="big"))
    mutate("cg_nan", "cg", lambda s: s["mass"].update(cg=[0.0, float("nan"), 0.0]))
    mutate("cg_str", "cg", lambda s: s["mass"].update(cg="middle"))
    mutate("inertia_list", "inertia", lambda s: s["mass"].update(inertia=[1, 2, 3]))
    mutate("eff_min_nan", "min", lambda s: s["effectors"][1].update(min=float("nan")))
    mutate("eff_unit_bad", "unit", lambda s: s["effectors"][1].update(unit="banana"))
    mutate("eff_not_list", "effectors", lambda s: s.update(effectors={"elevator": 1}))
    mutate("eff_no_name", "name", lambda s: s["effectors"][1].pop("name"))
    mutate("eff_name_unicode", "name", lambda s: s["effectors"][1].update(name="élévateur"))
    mutate("tau_neg", "time_constant", lambda s: s["effectors"][1].update(time_constant=-0.1))
    mutate("engine_pos_short", "position", lambda s: s["engines"][0].update(position=[1.0, 2.0]))
    mutate("engine_fraction", "fraction", lambda s: s["engines"][0]["thrust"].update(
        fraction=-0.5))  # fmt: skip
    mutate("engine_control_bad", "control", lambda s: s["engines"][0]["thrust"].update(
        control="afterburner"))  # fmt: skip
    mutate("engine_dup", "engine_left", lambda s: s["engines"][1].update(name="engine_left"))
    mutate("damage_fraction", "fraction", lambda s: s["damage"][0].update(fraction=2.0))
    mutate("damage_coef_bad", "CQ", lambda s: s["damage"][0]["coefficients"].update(CQ=[]))
    mutate("validity_reversed", "validity", lambda s: s["damage"][0]["coefficients"]["CX"][1][
        "validity"].update(alpha=[0.5, -0.1]))  # fmt: skip
    mutate("name_empty", "name", lambda s: s.update(name=""))
    mutate("description_list", "description", lambda s: s.update(description=["a", "b"]))
    mutate("angles_bad", "angles", lambda s: s["units"].update(angles="grad"))
    mutate("min_airspeed_nan", "min_airspeed", lambda s: s["aerodynamics"].update(
        min_airspeed=float("nan")))  # fmt: skip
    put("json_trailing", '{"schema": "upsetlab.aircraft/1", "name": "x",}', "mass")  # YAML flow
    put("yaml_anchor_self", "a: &a [*a]\n", "")


def _more_cases(d: Path, cli, api) -> None:
    """Cases of the second campaign: commands, files and API calls the first did not try."""
    db = ["--db", str(d / "store.sqlite")]
    trim = ["trim", "gtm"]
    # -- trim / linearize: number spellings ---------------------------------------------------
    for v, why in [
        ("\u2212100", "unicode minus"),
        ("100e", "exponent"),
        ("1e1e1", "two e"),
        ("nankt", "nan kt"),
        ("infkt", "inf kt"),
        ("100 kt kt", "two units"),
        ("100 m/s/s", "accel"),
        ("-0", "minus zero"),
        ("100 ft/min", "fpm"),
    ]:
        cli(f"trim2.speed.{why}", [*trim, "--speed", v], hint="--speed")
    cli("trim2.speed_fullwidth", [*trim, "--speed", "\uff11\uff10\uff10"], hint="--speed")
    for v, hint in [("damage.rudder=2", "damage.rudder"), ("damage.rudder=-0.5", "damage.rudder"),
                    ("damage.bogus=0.5", "damage.bogus"), ("elevator.effectiveness=nan",
                    "effectiveness"), ("mass=inf", "mass"), ("Izz=-1e-9", "Izz")]:  # fmt: skip
        cli(f"trim2.set.{v}", [*trim, "--speed", "100", "--set", v], hint=hint)
    cli("trim2.stuck_current", [*trim, "--speed", "100", "--stuck", "aileron=current"],
        hint="aileron")  # fmt: skip
    cli("trim2.stuck_rate", [*trim, "--speed", "100", "--stuck", "aileron=5deg/s"], hint="aileron")
    cli("trim2.bank_nan", [*trim, "--speed", "100", "--bank", "nan"], hint="--bank")
    cli("trim2.sideslip_inf", [*trim, "--speed", "100", "--sideslip", "inf"], hint="--sideslip")
    cli("linearize2.outputs_empty", ["linearize", "gtm", "--speed", "100", "--outputs", ",,"],
        hint="--outputs")  # fmt: skip
    cli("linearize2.write_fifo", ["linearize", "gtm", "--speed", "100", SAVE,
                                  str(d / "fifo.yaml")], hint=SAVE)  # fmt: skip
    # -- simulate ---------------------------------------------------------------------------
    sim = ["simulate", "gtm", "--initial", "V=100,alpha=0.05,theta=0.05,h=1000"]
    cli("sim2.controls_rate", [*sim, "--duration", "1", "--controls", "elevator=5deg/s"],
        hint="elevator")  # fmt: skip
    cli("sim2.controls_empty_value", [*sim, "--duration", "1", "--controls", "elevator="],
        hint="elevator")  # fmt: skip
    cli("sim2.duration_unit", [*sim, "--duration", "10deg"], hint="duration")
    cli("sim2.dt_unit", [*sim, "--duration", "1", "--dt", "5ft"], hint="dt")
    cli("sim2.initial_unicode", ["simulate", "gtm", "--initial", "V=100,\u03b1=0.1",
                                 "--duration", "1"], hint="initial")  # fmt: skip
    cli("sim2.initial_p_absurd", ["simulate", "gtm", "--initial", "V=100,h=1000,p=1e6",
                                  "--duration", "1"], hint="p")  # fmt: skip
    # -- continue / envelope -----------------------------------------------------------------
    cli("continue2.from_huge", ["continue", "gtm", "--param", "V", "--from", "1e400", "--to",
                                "60"], hint="--from")  # fmt: skip
    cli("continue2.param_empty", ["continue", "gtm", "--param", "", "--from", "1", "--to", "2"],
        hint="param")  # fmt: skip
    env = ["envelope", "gtm", "--method", "grid"]
    cli("envelope2.grid_upper", [*env, "--grid", "3X3", "--x-range", "80,100"], "ok")
    cli("envelope2.x_range_3", [*env, "--grid", "3x3", "--x-range", "60,80,100"],
        hint="--x-range")  # fmt: skip
    cli("envelope2.x_range_semicolon", [*env, "--grid", "3x3", "--x-range", "60;100"],
        hint="--x-range")  # fmt: skip
    cli("envelope2.grid_one", [*env, "--grid", "1x1"], hint="--grid")
    # -- identify: CSV contents --------------------------------------------------------------
    csvs = {
        "const_input": ("alpha,CZ\n" + "0.5,1\n0.5,2\n0.5,3\n0.5,4\n" * 5, "alpha"),
        "text_cell": (
            "alpha,CZ\n" + "".join(f"{i},{i}\n" for i in range(20)) + "x,1\n",
            "alpha",
        ),  # fmt: skip
        "inf_cell": (
            "alpha,CZ\n" + "".join(f"{i},{i}\n" for i in range(20)) + "inf,1\n",
            "alpha",
        ),  # fmt: skip
        "bom": ("\ufeffalpha,CZ\n" + "".join(f"{i / 10},{i}\n" for i in range(20)), "ok"),
        "semicolon": ("alpha;CZ\n" + "".join(f"{i};{i}\n" for i in range(20)), "alpha"),
        "empty_cell": (
            "alpha,CZ\n" + "".join(f"{i},{i}\n" for i in range(20)) + ",1\n",
            "alpha",
        ),  # fmt: skip
        "no_target": ("alpha,CX\n" + "".join(f"{i},{i}\n" for i in range(20)), "CZ"),
        "few_rows": ("alpha,CZ\n0,1\n1,2\n2,3\n", "rows"),
        "empty_header": (",\n1,2\n3,4\n", ""),
        "quoted": ("alpha,CZ\n" + "".join(f'"{i}","{i * 2}"\n' for i in range(20)), "ok"),
    }
    for name, (text, hint) in csvs.items():
        f = d / f"c2_{name}.csv"
        f.write_text(text, encoding="utf-8")
        cli(f"identify2.csv.{name}", ["identify", str(f), "--target", "CZ", "--inputs", "alpha",
                                      "--max-order", "2"],
            "ok" if hint == "ok" else "refuse", "" if hint == "ok" else hint)  # fmt: skip
    wcsv = d / "c2_weights.csv"
    wcsv.write_text("alpha,CZ,w\n" + "".join(f"{i / 10},{i},-1\n" for i in range(20)))
    cli("identify2.weights_neg", ["identify", str(wcsv), "--target", "CZ", "--inputs", "alpha",
                                  "--max-order", "2", "--weights", "w"], hint="w")  # fmt: skip
    # -- models / schema / compare / export / import -----------------------------------------
    cli("models2.show_dir_slash", ["models", "show", str(d) + "/"], hint="")
    cli("models2.show_spaces", ["models", "show", "   "], hint="model")
    cli("models2.show_nul", ["models", "show", "gtm\x00"], hint="model")
    cli("schema2.extra_arg", ["schema", "extra"], hint="")
    cli("compare2.points_zero", ["compare", "gtm", "gtm", "--points", "0", "--no-branch"],
        hint="--points")  # fmt: skip
    cli("compare2.points_neg", ["compare", "gtm", "gtm", "--points", "-5", "--no-branch"],
        hint="--points")  # fmt: skip
    cli("compare2.points_huge", ["compare", "gtm", "gtm", "--points", str(10**12),
                                 "--no-branch"], hint="--points")  # fmt: skip
    cli("compare2.plot_file", ["compare", "gtm", "gtm", "--points", "100", "--no-branch",
                               "--plot", str(d / "data.csv")], hint="--plot")  # fmt: skip
    cli("compare2.model_missing", ["compare", "gtm", "nosuch", "--points", "100"], hint="nosuch")
    ex = ["export", "gtm"]
    cli("export2.to_bogus", [*ex, "--to", "excel", "--out", str(d / "x.xls")], hint="--to")
    cli("export2.out_missing_dir", [*ex, "--to", "daveml", "--out", str(d / "no" / "x.dml")],
        hint="--out")  # fmt: skip
    cli("export2.out_ext", [*ex, "--to", "daveml", "--out", str(d / "x.fmu")], hint="--out")
    cli("export2.mat_speed_text", [*ex, "--to", "mat", "--out", str(d / "x.mat"), "--speed",
                                   "fast"], hint="--speed")  # fmt: skip
    cli("export2.mat_speed_nan", [*ex, "--to", "mat", "--out", str(d / "x.mat"), "--speed",
                                  "100,nan"], hint="--speed")  # fmt: skip
    cli("export2.mat_speed_neg", [*ex, "--to", "mat", "--out", str(d / "x.mat"), "--speed",
                                  "-100"], hint="--speed")  # fmt: skip
    cli("export2.altitude_huge", [*ex, "--to", "mat", "--out", str(d / "x.mat"), "--speed",
                                  "100", "--altitude", "1e7"], hint="--altitude")  # fmt: skip
    cli("export2.system_bogus", [*ex, "--to", "c", "--out", str(d / "cdir"), "--system", "x"],
        hint="--system")  # fmt: skip
    cli("export2.opt_inject", [*ex, "--to", "fmu", "--out", str(d / "x.fmu"), "--speed", "100",
                               "--opt", "-O1;rm -rf /"], hint="--opt")  # fmt: skip
    cli("export2.closed_loop_missing", [*ex, "--to", "fmu", "--out", str(d / "y.fmu"),
                                        "--closed-loop", str(d / "none.yaml")],
        hint="exist")  # fmt: skip
    bomb = d / "bomb.dml"
    bomb.write_text('<?xml version="1.0"?>\n<!DOCTYPE l [<!ENTITY a "aaaaaaaaaa">'
                    + "".join(f'<!ENTITY a{i} "' + f"&a{i - 1};" * 10 + '">'
                              for i in range(1, 10)).replace("&a0;", "&a;")
                    + ']>\n<DAVEfunc>&a9;</DAVEfunc>\n')  # fmt: skip
    cli("import2.xml_bomb", ["import", str(bomb), "--out", str(d / "imp.yaml")], hint="")
    xxe = d / "xxe.dml"
    xxe.write_text('<?xml version="1.0"?>\n<!DOCTYPE l [<!ENTITY e SYSTEM "file:///etc/passwd">]>'
                   "\n<DAVEfunc>&e;</DAVEfunc>\n")  # fmt: skip
    cli("import2.xxe", ["import", str(xxe), "--out", str(d / "imp.yaml")], hint="")
    notxml = d / "notxml.dml"
    notxml.write_text("schema: upsetlab.aircraft/1\n")
    cli("import2.not_xml", ["import", str(notxml), "--out", str(d / "imp.yaml")], hint="")
    cli("import2.missing", ["import", str(d / "none.dml"), "--out", str(d / "imp.yaml")],
        hint="exist")  # fmt: skip
    cli("import2.out_ext", ["import", str(notxml), "--out", str(d / "imp.txt")], hint="--out")
    # -- db ----------------------------------------------------------------------------------
    notdb = d / "notdb.sqlite"
    notdb.write_text("this is not a database\n" * 100)
    cli("db2.init", ["db", "init", *db], "ok")
    cli("db2.not_sqlite", ["db", "list", "--db", str(notdb)], hint="")
    cli("db2.dir", ["db", "list", "--db", str(d)], hint="database")
    cli("db2.scheme", ["db", "list", "--db", "mysql://u@localhost/x"], hint="database url")
    cli("db2.limit_neg", ["db", "list", *db, "--limit", "-1"], hint="--limit")
    cli("db2.since_bad", ["db", "list", *db, "--since", "yesterday"], hint="--since")
    cli("db2.param_bad", ["db", "list", *db, "--param", "V=a..b"], hint="--param")
    cli("db2.show_missing", ["db", "show", "ffffffff", *db], hint="ffffffff")
    cli("db2.import_missing", ["db", "import", str(d / "none.zip"), *db], hint="exist")
    cli("db2.import_bad_zip", ["db", "import", str(d / "data.csv"), *db], hint="")
    # -- scenario run and sweep -------------------------------------------------------------
    sbase = {"schema": "upsetlab.scenario/1", "name": "s", "aircraft": {"model": "gtm"},
             "initial": {"trim": {"V": 100, "altitude": 1000}},
             "timeline": [{"at": 0.5, "stuck": {"aileron": "5deg"}}],
             "end": {"duration": 1.0, "dt": 0.01}}  # fmt: skip

    def scen(name, hint, fn, expect="refuse"):
        data = json.loads(json.dumps(sbase))
        fn(data)
        p = d / f"scen_{name}.yaml"
        p.write_text(yaml.safe_dump(data, sort_keys=False))
        cli(f"scenario.{name}", ["scenario", "run", str(p)], expect, hint)
        return p

    ok_scen = scen("ok", "", lambda s: None, "ok")
    scen("timeline_map", "timeline", lambda s: s.update(timeline={"at": 1}))
    scen("at_neg", "at", lambda s: s["timeline"][0].update(at=-1))
    scen("at_text", "at", lambda s: s["timeline"][0].update(at="soon"))
    scen("at_late", "at", lambda s: s["timeline"][0].update(at=5.0))
    scen("stuck_unknown", "flap", lambda s: s["timeline"][0].update(stuck={"flap": "5deg"}))
    scen("stuck_length", "aileron", lambda s: s["timeline"][0].update(stuck={"aileron": "5ft"}))
    scen("stuck_beyond", "aileron", lambda s: s["timeline"][0].update(stuck={"aileron": "80deg"}))
    scen("command_unknown", "flap", lambda s: s["timeline"].append(
        {"at": 0.2, "command": {"flap": {"step": "2deg"}}}))  # fmt: skip
    scen("command_length", "elevator", lambda s: s["timeline"].append(
        {"at": 0.2, "command": {"elevator": {"step": "2ft"}}}))  # fmt: skip
    scen("command_text", "elevator", lambda s: s["timeline"].append(
        {"at": 0.2, "command": {"elevator": {"step": "lots"}}}))  # fmt: skip
    scen("lost_unknown", "wing", lambda s: s["timeline"].append({"at": 0.2, "lost": ["wing"]}))
    scen("engine_out_unknown", "engine_3", lambda s: s["timeline"].append(
        {"at": 0.2, "engine_out": ["engine_3"]}))  # fmt: skip
    scen("set_unknown", "wingspan", lambda s: s["timeline"].append(
        {"at": 0.2, "set": {"wingspan": 3}}))  # fmt: skip
    scen("set_mass_neg", "mass", lambda s: s["timeline"].append({"at": 0.2, "set": {"mass": -1}}))
    scen("effectiveness_2", "effectiveness", lambda s: s["timeline"].append(
        {"at": 0.2, "effectiveness": {"elevator": 2}}))  # fmt: skip
    scen("events_out_of_order", "", lambda s: s["timeline"].insert(
        0, {"at": 0.8, "lost": ["rudder"]}), "ok")  # fmt: skip
    scen("two_actions", "exactly one", lambda s: s["timeline"][0].update(lost=["rudder"]))
    scen("no_end", "end", lambda s: s.pop("end"))
    scen("dt_zero", "dt", lambda s: s["end"].update(dt=0))
    scen("duration_nan", "duration", lambda s: s["end"].update(duration=float("nan")))
    scen("V_neg", "V", lambda s: s["initial"]["trim"].update(V=-100))
    scen("V_angle", "V", lambda s: s["initial"]["trim"].update(V="5deg"))
    scen("alt_low", "altitude", lambda s: s["initial"]["trim"].update(altitude=-1e6))
    scen("upset_unknown", "upset", lambda s: s["initial"].update(upset="barrel-roll"))
    scen("model_missing", "nosuch", lambda s: s["aircraft"].update(model="nosuch"))
    scen("aircraft_set_neg", "mass", lambda s: s["aircraft"].update(set={"mass": -1}))
    scen("aircraft_stuck_unknown", "flap", lambda s: s["aircraft"].update(stuck={"flap": 0.1}))
    scen("initial_controls_unknown", "flap", lambda s: s["initial"].update(
        controls={"flap": 0.1}))  # fmt: skip
    scen("initial_controls_text", "elevator", lambda s: s["initial"].update(
        controls={"elevator": "lots"}))  # fmt: skip
    scen("nz_reversed", "n_z_range", lambda s: s.update(
        metrics={"pass": {"n_z_range": [3.0, -1.0]}}))  # fmt: skip
    scen("wind_kind", "kind", lambda s: s.update(disturbances={"wind": {"kind": "tornado"}}))
    scen("seed_neg", "seed", lambda s: s.update(seed=-1))
    cli("scenario.dir", ["scenario", "run", str(d)], hint="regular")
    cli("scenario.empty", ["scenario", "run", str(d / "empty.yaml")], hint="")
    cli("scenario.aircraft_spec", ["scenario", "run", str(d / "mass_neg.yaml")], hint="schema")
    cli("scenario.plot_ext", ["scenario", "run", str(ok_scen), "--plot", str(d / "p.bmp2")],
        hint="--plot")  # fmt: skip
    cli("scenario.html_dir", ["scenario", "run", str(ok_scen), "--html", str(d / "no" / "a.html")],
        hint="--html")  # fmt: skip
    sw = ["sweep", str(ok_scen)]
    cli("sweep.scheduler_bad", [*sw, "--vary", "initial.trim.V=80,90", "--scheduler", "none"],
        hint="scheduler")  # fmt: skip
    for v, hint in [("initial.trim.V=1:2", "initial.trim.V"), ("initial.trim.V=80:100:0",
                    "initial.trim.V"), ("=1:2:3", "--vary"), ("initial.trim.V=uniform(100,80)",
                    "initial.trim.V"), ("initial.trim.V=normal(90,-1)", "initial.trim.V"),
                    ("initial.trim.V=80:100:100000000", "initial.trim.V"),
                    ("bogus.path=1:2:3", "bogus"), ("initial.trim.V=a,b", "initial.trim.V"),
                    ("initial.trim.V=nan:100:3", "initial.trim.V")]:  # fmt: skip
        cli(f"sweep.vary.{v}", [*sw, "--vary", v], hint=hint)
    cli("sweep.samples_neg", [*sw, "--vary", "initial.trim.V=uniform(80,100)", "--samples",
                              "-3"], hint="--samples")  # fmt: skip
    cli("sweep.workers_zero", [*sw, "--vary", "initial.trim.V=80,90", "--workers", "0"],
        hint="--workers")  # fmt: skip
    cli("sweep.out_ext", [*sw, "--vary", "initial.trim.V=80,90", "--out", str(d / "r.xlsx")],
        hint="--out")  # fmt: skip
    # -- control design / analyze ------------------------------------------------------------
    cd = ["control", "design", "gtm", "--regulate", "V,gamma,psi_dot,beta", "--schedule",
          "V=90:100:2"]  # fmt: skip
    for args, hint in [
                       (["--schedule", "V=80:120:0"], "--schedule"),
                       (["--schedule", "V=80:120:100000"], "--schedule"),
                       (["--schedule", "bogus=1:2:3"], "bogus"),
                       (["--schedule", "V"], "--schedule"),
                       (["--method", "pid"], "--method"),
                       (["--regulate", "bogus"], "bogus"),
                       (["--weaken", "elevator=2"], "elevator"),
                       (["--weaken", "elevator=-1"], "elevator"),
                       (["--damage", "rudder=1.5"], "rudder"),
                       (["--damage", "bogus=0.3"], "bogus"),
                       (["--lost", "bogus"], "bogus"),
                       (["--engine-out", "engine_3"], "engine_3"),
                       (["--altitude", "nan"], "--altitude"),
                       (["--out", str(d / "c.txt")], "--out"),
                       (["--mat", str(d / "no" / "c.mat")], "--mat")]:  # fmt: skip
        cli("control.design." + "_".join(args)[:60].replace("/", ""), [*cd, *args], hint=hint)
    cli("control.analyze.missing", ["control", "analyze", str(d / "none.yaml")], hint="exist")
    cli("control.analyze.spec_file", ["control", "analyze", str(d / "mass_neg.yaml")], hint="")
    cli("control.analyze.empty", ["control", "analyze", str(d / "empty.yaml")], hint="")
    # -- API: wrong types and shapes ---------------------------------------------------------
    L = "ul.level(100, 0)"
    for code, hint in [
        ("ul.trim(cm, None)", "motion"),
        (f"ul.trim(cm, {L}, params=[1, 2])", "params"),
        (f"ul.trim(cm, {L}, params={{'mass': None}})", "mass"),
        (f"ul.trim(cm, {L}, params={{'mass': np.array([1.0, 2.0])}})", "mass"),
        (f"ul.trim(cm, {L}, stuck={{'aileron': '5deg'}})", "aileron"),
        (f"ul.trim(cm, {L}, stuck={{'aileron': float('nan')}})", "aileron"),
        (f"ul.trim(cm, {L}, stuck={{'flap': 0.1}})", "flap"),
        (f"ul.trim(cm, {L}, initial_guess=np.zeros(3))", "initial_guess"),
        (f"ul.trim(cm, {L}, method=None)", "method"),
        (f"ul.trim(cm, {L}, options={{'bogus': 1}})", "bogus"),
        ("ul.trim(None, ul.level(100, 0))", "model"),
        ("ul.level(float('inf'))", "V"),
        ("ul.level(100, altitude=None)", "altitude"),
        ("ul.turn(100, 0.1, bank=0.2)", "bank"),
        ("ul.climb(100, float('nan'))", "gamma"),
        ("ul.sideslip(100, 3.0)", "beta"),
        ("ul.simulate(cm, np.zeros(3), duration=1)", "initial"),
        ("ul.simulate(cm, np.full(12, np.nan), duration=1)", "initial"),
        ("ul.simulate(cm, {'V': np.array([100.0, 90.0])}, duration=1)", "V"),
        ("ul.simulate(cm, {'V': 100, 'h': 1000}, [1, 2], duration=1)", "controls"),
        (
            "ul.simulate(cm, {'V': 100, 'h': 1000}, {'elevator': np.zeros(5)}, duration=1)",
            "elevator",
        ),
        (
            "ul.simulate(cm, {'V': 100, 'h': 1000}, {'elevator': ([0, 1], [0])}, duration=1)",
            "elevator",
        ),
        (
            "ul.simulate(cm, {'V': 100, 'h': 1000}, {'elevator': ([1, 0], [0, 0])}, duration=1)",
            "elevator",
        ),
        ("ul.simulate(cm, {'V': 100, 'h': 1000}, duration=None)", "duration"),
        ("ul.simulate(cm, {'V': 100, 'h': 1000}, duration=1, dt=None)", "dt"),
        ("ul.simulate(cm, {'V': 100, 'h': 1000}, duration=1, params={'mass': '5'})", "mass"),
        ("ul.simulate(cm, {'V': 100, 'h': 1000}, duration=1, events=[5])", "event"),
        ("ul.simulate(None, {'V': 100, 'h': 1000}, duration=1)", "model"),
        ("ul.linearize(cm, np.zeros(3), np.zeros(2))", "x"),
        ("ul.linearize(cm, None, None)", "x"),
        ("ul.envelope(cm, x='bogus', grid=(3, 3), method='grid')", "bogus"),
        ("ul.envelope(cm, x_range=(60.0,), grid=(3, 3), method='grid')", "x_range"),
        ("ul.envelope(cm, x_range=(110.0, 60.0), grid=(3, 3), method='grid')", "x_range"),
        ("ul.envelope(cm, grid=None, method='grid')", "grid"),
        ("ul.envelope(cm, grid=(3,), method='grid')", "grid"),
        ("ul.envelope(cm, grid=(3, 3), method=None)", "method"),
        ("ul.envelope(cm, grid=(3, 3), method='grid', stuck={'flap': 0.1})", "flap"),
        ("ul.mof({'a': np.linspace(0, 1, 50)}, 'z', ['a'], 2)", "z"),
        ("ul.mof({'a': np.linspace(0, 1, 50), 'z': np.ones(50)}, 'z', ['b'], 2)", "b"),
        ("ul.mof({'a': np.linspace(0, 1, 50)}, np.ones(7), ['a'], 2)", "target"),
        (
            "ul.mof({'a': np.r_[np.nan, np.linspace(0, 1, 49)], 'z': np.ones(50)}, 'z', ['a'], 2)",
            "a",
        ),
        ("ul.mof({'a': np.linspace(0, 1, 50), 'z': np.ones(50)}, 'z', [], 2)", "inputs"),
        ("ul.mof({'a': np.linspace(0, 1, 50), 'z': np.ones(50)}, 'z', 'a', 2)", "ok"),
        ("ul.mof({'a': np.linspace(0, 1, 50), 'z': np.ones(50)}, 'z', ['a'], {'b': 2})", "b"),
        (
            "ul.mof({'a': np.linspace(0, 1, 50), 'z': np.ones(50)}, 'z', ['a'], 2, method='bogus')",
            "method",
        ),
        ("ul.mof({'a': np.linspace(0, 1, 50), 'z': np.ones(40)}, 'z', ['a'], 2)", "z"),
        ("ul.design_regulator(cm, {'V': 100}, None)", "schedule"),
        ("ul.design_regulator(cm, {'bogus': 1.0}, {'V': [90.0, 100.0]})", "bogus"),
        ("ul.design_regulator(cm, R4, {'V': []})", "schedule"),
        ("ul.design_regulator(cm, R4, {'V': [90.0]}, method='pid')", "method"),
        ("ul.design_regulator(cm, R4, {'V': [90.0]}, altitude=float('nan'))", "altitude"),
        (
            "ul.design_regulator(cm, R4, {'V': [90.0]}, antiwindup_time=-1)",
            "antiwindup_time",
        ),
        ("ul.design_regulator(cm, R4, {'V': [90.0]}, weights={'bogus': 1})", "bogus"),
        (f"ul.continue_trim(cm, {L}, None, (60.0, 100.0))", "parameter"),
        (f"ul.continue_trim(cm, {L}, 'V', (60.0, 80.0, 100.0))", "mu_range"),
        (f"ul.continue_trim(cm, {L}, 'V', '60,100')", "mu_range"),
        (f"ul.continue_trim(cm, {L}, 'V', (60.0, 100.0), direction=5)", "direction"),
        (f"ul.continue_trim(cm, {L}, 'V', (60.0, 100.0), method='bogus')", "method"),
        (f"ul.continue_trim(cm, {L}, 'V', (60.0, 100.0), free=['bogus'])", "bogus"),
        ("ul.load_model(None)", "model"),
        ("ul.load_model(123)", "model"),
        ("ul.load_model('')", "model"),
        ("ul.load_spec('gtm\\x00')", "model"),
        ("ul.Failure(stuck={'aileron': 'x'})", "aileron"),
        ("ul.Failure(weakened={'elevator': 2.0})", "elevator"),
    ]:
        api("api2." + code[3:70], code, *(("ok", "") if hint == "ok" else ("refuse", hint)))
    S2 = "ul.simulate(cm, {'V': 100, 'h': 1000}, duration=1"
    for code, hint in [
        (S2 + ", params=[1, 2])", "params"),
        (S2 + ", params={'mass': None})", "mass"),
        (S2 + ", params={'mass': np.array([1.0, 2.0])})", "mass"),
        (S2 + ", params={1: 2.0})", "params"),
        ("ul.envelope(cm, grid=(3, 3), method='grid', params=[1])", "params"),
        (f"ul.continue_trim(cm, {L}, 'V', (60.0, 100.0), params=[1])", "params"),
        (f"ul.continue_trim(cm, {L}, 'V', (60.0, 100.0), stuck=['aileron'])", "stuck"),
        ("ul.turn(100, bank=1e308)", "bank"),
        (f"ul.trim(cm, {L}, initial_guess={{'bogus': 1}})", "initial_guess"),
        ("ul.Failure(lost='rudder')", "lost"),
    ]:
        api("api3." + code[3:70], code, hint=hint)
    data_csv = str(d / "data.csv")
    for args, hint in [
        ([*trim, "--speed", "100", "--set", "mass=1\nweight=2"], "mass"),
        ([*trim, "--speed", "100", "--regulate", ",,"], "--regulate"),
        (["identify", data_csv, "--target", "", "--inputs", "alpha", "--max-order", "2"],
         "target"),
        (["identify", data_csv, "--target", "CZ", "--inputs", ",,", "--max-order", "2"],
         "--inputs"),
        (["identify", data_csv, "--target", "CZ", "--inputs", "alpha", "--max-order", ""],
         "max-order"),
        (["models", "show", "gtm\nname"], "model"),
        (["envelope", "gtm", "--method", "grid", "--grid", "3x3", "--x", "mass"], "mass"),
    ]:  # fmt: skip
        cli("cli3." + "_".join(args)[:60].replace("/", ""), args, hint=hint)
    cli("cli3.speed_newline", [*trim, "--speed", "100\n"], "ok")  # whitespace around a number
    scen("state_h_angle", "h", lambda s: s["initial"].update(state={"h": "5deg"}))
    scen("sensor_noise_neg", "noise", lambda s: s.update(sensors={"noise": {"q": -1.0}}))
    scen("engage_nothing", "engage", lambda s: s["timeline"].append({"at": 0.2, "engage": {}}))
    scen("disengage_first", "disengage", lambda s: s["timeline"].append(
        {"at": 0.2, "disengage": {}}))  # fmt: skip
    scen("dt_not_divisor", "dt", lambda s: s["end"].update(dt=0.03))
    scen("timeline_huge_at", "at", lambda s: s["timeline"][0].update(at=1e300))
    U = "__import__('upsetlab.model.units', fromlist=['x']).parse_quantity({t!r}, field='q')"
    for t in ("5 d\u00e9g", "5e", "--5", "0x10", "5deg/", "/s", "5 deg/s/s"):
        api(f"api2.units.{t}", U.format(t=t), hint="q")
    api("api2.units.underflow", U.format(t="1e-400deg"), "ok")  # 0 rad: tiny, not wrong


def cases(d: Path) -> list[dict]:
    """Every case: id, kind (cli/api), argv or code, expect (refuse/flag/ok), field hint."""
    C: list[dict] = []

    def cli(cid, argv, expect="refuse", hint=""):
        C.append({"id": cid, "kind": "cli", "argv": argv, "expect": expect, "hint": hint})

    def api(cid, code, expect="refuse", hint=""):
        C.append({"id": cid, "kind": "api", "code": code, "expect": expect, "hint": hint})

    for cid, path, hint in _spec_files(d):
        exp, hint = ("ok", "") if hint == OK else ("refuse", hint)
        cli(cid + ".cli", ["models", "show", path, "--json"], exp, hint=hint)
        api(cid + ".api", f"ul.AircraftSpec.load({path!r})", exp, hint=hint)
    # -- trim: quantities of the wrong kind, absurd values ----------------------------------
    trim = ["trim", "gtm"]
    cli("trim.ok", [*trim, "--speed", "100"], "ok")
    cli("trim.ok_kt", [*trim, "--speed", "60kt"], "ok")
    for v, why in [("5deg", "angle"), ("3rad", "angle"), ("100ft", "length"), ("20N", "force"),
                   ("1rad/s", "rate"), ("abc", "text"), ("", "empty"), ("nan", "nan"),
                   ("inf", "inf"), ("-inf", "inf"), ("1e400", "overflow"), ("-100", "negative"),
                   ("0", "zero"), ("1e-300", "tiny"), ("1e9", "huge"), ("100 furlongs", "unit"),
                   ("100ft/s/s", "unit"), ("0x64", "hex"), ("1_00", "underscore"),
                   ("100%", "percent"), ("--", "dash"), ("1e5kt", "huge kt"),
                   ("3e8m/s", "light"), ("100,200", "two")]:  # fmt: skip
        cli(f"trim.speed.{why}.{v}", [*trim, "--speed", v], hint="--speed")
    for v, why in [("3rad", "angle"), ("5deg", "angle"), ("-1e5", "below atmosphere"),
                   ("1e7", "above atmosphere"), ("1e6m", "above"), ("100kt", "velocity"),
                   ("nan", "nan"), ("abc", "text"), ("-30000m", "below")]:  # fmt: skip
        cli(f"trim.altitude.{why}.{v}", [*trim, "--speed", "100", "--altitude", v],
            hint="--altitude")  # fmt: skip
    for v, why in [("100ft", "length"), ("5kt", "velocity"), ("2", "beyond 90deg"),
                   ("200deg", "beyond"), ("nan", "nan"), ("1rad/s", "rate")]:  # fmt: skip
        cli(f"trim.gamma.{why}.{v}", [*trim, "--speed", "100", "--gamma", v], hint="--gamma")
    for v, why in [("5deg", "angle not rate"), ("100ft", "length"), ("50rad/s", "absurd"),
                   ("nan", "nan")]:  # fmt: skip
        cli(f"trim.turn_rate.{why}.{v}", [*trim, "--speed", "100", "--turn-rate", v],
            hint="--turn-rate")  # fmt: skip
    for v, why in [("5ft", "length"), ("100deg", "beyond 90"), ("5deg/s", "rate")]:
        cli(f"trim.bank.{why}.{v}", [*trim, "--speed", "100", "--bank", v], hint="--bank")
    for v, why in [("5m", "length"), ("100deg", "beyond"), ("5N", "force")]:
        cli(f"trim.sideslip.{why}.{v}", [*trim, "--speed", "100", "--sideslip", v],
            hint="--sideslip")  # fmt: skip
    cli("trim.turn_and_bank", [*trim, "--speed", "100", "--turn-rate", "0.1", "--bank", "0.1"],
        hint="--turn-rate")  # fmt: skip
    for v, hint in [("mass=-1", "mass"), ("mass=0", "mass"), ("Ixx=-5", "Ixx"),
                    ("Iyy=0", "Iyy"), ("weight=0", "weight"), ("weight=-100", "weight"),
                    ("g=0", "g"), ("g=-32", "g"), ("mass=abc", "mass"), ("foo=1", "foo"),
                    ("mass=1,mass=2", "mass"), ("xcg=nan", "xcg"), ("Ixz=1e9", "Ixz"),
                    ("Ixx=0.001", "Ixx"), ("mass=5deg", "mass"), ("weight=10deg", "weight"),
                    ("x_cg=3rad", "x_cg"), ("mass", "mass"), ("=5", "--set"),
                    ("mass==5", "mass"), ("mass=1e400", "mass"), ("elevator.effectiveness=-1",
                    "effectiveness"), ("engine_left.factor=-2", "factor"),
                    ("mass=1;rm -rf", "mass"), ("__import__('os')=1", "--set"),
                    ("altitude=-1e5", "altitude"), ("mass=1e-30", "mass"),
                    ("weight=1e30", "weight"), ("mass=1e30", "mass")]:  # fmt: skip
        cli(f"trim.set.{v}", [*trim, "--speed", "100", "--set", v], hint=hint)
    for v, hint in [("elevator=100deg", "elevator"), ("aileron=5ft", "aileron"),
                    ("wing=1", "wing"), ("aileron=1deg,aileron=2deg", "aileron"),
                    ("aileron", "aileron"), ("aileron=nan", "aileron"),
                    ("thrust=1e9", "thrust")]:  # fmt: skip
        cli(f"trim.stuck.{v}", [*trim, "--speed", "100", "--stuck", v], hint=hint)
    for v, hint in [("V=5deg", "V"), ("bogus=1", "bogus"), ("V=100,V=200", "V"),
                    ("V,V", "V"), ("V=abc", "V"), ("alpha=10ft", "alpha")]:  # fmt: skip
        cli(f"trim.regulate.{v}", [*trim, "--regulate", v, "--speed", "100"], hint=hint)
    cli("trim.method", [*trim, "--speed", "100", "--method", "magic"], hint="--method")
    cli("trim.coordination", [*trim, "--speed", "100", "--bank", "0.2", "--coordination", "x"],
        hint="--coordination")  # fmt: skip
    cli("trim.no_speed", trim, hint="--speed")
    cli("trim.bad_model", ["trim", "no-such-model", "--speed", "100"], hint="model")
    cli("trim.model_dir", ["trim", str(d), "--speed", "100"], hint="")
    cli("linearize.save_missing_dir", ["linearize", "gtm", "--speed", "100", SAVE,
                                       str(d / "no" / "x.npz")], hint=SAVE)  # fmt: skip
    cli("linearize.save_ext", ["linearize", "gtm", "--speed", "100", SAVE,
                               str(d / "x.txt")], hint=SAVE)  # fmt: skip
    cli("linearize.save_dir", ["linearize", "gtm", "--speed", "100", SAVE, str(d)],
        hint=SAVE)  # fmt: skip
    cli("linearize.outputs", ["linearize", "gtm", "--speed", "100", "--outputs", "bogus"],
        hint="bogus")  # fmt: skip
    cli("linearize.outputs_dup", ["linearize", "gtm", "--speed", "100", "--outputs", "V,V"],
        hint="V")  # fmt: skip
    # -- simulate ------------------------------------------------------------------------------
    sim = ["simulate", "gtm", "--initial", "V=100,alpha=0.05,theta=0.05,h=1000"]
    cli("sim.ok", [*sim, "--duration", "1"], "ok")
    cli("sim.no_initial", ["simulate", "gtm", "--duration", "1"], hint="initial")
    cli("sim.only_h", ["simulate", "gtm", "--initial", "h=1000", "--duration", "1"],
        hint="initial")  # fmt: skip
    for v, hint in [("V=100,V=200", "V"), ("V=5deg", "V"), ("h=-1e5", "h"), ("h=1e7", "h"),
                    ("foo=1", "foo"), ("alpha=10ft", "alpha"), ("V=-5,h=100", "V"),
                    ("V=nan", "V"), ("V=100,u=100", "u"), ("alpha=0.1", "alpha"),
                    ("V=1e30,h=100", "V"), ("theta=5ft,V=100", "theta"), ("V", "V"),
                    ("V=100,,h=1000,", "")]:  # fmt: skip
        cli(f"sim.initial.{v}", ["simulate", "gtm", "--initial", v, "--duration", "1"],
            "refuse" if v != "V=100,,h=1000," else "ok", hint=hint)  # fmt: skip
    for v, hint, exp in [("elevator=100deg", "elevator", "flag"),
                         ("thrust=1e6", "thrust", "flag"), ("thrust=-5", "thrust", "flag"),
                         ("elevator=5ft", "elevator", "refuse"), ("wing=1", "wing", "refuse"),
                         ("elevator=1deg,elevator=2deg", "elevator", "refuse"),
                         ("elevator=nan", "elevator", "refuse")]:  # fmt: skip
        cli(f"sim.controls.{v}", [*sim, "--controls", v, "--duration", "1"], exp, hint)
    for v in ("1e9", "-1", "0", "nan", "inf", "1e6"):
        cli(f"sim.duration.{v}", [*sim, "--duration", v], hint="duration")
    for v in ("1e-9", "0", "-0.01", "nan", "100", "1e-7"):
        cli(f"sim.dt.{v}", [*sim, "--duration", "10", "--dt", v], hint="dt")
    cli("sim.method", [*sim, "--method", "euler"], hint="method")
    cli("sim.csv_missing_dir", [*sim, "--duration", "1", "--csv", str(d / "no" / "x.csv")],
        hint="--csv")  # fmt: skip
    cli("sim.csv_ext", [*sim, "--duration", "1", "--csv", str(d / "x.xlsx")], hint="--csv")
    cli("sim.csv_dir", [*sim, "--duration", "1", "--csv", str(d)], hint="--csv")
    cli("sim.set_mass_neg", [*sim, "--duration", "1", "--set", "mass=-1"], hint="mass")
    cli("sim.set_Ixx_neg", [*sim, "--duration", "1", "--set", "Ixx=-5"], hint="Ixx")
    cli("sim.set_g_zero", [*sim, "--duration", "1", "--set", "g=0"], "ok")  # zero-g allowed
    cli("sim.set_g_neg", [*sim, "--duration", "1", "--set", "g=-1"], hint="g")
    cli("sim.stuck_unknown", [*sim, "--duration", "1", "--stuck", "flap=1"], hint="flap")
    cli("sim.stuck_beyond", [*sim, "--duration", "1", "--stuck", "aileron=80deg"],
        hint="aileron")  # fmt: skip
    # -- continue ----------------------------------------------------------------------------
    cont = ["continue", "gtm"]
    for args, hint in [
        (["--param", "mass", "--from", "1", "--to", "-1", "--speed", "100"], "mass"),
        (["--param", "mass", "--from", "0", "--to", "5", "--speed", "100"], "mass"),
        (["--param", "Ixx", "--from", "1", "--to", "-1", "--speed", "100"], "Ixx"),
        (["--param", "g", "--from", "32", "--to", "-1", "--speed", "100"], "g"),
        (["--param", "altitude", "--from", "0", "--to", "-1e6", "--speed", "100"], "altitude"),
        (["--param", "bogus", "--from", "0", "--to", "1", "--speed", "100"], "bogus"),
        (["--param", "V", "--from", "5deg", "--to", "60"], "--from"),
        (["--param", "V", "--from", "100", "--to", "100"], "--from"),
        (["--param", "V", "--from", "nan", "--to", "60"], "--from"),
        (["--param", "V", "--from", "100"], "--to"),
        (["--param", "V", "--from", "100", "--to", "60", "--method", "magic"], "--method"),
        (["--param", "V", "--from", "100", "--to", "60", "--motion", "loop"], "--motion"),
        (["--param", "V", "--from", "100", "--to", "60", "--motion", "climb"], "--gamma"),
        (["--param", "V", "--from", "100", "--to", "60", "--plot", str(d / "no" / "x.png")],
         "--plot"),
        (["--param", "V", "--from", "100", "--to", "60", "--plot", str(d / "x.docx")],
         "--plot"),
        (["--param", "V", "--from", "100", "--to", "60", "--vars", "bogus", "--plot",
          str(d / "ok.png")], "bogus"),
        (["--param", "V", "--from", "100", "--to", "-60"], "V"),
        (["--param", "gamma", "--from", "0", "--to", "100ft", "--speed", "100"], "--to"),
        (["--param", "elevator.effectiveness", "--from", "1", "--to", "-1", "--speed", "100"],
         "effectiveness"),
        (["--param", "V", "--from", "100", "--to", "60", "--altitude", "-1e5"], "--altitude"),
        (["--param", "V", "--from", "100", "--to", "60", "--set", "mass=-1"], "mass"),
    ]:  # fmt: skip
        cli("continue." + "_".join(a.replace("/", "") for a in args[:6])[:70], [*cont, *args],
            hint=hint)  # fmt: skip
    # -- envelope ----------------------------------------------------------------------------
    env = ["envelope", "gtm", "--method", "grid"]
    for g in ("0x0", "1000000x1000000", "axb", "-5x3", "2.5x3", "21", "3x3x3", "x", "21x"):
        cli(f"envelope.grid.{g}", [*env, "--grid", g], hint="--grid")
    for r, hint in [("1,1", "--x-range"), ("110,60", "--x-range"), ("60", "--x-range"),
                    ("5deg,10deg", "--x-range"), ("nan,100", "--x-range"),
                    ("-100,100", "--x-range"), ("60,1e9", "--x-range")]:  # fmt: skip
        cli(f"envelope.x_range.{r}", [*env, "--grid", "3x3", "--x-range", r], hint=hint)
    cli("envelope.y_range_ft", [*env, "--grid", "3x3", "--y-range", "0,100ft"], hint="--y-range")
    cli("envelope.x_bogus", [*env, "--grid", "3x3", "--x", "bogus"], hint="bogus")
    cli("envelope.same_axes", [*env, "--grid", "3x3", "--x", "V", "--y", "V"], hint="V")
    cli("envelope.method", ["envelope", "gtm", "--method", "magic"], hint="method")
    cli("envelope.stability", [*env, "--stability", "magic"], hint="stability")
    cli("envelope.plot_dir", [*env, "--grid", "3x3", "--plot", str(d / "no" / "e.png")],
        hint="--plot")  # fmt: skip
    cli("envelope.plot_ext", [*env, "--grid", "3x3", "--plot", str(d / "e.exe")], hint="--plot")
    cli("envelope.set_mass", [*env, "--grid", "3x3", "--set", "mass=-1"], hint="mass")
    # -- identify ----------------------------------------------------------------------------
    csv = d / "data.csv"
    csv.write_text("alpha,CZ\n" + "".join(f"{i / 100},{-i / 50}\n" for i in range(50)))
    ident = ["identify", str(csv), "--target", "CZ", "--inputs", "alpha"]
    cli("identify.ok", [*ident, "--max-order", "2"], "ok")
    for dpath, hint in [("/dev/zero", "regular"), (str(d / "fifo.yaml"), "regular"),
                        (str(d / "missing.csv"), "exist"), (str(d), "regular"),
                        (str(d / "big.yaml"), "bytes"), (str(d / "binary.yaml"), "line"),
                        (str(d / "empty.yaml"), "empty")]:  # fmt: skip
        cli(f"identify.data.{Path(dpath).name}", ["identify", dpath, "--target", "CZ",
                                                   "--inputs", "alpha", "--max-order", "2"],
            hint=hint)  # fmt: skip
    for mo, hint in [("1000000", "max_order"), ("alpha=-1", "alpha"), ("alpha=2.5", "alpha"),
                     ("alpha=2,alpha=3", "alpha"), ("beta=2", "beta"), ("x", "max-order"),
                     ("alpha", "alpha")]:  # fmt: skip
        cli(f"identify.max_order.{mo}", [*ident, "--max-order", mo], hint=hint)
    cli("identify.inputs_bogus", ["identify", str(csv), "--target", "CZ", "--inputs", "beta",
                                  "--max-order", "2"], hint="beta")  # fmt: skip
    cli("identify.inputs_dup", ["identify", str(csv), "--target", "CZ", "--inputs",
                                "alpha,alpha", "--max-order", "2"], hint="alpha")  # fmt: skip
    cli("identify.target_bogus", ["identify", str(csv), "--target", "CL", "--inputs", "alpha",
                                  "--max-order", "2"], hint="CL")  # fmt: skip
    cli("identify.total_neg", [*ident, "--max-order", "2", "--max-total-order", "-1"],
        hint="max-total-order")  # fmt: skip
    cli("identify.noise_neg", [*ident, "--max-order", "2", "--noise-variance", "-1"],
        hint="noise")  # fmt: skip
    cli("identify.component_dir", [*ident, "--max-order", "2", "--component",
                                   str(d / "no" / "c.yaml")], hint="--component")  # fmt: skip
    cli("identify.plot_ext", [*ident, "--max-order", "2", "--plot", str(d / "p.foo")],
        hint="--plot")  # fmt: skip
    wide = d / "wide.csv"
    names = [f"x{i}" for i in range(12)]
    wide.write_text(",".join([*names, "z"]) + "\n" + "1," * 12 + "1\n")
    cli("identify.candidates", ["identify", str(wide), "--target", "z", "--inputs",
                                ",".join(names), "--max-order", "12"],
        hint="candidate")  # fmt: skip
    # -- more careless input ------------------------------------------------------------------
    cli("misc.model_empty", ["models", "show", ""], hint="model")
    cli("misc.speed_spaces", [*trim, "--speed", "   "], hint="--speed")
    cli("misc.speed_long", [*trim, "--speed", "1" * 100000], hint="--speed")
    cli("misc.set_commas", [*trim, "--speed", "100", "--set", ",,,"], "ok")
    cli("misc.set_eq", [*trim, "--speed", "100", "--set", "=,="], hint="--set")
    cli("misc.set_scale_nan", [*trim, "--speed", "100", "--set", "scale_CX=nan"], hint="scale_CX")
    cli("misc.set_mass_tiny", [*trim, "--speed", "100", "--set", "mass=1e-300"], hint="mass")
    cli("misc.set_mass_weight", [*trim, "--speed", "100", "--set", "mass=5,weight=100"],
        hint="weight")  # fmt: skip
    cli("misc.set_unicode", [*trim, "--speed", "100", "--set", "mäss=1"], hint="--set")
    cli("misc.initial_huge_alpha", ["simulate", "gtm", "--initial", "V=100,alpha=1e308",
                                    "--duration", "1"], "flag", "alpha")  # fmt: skip
    cli("misc.sim_dt_large", ["simulate", "gtm", "--initial", "V=100,h=1000", "--dt", "5",
                              "--duration", "10"], "flag", "")  # fmt: skip
    cli("misc.sim_duration_tiny", [*sim, "--duration", "1e-300"], hint="dt")
    cli("misc.sim_json_nonfinite", ["simulate", "gtm", "--initial", "V=0,h=1000",
                                    "--duration", "1", "--json"], "flag", "")  # fmt: skip
    cli("misc.continue_tiny_range", ["continue", "gtm", "--param", "V", "--from", "100",
                                     "--to", "100.0000001"], "ok")  # fmt: skip
    cli("misc.continue_huge_xcg", ["continue", "gtm", "--param", "x_cg", "--from", "-1e9",
                                   "--to", "1e9", "--speed", "100"], "flag", "x_cg")  # fmt: skip
    cli(
        "misc.envelope_psidot",
        [
            "envelope",
            "gtm",
            "--method",
            "grid",
            "--grid",
            "3x3",
            "--y",
            "psi_dot",
            "--y-range",
            "-50,50",
        ],
        "ok",
    )  # an honest empty envelope
    cli("misc.demo_out_file", ["demo", "--out", str(d / "data.csv")], hint="--out")
    cli("misc.demo_out_missing", ["demo", "--out", str(d / "no" / "deeper")], hint="--out")
    bad_csvs = {
        "nonnumeric": "alpha,CZ\na,b\nc,d\n",
        "dupheader": "alpha,alpha,CZ\n1,2,3\n4,5,6\n",
        "onerow": "alpha,CZ\n0.1,0.2\n",
        "nan": "alpha,CZ\nnan,nan\nnan,nan\n",
        "ragged": "alpha,CZ\n1,2,3,4\n5\n",
        "headeronly": "alpha,CZ\n",
    }
    for name, text in bad_csvs.items():
        f = d / f"{name}.csv"
        f.write_text(text)
        cli(f"misc.csv.{name}", ["identify", str(f), "--target", "CZ", "--inputs", "alpha",
                                 "--max-order", "2"], hint="")  # fmt: skip
    cli("misc.csv_weights_bogus", [*ident, "--max-order", "2", "--weights", "w"], hint="w")
    many = d / "many_effectors.yaml"
    base = yaml.safe_load((Path(__file__).resolve().parents[1] / "src/upsetlab/model/builtin"
                           / "gtm.yaml").read_text()) if False else None  # fmt: skip
    del base
    many.write_text("schema: upsetlab.aircraft/1\nname: x\nitems: [" + "1," * 1_500_000 + "1]\n")
    cli("misc.spec_many_nodes", ["models", "show", str(many)], hint="values")
    jnan = d / "nan.json"
    jnan.write_text('{"schema": "upsetlab.aircraft/1", "name": "x", "mass": {"mass": NaN}}')
    cli("misc.json_nan", ["models", "show", str(jnan)], hint="mass")
    # -- API -----------------------------------------------------------------------------------
    S = "ul.simulate(cm, {'V': 100, 'alpha': 0.05, 'theta': 0.05, 'h': 1000}"
    api("api.sim.ok", S + ", duration=1)", "ok")
    api("api.sim.duration_1e9", S + ", duration=1e9)", hint="duration")
    api("api.sim.dt_1e-9", S + ", duration=10, dt=1e-9)", hint="dt")
    api("api.sim.dt_str", S + ", duration=1, dt='0.01')", hint="dt")
    api("api.sim.duration_bool", S + ", duration=True)", hint="duration")
    api("api.sim.chunk_0", S + ", duration=1, chunk_steps=0)", hint="chunk_steps")
    api("api.sim.chunk_float", S + ", duration=1, chunk_steps=2.5)", hint="chunk_steps")
    api("api.sim.rtol_neg", S + ", duration=1, method='RK45', rtol=-1)", hint="rtol")
    api("api.sim.method", S + ", duration=1, method='euler')", hint="method")
    api("api.sim.no_initial", "ul.simulate(cm, {}, duration=1)", hint="initial")
    api("api.sim.params_mass", S + ", duration=1, params={'mass': -1})", hint="mass")
    api("api.sim.params_g", S + ", duration=1, params={'g': 0})", "ok")  # zero-g: allowed
    api("api.sim.params_g_neg", S + ", duration=1, params={'g': -1})", hint="g")
    api("api.sim.params_Ixx", S + ", duration=1, params={'Ixx': -1})", hint="Ixx")
    api("api.sim.params_nan", S + ", duration=1, params={'mass': float('nan')})", hint="mass")
    api("api.sim.params_unknown", S + ", duration=1, params={'wing': 1})", hint="wing")
    api("api.sim.ctrl_beyond", S + ", {'elevator': 1.0}, duration=1)", "flag", "elevator")
    api("api.sim.ctrl_fn_raises", S + ", {'elevator': lambda t: 1/0}, duration=1)",
        hint="elevator")  # fmt: skip
    api("api.sim.ctrl_fn_nan", S + ", {'elevator': lambda t: float('nan')}, duration=1)",
        hint="elevator")  # fmt: skip
    api("api.sim.ctrl_table_nan", S + ", {'elevator': ([0, 1], [0, float('nan')])}, "
        "duration=1)", hint="elevator")  # fmt: skip
    api("api.sim.ctrl_str", S + ", {'elevator': '5deg'}, duration=1)", hint="elevator")
    api("api.sim.event_raises", S + ", duration=1, events=[lambda t, x: 1/0])", hint="event")
    api("api.sim.initial_vec", "ul.simulate(cm, [1, 2, 3], duration=1)", hint="initial")
    api("api.sim.initial_str", "ul.simulate(cm, {'V': '100'}, duration=1)", hint="V")
    api("api.sim.h_low", "ul.simulate(cm, {'V': 100, 'h': -1e5}, duration=1)", hint="h")
    api("api.sim.h_high", "ul.simulate(cm, {'V': 100, 'h': 1e7}, duration=1)", hint="h")
    api("api.sim.climb_out", "ul.simulate(cm, {'V': 3000, 'theta': 1.5, 'h': 150000}, "
        "{'thrust': 30}, duration=2)", "flag", "altitude")  # fmt: skip
    T = "ul.trim(cm, ul.level(100, {h}), params={p})"
    api("api.trim.ok", T.format(h=0, p=None), "ok")
    api("api.trim.h_low", T.format(h=-1e5, p=None), hint="altitude")
    api("api.trim.h_nan", T.format(h="float('nan')", p=None), hint="altitude")
    api("api.trim.mass_neg", T.format(h=0, p={"mass": -1}), hint="mass")
    api("api.trim.weight", T.format(h=0, p={"weight": 0}), hint="weight")
    api("api.trim.Ixz", T.format(h=0, p={"Ixz": 1e9}), hint="inertia")
    api("api.trim.level_V_neg", "ul.trim(cm, ul.level(-100, 0))", hint="V")
    api("api.trim.level_V_str", "ul.trim(cm, ul.level('100', 0))", hint="V")
    CT = "ul.continue_trim(cm, ul.level(100, 0), {par!r}, {rng}, start={st}, options={opt})"
    api("api.cont.mass_zero", CT.format(par="mass", rng=(-1.0, 10.0), st=5.0, opt=None),
        hint="mass")  # fmt: skip
    api("api.cont.g_zero", CT.format(par="g", rng=(-1.0, 40.0), st=32.0, opt=None), hint="g")
    api("api.cont.alt", CT.format(par="altitude", rng=(-1e6, 0.0), st=0.0, opt=None),
        hint="altitude")  # fmt: skip
    for opt, hint in [({"max_steps": 2.5}, "max_steps"), ({"max_steps": 10**12}, "max_steps"),
                      ({"max_steps": -1}, "max_steps"), ({"max_steps": True}, "max_steps"),
                      ({"max_steps": "10"}, "max_steps"), ({"ds": -1}, "ds"),
                      ({"ds": float("nan")}, "ds"), ({"tol": 0}, "tol"),
                      ({"max_newton_iter": 1.5}, "max_newton_iter"), ({"bogus": 1}, "bogus"),
                      ({"ds": "0.1"}, "ds"), ({"detect_hopf": "no"}, "detect_hopf"),
                      ({"stop_at": "hopf"}, "stop_at"), ({"scale": [1, 2]}, "scale"),
                      ({"dmu": -5}, "dmu"), ({"events": 5}, "events")]:  # fmt: skip
        code = CT.format(par="V", rng=(60.0, 100.0), st=100.0, opt=opt)
        api(f"api.cont.options.{opt}", code.replace("nan", "float('nan')"), hint=hint)
    F = "lambda y, mu: [y[0]**2 + mu, y[1] - mu]"
    CO = "ul.continuation(" + F + ", [1.0, -1.0], -1.0, (-2.0, 0.5), options={opt}{extra})"
    api("api.continuation.ok", CO.format(opt=None, extra=""), "ok")
    for opt, hint in [({"max_steps": 2.5}, "max_steps"), ({"max_steps": 10**9}, "max_steps"),
                      ({"max_newton_iter": 0}, "max_newton_iter")]:  # fmt: skip
        api(f"api.continuation.options.{opt}", CO.format(opt=opt, extra=""), hint=hint)
    api("api.continuation.stab_wrong_size",
        CO.format(opt=None, extra=", stability=lambda y, mu: np.zeros((2, 8))"),
        hint="stability")  # fmt: skip
    api("api.continuation.stab_too_big",
        CO.format(opt=None, extra=", stability=lambda y, mu: np.eye(3) * y[0]"),
        hint="stability")  # fmt: skip
    api(
        "api.continuation.fun_raises",
        "ul.continuation(lambda y, mu: [1/0], [1.0], 0.0, (-1.0, 1.0))",
        hint="ZeroDivision",
    )
    api(
        "api.continuation.range_nan",
        "ul.continuation(" + F + ", [1.0, -1.0], -1.0, (float('nan'), 0.5))",
        hint="mu_range",
    )
    E = "ul.envelope(cm, grid={g}, method='grid')"
    api("api.envelope.grid_huge", E.format(g=(10**4, 10**4)), hint="grid")
    api("api.envelope.grid_float", E.format(g=(2.5, 3)), hint="grid")
    api("api.envelope.grid_neg", E.format(g=(-3, 3)), hint="grid")
    M = "ul.mof({{'a': np.linspace(0, 1, 50), 'z': np.linspace(0, 1, 50)}}, 'z', ['a'], {mo}{kw})"
    api("api.mof.order_huge", M.format(mo=10**6, kw=""), hint="max_order")
    api("api.mof.order_neg", M.format(mo=-1, kw=""), hint="max_order")
    api("api.mof.order_float", M.format(mo=2.5, kw=""), hint="max_order")
    api("api.mof.noise_neg", M.format(mo=2, kw=", noise_variance=-1"), hint="noise_variance")
    api("api.mof.many_candidates",
        "ul.mof({f'x{i}': np.ones(3) for i in range(14)} | {'z': np.ones(3)}, 'z', "
        "[f'x{i}' for i in range(14)], 12)", hint="candidate")  # fmt: skip
    U = "__import__('upsetlab.model.units', fromlist=['x']).parse_quantity({t!r}, field='q'{k})"
    for t, k in [
        ("5deg", ", expected='velocity'"),
        ("3rad", ", expected='length'"),
        ("100", ", expected='bogus'"),
        ("1e999", ""),
        ("nan", ""),
        ("5 deg deg", ""),
    ]:
        api(f"api.units.{t}{k}", U.format(t=t, k=k), hint="expected" if "bogus" in k else "q")
    _more_cases(d, cli, api)
    return C


# ----------------------------------------------------------------------------------------------
# running and classifying
# ----------------------------------------------------------------------------------------------
def _error_lines(err: str) -> list[str]:
    return [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("warning:")]


def _message_class(msg_lines: list[str], hint: str) -> str:
    # one line, and short enough to read (a list of every valid choice may run to ~450)
    if len(msg_lines) != 1 or len(msg_lines[0]) > 500:
        return "misleading"
    line = msg_lines[0].lower()
    if hint and hint.lower() not in line:
        return "misleading"
    if not any(w in line for w in EXPECT_WORDS):
        return "misleading"
    return "clear"


def _run_case(case: dict, ns: dict) -> dict:
    from upsetlab.errors import UpsetlabError, UpsetlabWarning

    out, err = io.StringIO(), io.StringIO()
    rc, exc_text = 0, ""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        if case["kind"] == "cli":
            from upsetlab.cli import main

            try:
                with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                    main(case["argv"])
            except SystemExit as e:
                rc = e.code if isinstance(e.code, int) else 1
            except BaseException as e:  # noqa: BLE001
                rc, exc_text = 1, f"{type(e).__name__}: {e}"
        else:
            try:
                with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                    eval(case["code"], ns)  # noqa: S307 - the campaign's own case text
            except UpsetlabError as e:
                rc, exc_text = 2, str(e)
            except MemoryError:
                rc, exc_text = 99, "MemoryError"
            except RecursionError:
                rc, exc_text = 1, "RecursionError"
            except BaseException as e:  # noqa: BLE001
                rc, exc_text = 1, f"{type(e).__name__}: {e}"
    uw = [str(w.message) for w in caught if issubclass(w.category, UpsetlabWarning)]
    text_err = err.getvalue()
    if case["kind"] == "cli":
        uw += [ln for ln in text_err.splitlines() if ln.startswith("warning:")]
    # classify
    if rc == 99 or "MemoryError" in exc_text or "MemoryError" in text_err:
        cls = "hang"
    elif case["kind"] == "cli":
        lines = _error_lines(text_err)
        if rc == 0:
            cls = "ok" if case["expect"] == "ok" else ("flagged" if uw else "silent")
        elif (
            "internal error" in text_err
            or "Traceback" in text_err
            or exc_text
            or (lines and not lines[0].startswith("error:") and rc != 1)
        ):
            cls = "traceback"
        elif rc == 2 and lines and lines[0].startswith("error:"):
            cls = _message_class(lines, case["hint"])
            if case["expect"] == "ok":
                cls = "misleading"
        elif rc == 1 and not lines and uw:
            cls = "flagged"  # a run that failed (non-finite) with its warning lines, exit 1
        elif rc == 1 and "NOT converged" in out.getvalue():
            cls = "flagged"  # an honest failed trim: printed with its reason, exit code 1
        else:
            cls = "misleading"  # exit 1 without a word, or an error that is not one line
    else:
        if rc == 0:
            cls = "ok" if case["expect"] == "ok" else ("flagged" if uw else "silent")
        elif rc == 2:
            cls = _message_class(exc_text.splitlines(), case["hint"])
            if case["expect"] == "ok":
                cls = "misleading"
        else:
            cls = "traceback"
    detail = exc_text or "\n".join(_error_lines(text_err))[:300]
    if cls in ("silent", "flagged") and uw:
        detail = uw[0][:200]
    return {"id": case["id"], "class": cls, "rc": rc, "detail": detail[:300]}


def _fork_run(case: dict, ns: dict, limit: int) -> dict:
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # child
        os.close(r)
        try:
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
            signal.alarm(TIMEOUT_S)
            res = _run_case(case, ns)
        except BaseException as e:  # noqa: BLE001
            res = {"id": case["id"], "class": "traceback", "rc": 1,
                   "detail": f"runner: {type(e).__name__}: {e}"}  # fmt: skip
        with os.fdopen(w, "w") as f:
            f.write(json.dumps(res))
        os._exit(0)
    os.close(w)
    with os.fdopen(r) as f:
        data = f.read()
    _, status = os.waitpid(pid, 0)
    if data:
        return json.loads(data)
    sig = os.WTERMSIG(status) if os.WIFSIGNALED(status) else None
    why = "timeout" if sig == signal.SIGALRM else f"killed (signal {sig}, status {status})"
    return {"id": case["id"], "class": "hang", "rc": -1, "detail": why}


def _vsize() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[0]) * resource.getpagesize()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--only",
        default="",
        help="run only cases whose id starts with this (comma-separated prefixes)",
    )
    ap.add_argument("-v", "--verbose", action="store_true", help="print every case")
    ap.add_argument("--json", default="", help="write the outcomes to this JSON file")
    a = ap.parse_args(argv)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    import numpy as np

    import upsetlab as ul
    from upsetlab.catalog import load_model

    cm = load_model("gtm")  # compiled once, inherited by every child
    import upsetlab.cli  # noqa: F401 - imported once here

    R4 = {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0, "beta": 0.0}  # a square regulated set
    ns = {"ul": ul, "np": np, "cm": cm, "R4": R4}
    with tempfile.TemporaryDirectory(prefix="upsetlab-bad-") as tmp:
        prefixes = tuple(a.only.split(","))
        all_cases = [c for c in cases(Path(tmp)) if c["id"].startswith(prefixes)]
        limit = _vsize() + MEMORY_EXTRA
        results = []
        for c in all_cases:
            res = _fork_run(c, ns, limit)
            results.append(res)
            if a.verbose or res["class"] not in ("clear", "flagged", "ok"):
                print(f"{res['class']:10s} {res['id']}: {res['detail']}", flush=True)
    count = Counter(r["class"] for r in results)
    print(f"\n{len(results)} cases: " + ", ".join(f"{k} {count[k]}" for k in (
        "clear", "flagged", "ok", "silent", "traceback", "misleading", "hang")))  # fmt: skip
    if a.json:
        Path(a.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Exception:  # pragma: no cover
        traceback.print_exc()
        sys.exit(1)
