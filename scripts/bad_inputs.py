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

Run: ``PYTHONPATH=src python scripts/bad_inputs.py [--only PREFIX] [-v]``. Prints the count by
class and the cases that are not ``clear``/``flagged``/``ok``.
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


def cases(d: Path) -> list[dict]:
    """Every case: id, kind (cli/api), argv or code, expect (refuse/flag/ok), field hint."""
    C: list[dict] = []

    def cli(cid, argv, expect="refuse", hint=""):
        C.append({"id": cid, "kind": "cli", "argv": argv, "expect": expect, "hint": hint})

    def api(cid, code, expect="refuse", hint=""):
        C.append({"id": cid, "kind": "api", "code": code, "expect": expect, "hint": hint})

    for cid, path, hint in _spec_files(d):
        cli(cid + ".cli", ["models", "show", path, "--json"], hint=hint)
        api(cid + ".api", f"ul.AircraftSpec.load({path!r})", hint=hint)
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
    ap.add_argument("--only", default="", help="run only cases whose id starts with this")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every case")
    ap.add_argument("--json", default="", help="write the outcomes to this JSON file")
    a = ap.parse_args(argv)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    import numpy as np

    import upsetlab as ul
    from upsetlab.catalog import load_model

    cm = load_model("gtm")  # compiled once, inherited by every child
    import upsetlab.cli  # noqa: F401 - imported once here

    ns = {"ul": ul, "np": np, "cm": cm}
    with tempfile.TemporaryDirectory(prefix="upsetlab-bad-") as tmp:
        all_cases = [c for c in cases(Path(tmp)) if c["id"].startswith(a.only)]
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
