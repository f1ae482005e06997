"""Mutation testing of the physics modules with mutmut (``make mutants``; not part of ``make test``).

For each module, a fresh copy of the repository's ``swathlib/``, ``tests/``, ``data/`` and ``pyproject.toml`` is
made under ``$MUTANTS_DIR/<module>`` (default ``/tmp/swathlib-mutants``), with a ``setup.cfg`` that tells mutmut
to mutate that module only and to run the module's fast test subset (:data:`SUBSETS`: the tests that cover it,
seconds each; the whole suite is far too slow for mutants). mutmut then maps each test to the functions it calls
and runs, for each mutant, only the tests that reach the mutated function. One worker, ``nice -n 15``: the
machine is shared. The repository itself is never modified.

    python tests/mutation/mutants.py [module ...]        # default: every module of SUBSETS, in priority order
    python tests/mutation/mutants.py --rerun-survivors forces   # after adding tests: re-test the survivors only
    python tests/mutation/mutants.py --report-only forces       # print the summary of an existing run again

Caveat: when --rerun-survivors changes a module's test subset (setup.cfg), mutmut forgets the earlier results, so
the summary then counts only the re-run mutants; add the earlier summary's killed and timeout counts (the earlier
summary.json is kept as summary-before-rerun.json).

Prints, per module, killed / survived / other, the score and the survivors, and writes
``$MUTANTS_DIR/<module>/summary.json``. Equivalent mutants (a change that cannot alter any result) are listed
with the reason in :data:`EQUIVALENT` and counted apart.
"""
from __future__ import annotations

import json
import re
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
WORK = Path(os.environ.get("MUTANTS_DIR", "/tmp/swathlib-mutants"))
MUTMUT = Path(sys.executable).with_name("mutmut")

#: module -> the tests that cover it (fast: a few seconds each). Priority order.
SUBSETS = {
    "forces": ["test_forces_elements.py", "test_forces_model.py", "test_reference_forces.py",
               "test_timedomain_forces.py"],
    "controller": ["test_controller_lag.py", "test_controller_periodic.py", "test_report_numbers.py",
                   "test_reference_controller.py"],
    "eqlin": ["test_eqlin_describing_function.py", "test_reference_eqlin_constants.py", "test_discrepancy_scale.py"],
    "seaway": ["test_seaway_spectrum.py", "test_reference_seaway.py", "test_consistency_with_appendix_a.py", "test_reference_forces.py"],
    "spectral": ["test_spectral_grid.py", "test_reference_spectral_grid.py", "test_reference_nfd_residual.py", "test_nfd_linear_limit.py"],
    "nfd": ["test_nfd_methods.py", "test_nfd_linear_limit.py", "test_nfd_consistency_with_solve_ivp.py",
            "test_reference_nfd_residual.py"],
    "linear": ["test_linear_transfer.py", "test_nfd_linear_limit.py", "test_reference_time_domain.py"],
    "timedomain": ["test_timedomain_kernel.py", "test_timedomain_synthetic.py", "test_timedomain_forces.py",
                   "test_reference_time_domain.py", "test_reference_radiation_memory.py"],
}

#: mutant name -> why it is equivalent (cannot change any result). Filled from the survivors' review.
EQUIVALENT: dict[str, str] = {
    # controller (reviewed for this version of the code)
    "swathlib.controller.x__periodic_rate_limit__mutmut_20": "skips the no-limit shortcut: the marching path "
        "then returns the same periodic solution (the shortcut is a speed-up)",
    "swathlib.controller.x__periodic_rate_limit__mutmut_21": "jump exactly equal to the step: clipping by the step "
        "or following the lag gives the same value",
    "swathlib.controller.x__periodic_rate_limit__mutmut_26": "another start value for the periodic march: the "
        "periodic solution is reached whatever the start once the limiter catches up (only the passes differ)",
    "swathlib.controller.x__periodic_rate_limit__mutmut_27": "as _26: another start value of the periodic march",
    "swathlib.controller.x__periodic_rate_limit__mutmut_40": "mismatch exactly equal to tol (1e-12 rad): a "
        "measure-zero boundary",
    "swathlib.controller.x__rate_limit_row__mutmut_3": "yk - d == step: d + step equals yk, the same value",
    "swathlib.controller.x__rate_limit_row__mutmut_7": "d - yk == step: d - step equals yk, the same value",
    "swathlib.controller.x__interpolate__mutmut_14": "the fine spectrum's length past the coarse bins holds only "
        "zeros: irfft pads or truncates zeros, the same signal",
    "swathlib.controller.x__interpolate__mutmut_17": "as _14 (n q // 3 + 1 >= n // 2 + 1 for every q >= 2)",
    "swathlib.controller.x__interpolate__mutmut_18": "as _14: one more zero bin, truncated by irfft",
    "swathlib.controller.xǁFinControllerǁ_lag__mutmut_21": "lfilter's default axis is -1",
}

_STRING = re.compile(r"""(?:[rbf]?"(?:[^"\\]|\\.)*"|[rbf]?'(?:[^'\\]|\\.)*')""")
_MESSAGE_LINE = re.compile(r"""raise |Error\(|^\s*f?["']|_positive\(|_finite\(""")


def _diff(dest: Path, name: str) -> tuple[list[str], list[str]]:
    out = subprocess.run([str(MUTMUT), "show", name], cwd=dest, capture_output=True, text=True).stdout
    minus = [ln[1:] for ln in out.splitlines() if ln.startswith("-") and not ln.startswith("---")]
    plus = [ln[1:] for ln in out.splitlines() if ln.startswith("+") and not ln.startswith("+++")]
    return minus, plus


def equivalent_reason(minus: list[str], plus: list[str]) -> str | None:
    """Why a mutant is equivalent (cannot change any result), for the few patterns reviewed as such; else None."""
    if len(minus) != 1 or len(plus) != 1:
        return None
    m, p = minus[0], plus[0]
    if re.match(r"\s*(logger|log)\.(debug|info|warning)\(", m):
        return "a log message's text or arguments: no result depends on it"
    for dt in ("float", "str", "complex"):
        for alt in (f"dtype={dt}", f", {dt})"):
            if alt in m and (p == m.replace(f"dtype={dt}", "dtype=None") or p == m.replace(f", dtype={dt})", ", )")
                             or p == m.replace(f", {dt})", ", None)") or p == m.replace(f", {dt})", ", )")):
                return (f"the {dt} cast of an input that numpy infers as {dt} for every valid input, or that enters "
                        f"{dt} arithmetic at once: only an intermediate dtype differs")
    if "_lift_per_speed(elements, speed, rho)" in m and "_lift_per_speed(elements, None, rho)" in p:
        return "the zero-speed fin exclusion is multiplied by U0 (or U0^2) = 0 there: it cannot change the product"
    if "speed == 0" in m and "c = np.where(elements.is_fin" in m:
        return "only used multiplied by U0 or U0^2: at U0 = 0 the product is zero whatever the fin's coefficient"
    if "einsum(" in m and m.lower() == p.lower():
        return "einsum subscripts upper-cased consistently: the same contraction"
    if m.replace("reshape(-1", "reshape(-2") == p:
        return "numpy takes any negative size in reshape as the one unknown dimension"
    if re.sub(r"(max_iter|max_periods)(: int)? = ?500", r"\1\2=501", m) == p.replace(" = 501", "=501") \
            or re.sub(r"max_periods: int = 1000", "max_periods: int = 1001", m) == p \
            or re.sub(r"max_iter=500", "max_iter=501", m) == p:
        return "an iteration cap one higher: only a run that needs exactly the cap could differ"
    if re.search(r"[xv]\[\.\.\., 1:2, :\]", m) and m.replace("1:2", "1:3", 1) == p or \
            re.search(r"[xv]\[\.\.\., 1:2, :\]", m) and re.sub(r"(v\[\.\.\., )1:2", r"\g<1>1:3", m) == p:
        return "slicing rows 1:3 of the (heave, pitch) rows is row 1 alone, as 1:2"
    return None


def is_message_text(minus: list[str], plus: list[str]) -> bool:
    """A mutant that changes only the text of an error message (a string or None in a raise, a message
    continuation line or the name/unit argument of a validation helper): the error is still raised."""
    if not minus or len(minus) != len(plus):
        return False
    norm = lambda ln: _STRING.sub('""', ln).replace("None", '""')
    return all(_MESSAGE_LINE.search(m) and norm(m) == norm(p) for m, p in zip(minus, plus))


def _config(dest: Path, module: str):
    tests = [f"tests/{t}" for t in SUBSETS[module] if (ROOT / "tests" / t).exists()]
    (dest / "setup.cfg").write_text(
        "[mutmut]\n"
        "source_paths = swathlib\n"
        f"only_mutate = swathlib/{module}.py\n"
        "also_copy = data\n"
        "pytest_add_cli_args = -p no:cacheprovider -p no:xdist\n"
        "pytest_add_cli_args_test_selection =\n" + "".join(f"    {t}\n" for t in tests))


def _copy(dest: Path, module: str):
    if dest.exists():
        shutil.rmtree(dest)
    dest.mkdir(parents=True)
    for name in ("swathlib", "tests", "data"):
        shutil.copytree(ROOT / name, dest / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    shutil.copy2(ROOT / "pyproject.toml", dest / "pyproject.toml")
    _config(dest, module)


def _status(dest: Path) -> dict[str, str]:
    out = subprocess.run([str(MUTMUT), "results", "--all", "true"], cwd=dest, capture_output=True, text=True).stdout
    status = {}
    for line in out.splitlines():
        if ":" in line:
            name, _, st = line.strip().rpartition(":")
            status[name.strip()] = st.strip()
    return status


def rerun_survivors(dest: Path, module: str, env: dict):
    """Copy the repository's current tests into an existing run and re-test only its survivors (new tests
    for old survivors, without re-running the mutants already killed)."""
    for target in (dest / "tests", dest / "mutants" / "tests"):
        shutil.copytree(ROOT / "tests", target, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    if (dest / "summary.json").exists():
        shutil.copy2(dest / "summary.json", dest / "summary-before-rerun.json")
    _config(dest, module)                     # the module's current test subset
    shutil.copy2(dest / "setup.cfg", dest / "mutants" / "setup.cfg")
    names = [n for n, s in _status(dest).items() if s == "survived"]
    if names:
        subprocess.run(["nice", "-n", "15", str(MUTMUT), "run", "--max-children", "1", *names], cwd=dest, env=env,
                       stdout=open(dest / "mutmut-rerun.log", "w"), stderr=subprocess.STDOUT)


def run(module: str, *, fresh: bool = True, rerun: bool = False) -> dict:
    dest = WORK / module
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1", MPLBACKEND="Agg")
    if rerun:
        rerun_survivors(dest, module, env)
        fresh = False
    if fresh:
        _copy(dest, module)
    if fresh:
        subprocess.run(["nice", "-n", "15", str(MUTMUT), "run", "--max-children", "1"], cwd=dest, env=env,
                       stdout=open(dest / "mutmut.log", "w"), stderr=subprocess.STDOUT)
    status = _status(dest)
    killed = sorted(n for n, s in status.items() if s == "killed")
    survived_all = sorted(n for n, s in status.items() if s == "survived" and n not in EQUIVALENT)
    diffs = {n: _diff(dest, n) for n in survived_all}
    message = [n for n in survived_all if is_message_text(*diffs[n])]
    by_rule = {n: r for n in survived_all if n not in message and (r := equivalent_reason(*diffs[n]))}
    survived = [n for n in survived_all if n not in message and n not in by_rule]
    equivalent = sorted(n for n, s in status.items() if n in EQUIVALENT)
    EQUIVALENT.update(by_rule)
    equivalent += sorted(by_rule)
    other = {n: s for n, s in status.items() if s not in ("killed", "survived")}
    # timeouts count as killed (the mutant hangs the tests), as mutmut itself reports them
    caught = len(killed) + sum(1 for s in other.values() if s == "timeout")
    judged = caught + len(survived) + len(message)
    summary = {"module": module, "tests": SUBSETS[module], "killed": len(killed), "timeout": caught - len(killed),
               "survived": survived, "survived_message_text": message,
               "equivalent": {n: EQUIVALENT[n] for n in equivalent}, "other": other,
               "score_pct": round(100.0 * caught / judged, 1) if judged else None,
               "score_pct_without_message_text": round(100.0 * caught / (judged - len(message)), 1) if judged else None,
               "diffs": {n: diffs[n] for n in survived}}
    (dest / "summary.json").write_text(json.dumps(summary, indent=1, ensure_ascii=False))
    print(f"{module}: {len(killed)} killed, {caught - len(killed)} timeout, {len(survived)} survived, "
          f"{len(message)} survived in message text only, {len(equivalent)} listed equivalent; score "
          f"{summary['score_pct']} % of non-equivalent ({summary['score_pct_without_message_text']} % without the "
          f"message-text mutants)")
    for n in survived:
        print(f"  survived: {n}: {' | '.join(diffs[n][0])} -> {' | '.join(diffs[n][1])}")
    return summary


def main(argv=None) -> int:
    args = list(argv if argv is not None else sys.argv[1:])
    fresh = "--report-only" not in args       # --report-only: summarise an existing run again
    rerun = "--rerun-survivors" in args       # --rerun-survivors: the current tests on an existing run's survivors
    modules = [a for a in args if not a.startswith("--")] or list(SUBSETS)
    unknown = [m for m in modules if m not in SUBSETS]
    if unknown:
        print(f"unknown module(s) {unknown}; choose from {list(SUBSETS)}", file=sys.stderr)
        return 2
    for m in modules:
        run(m, fresh=fresh, rerun=rerun)
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
