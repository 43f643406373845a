"""Recompute every verdict of a benchmark report from its ``results/`` folder, independently.

Usage: ``python benchmarks/verify_report.py DIR`` (``DIR/results/`` and ``DIR/report.json``).

Written from the protocol as ``docs/benchmark.md`` states it, without importing the project
(numpy, json and csv only; scipy for Welch's t when it is installed), so that a mistake in the
project's statistics code does not repeat here. From the raw files it recomputes, for every preset
against the baseline (and that these are the presets differing from it in shaping alone) and for
every shaping variant of an ablation: each run's value (the mean validation success over the
early window; the mean TD loss and episode reward of ``curves.csv``; each run's mean path length
and turning points over the worlds every run of both presets solved), the difference, the
permutation p-value over seed labels (Welch's t, ties counting half; every split when there are
at most 200,000, else random splits drawn here), Holm's adjustment over each family, TOST against
the stated margins from a bootstrap-t of its own, and the verdict. For the table of the presets
against the planners (each a deterministic run, one row of episodes) it recomputes each seed's
mean difference to the planner over a suite's worlds, the world term, Student's t with
Welch-Satterthwaite degrees of freedom (its distribution integrated here numerically), Holm over
the table's family, TOST within +-0.05 success and +-0.05 SPL, and the verdict. For an
ingredient ablation it recomputes each variant minus its preset in success on the judged suite
(each run's mean over the worlds, the permutation p-value, Holm over the variants, TOST within
the report's margin with the world term). It prints one line per claim and exits 1 on any
disagreement with ``report.json``: a verdict, a point estimate, an exact p-value, or a Monte
Carlo p-value further than four standard errors.
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import math
import sys
from pathlib import Path

import numpy as np

PRIMARY = "early_success_auc"
MARGINS = {
    PRIMARY: 0.025,
    "avg_loss": 0.10,
    "avg_reward": 0.05,
    "path_length": 0.5,
    "turning_points": 0.5,
}
PLANNER_MARGINS = {"success": 0.05, "spl": 0.05}
RELATIVE = {"avg_loss", "avg_reward"}
DIRECTION = {PRIMARY: 1, "avg_loss": -1, "avg_reward": 1, "path_length": -1, "turning_points": -1}
ALPHA, EXACT_LIMIT, SPLITS, RESAMPLES, EARLY_UNTIL = 0.05, 200_000, 200_000, 20_000, 30_000


def read_csv(path: Path) -> list[dict[str, str]]:
    with path.open(newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def early(run: Path, config: dict) -> float:
    """Mean validation success over [0, until]: trapezoid, held at the first and last values."""
    path, until = run / "validation-early.csv", int(config.get("val_early_until") or EARLY_UNTIL)
    if not path.is_file():
        path, until = run / "validation.csv", EARLY_UNTIL
    if not path.is_file():
        return math.nan
    rows = read_csv(path)
    xs = [float(r["step"]) for r in rows]
    ys = [float(r["success_rate"]) for r in rows]
    grid = sorted({0.0, float(until), *[x for x in xs if 0 < x < until]})
    values = [float(np.interp(g, xs, ys)) for g in grid]  # np.interp holds both ends
    area = sum(
        (values[i] + values[i + 1]) / 2 * (grid[i + 1] - grid[i]) for i in range(len(grid) - 1)
    )
    return area / until


def curve_mean(run: Path, column: str) -> float:
    path = run / "curves.csv"
    if not path.is_file():
        return math.nan
    vals = [float(r[column]) for r in read_csv(path) if r.get(column) not in (None, "")]
    vals = [v for v in vals if math.isfinite(v)]
    return sum(vals) / len(vals) if vals else math.nan


def load(results: Path) -> tuple[dict, dict[str, list[Path]]]:
    meta = json.loads((results / "meta.json").read_text())
    ok = {r["name"] for r in meta["jobs"] if r["ok"]}
    runs: dict[str, list[tuple[int, Path]]] = {p: [] for p in meta["presets"]}
    for job in sorted(results.iterdir()):
        spec = job / "job.json"
        if job.name in ok and spec.is_file() and (job / "done.json").is_file():
            j = json.loads(spec.read_text())
            if j.get("preset") in runs and j.get("seed") is not None:
                runs[j["preset"]].append((int(j["seed"]), job))
    return meta, {p: [d for _, d in sorted(v)] for p, v in runs.items()}


def episodes(job: Path, suite: str) -> dict[str, dict] | None:
    path = job / "eval" / f"{suite}.json"
    if not path.is_file():
        return None
    return {e["world_id"]: e for e in json.loads(path.read_text())["episode_results"]}


def solved_matrix(a: list[Path], b: list[Path], suites: list[str], metric: str):
    """Runs x worlds of a metric on the worlds every run of A and B solved (all suites)."""
    cols = []
    for suite in suites:
        eps = [episodes(j, suite) for j in a + b]
        if any(e is None for e in eps):
            continue
        for world in eps[0]:
            row = [e[world] for e in eps]
            if all(x["outcome"] == "success" and x.get(metric) is not None for x in row):
                cols.append([float(x[metric]) for x in row])
    return np.array(cols).T if cols else None


def welch_t(x1, x2) -> float:
    d = np.mean(x1) - np.mean(x2)
    se = math.sqrt(np.var(x1, ddof=1) / len(x1) + np.var(x2, ddof=1) / len(x2))
    return 0.0 if se == 0 and d == 0 else (math.copysign(math.inf, d) if se == 0 else d / se)


def permutation(a, b, rng) -> tuple[float, float, bool]:
    """Two-sided mid-p permutation p-value of Welch's t: (p, Monte Carlo SE, exact)."""
    pooled, na, n = np.array(a + b, dtype=float), len(a), len(a) + len(b)
    observed = abs(welch_t(a, b))
    exact = math.comb(n, na) <= EXACT_LIMIT
    if exact:
        masks = np.zeros((math.comb(n, na), n))
        for i, first in enumerate(itertools.combinations(range(n), na)):
            masks[i, list(first)] = 1.0
    else:
        masks = np.zeros((SPLITS, n))
        for i in range(SPLITS):
            masks[i, rng.permutation(n)[:na]] = 1.0
    s1, q1 = masks @ pooled, masks @ pooled**2
    s2, q2 = pooled.sum() - s1, (pooled**2).sum() - q1
    m1, m2 = s1 / na, s2 / (n - na)
    v1 = np.maximum(q1 - na * m1**2, 0) / (na - 1)
    v2 = np.maximum(q2 - (n - na) * m2**2, 0) / (n - na - 1)
    se = np.sqrt(v1 / na + v2 / (n - na))
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.abs(np.where(se > 0, (m1 - m2) / se, np.where(m1 == m2, 0.0, np.inf)))
    tied = np.isclose(t, observed, rtol=1e-9, atol=1e-12)
    more, ties = int(np.sum((t > observed) & ~tied)), int(np.sum(tied))
    if exact:
        return (more + 0.5 * ties) / len(t), 0.0, True
    p = (more + 0.5 * (ties + 1)) / (len(t) + 1)
    return p, math.sqrt(p * (1 - p) / len(t)), False


def estimate(ma, va, mb, vb, na, nb, relative, extra=0.0):
    if not relative:
        return ma - mb, np.sqrt(va / na + vb / nb + extra)
    return (ma - mb) / abs(mb), np.sqrt(va / na + extra + (ma / mb) ** 2 * vb / nb) / abs(mb)


def tost(a, b, relative, margin, rng, extra=0.0) -> float:
    """Symmetric bootstrap-t TOST p-value."""
    xa, xb = np.array(a), np.array(b)
    d, se = estimate(
        xa.mean(), xa.var(ddof=1), xb.mean(), xb.var(ddof=1), len(a), len(b), relative, extra
    )
    if not se > 0:
        return math.nan  # no spread to judge equivalence by: inconclusive
    ia = rng.integers(0, len(a), (RESAMPLES, len(a)))
    ib = rng.integers(0, len(b), (RESAMPLES, len(b)))
    ra, rb = xa[ia], xb[ib]
    with np.errstate(divide="ignore", invalid="ignore"):
        ds, ses = estimate(
            ra.mean(1),
            ra.var(1, ddof=1),
            rb.mean(1),
            rb.var(1, ddof=1),
            len(a),
            len(b),
            relative,
            extra,
        )
        pivot = np.abs(np.where(ses > 0, (ds - d) / ses, 0.0))
    pivot = pivot[np.isfinite(pivot)]
    c = (margin - abs(d)) / se
    tail = (1 + np.sum(pivot >= abs(c))) / (1 + len(pivot)) / 2
    return tail if c >= 0 else 1 - tail


def world_term(ma: np.ndarray, mb: np.ndarray) -> float:
    """sigma^2(method x world) / W by moments (0 for fewer than 2 worlds; one row: no noise)."""
    w = ma.shape[1]
    if w < 2:
        return 0.0

    def ms(m):
        if m.shape[0] < 2:
            return 0.0
        r = m - m.mean(1, keepdims=True) - m.mean(0, keepdims=True) + m.mean()
        return (r**2).sum() / ((m.shape[0] - 1) * (w - 1))

    d = ma.mean(0) - mb.mean(0)
    return max(0.0, d.var(ddof=1) - ms(ma) / ma.shape[0] - ms(mb) / mb.shape[0]) / w


def holm(ps: dict) -> dict:
    out, running = {}, 0.0
    items = sorted((p, k) for k, p in ps.items())
    for i, (p, k) in enumerate(items):
        running = max(running, min(1.0, (len(items) - i) * p))
        out[k] = running
    return out


def verdict(name, d, p_adj, tost_p, better="better", worse="worse") -> str:
    if p_adj < ALPHA:
        return better if math.copysign(1, d) == DIRECTION[name] else worse
    return "equivalent" if tost_p < ALPHA else "inconclusive"


def pick_baseline(configs: dict[str, dict]) -> str:
    for label, cfg in configs.items():
        if not float(cfg.get("apf_rate_start", 0.0)):
            return label
    return next(iter(configs))


def values(name, a: list[Path], b: list[Path], suites):
    """Per-run values of A and B for a claim, and the extra variance (path metrics)."""
    config = lambda j: json.loads((j / "job.json").read_text()).get("config") or {}  # noqa: E731
    if name == PRIMARY:
        va, vb = ([early(j / "run", config(j)) for j in g] for g in (a, b))
    elif name in RELATIVE:
        col = "loss" if name == "avg_loss" else "reward"
        va, vb = ([curve_mean(j / "run", col) for j in g] for g in (a, b))
    else:
        return path_values(name, a, b, suites)
    return [v for v in va if math.isfinite(v)], [v for v in vb if math.isfinite(v)], 0.0


def path_values(name, a, b, suites):
    m = solved_matrix(a, b, suites, name)
    if m is None:
        return [], [], 0.0
    ma, mb = m[: len(a)], m[len(a) :]
    return list(ma.mean(1)), list(mb.mean(1)), world_term(ma, mb)


def check(args: argparse.Namespace) -> int:
    out = Path(args.report)
    report = json.loads((out / "report.json").read_text())
    meta, runs = load(out / "results")
    stats = report["statistics"]
    suites = [Path(s.rstrip("/")).name for s in meta["suites"]]
    configs = {
        p: json.loads((js[0] / "job.json").read_text())["config"] for p, js in runs.items() if js
    }
    problems: list[str] = []
    rng = np.random.default_rng(args.seed)
    family = stats.get("family", {})
    if family and family.get("smallest_effects") != MARGINS:
        problems.append(f"margins {family.get('smallest_effects')} are not the stated {MARGINS}")
    baseline = pick_baseline(configs) if configs else None
    if stats["verdicts"] and report.get("baseline") != baseline:
        problems.append(f"baseline {report.get('baseline')} is not {baseline}")
    mine: dict[str, dict[str, tuple]] = {}
    for label in stats["verdicts"]:
        mine[label] = {}
        for name in MARGINS:
            xa, xb, extra = values(name, runs[label], runs[baseline], suites)
            if min(len(xa), len(xb)) < 2 or (name in RELATIVE and np.mean(xb) == 0):
                mine[label][name] = None
                continue
            p, se, exact = permutation(xa, xb, rng)
            d = float(estimate(np.mean(xa), 0, np.mean(xb), 0, 1, 1, name in RELATIVE)[0])
            t = tost(xa, xb, name in RELATIVE, MARGINS[name], rng, extra)
            mine[label][name] = (d, p, se, exact, t, welch_p(xa, xb))
    adjusted, inexact = {}, set()
    for fam in ("primary", "secondary"):
        members = {
            (lb, n): v
            for lb, by in mine.items()
            for n, v in by.items()
            if v is not None and (n == PRIMARY) == (fam == "primary")
        }
        adjusted |= holm({k: v[1] for k, v in members.items()})
        if not all(v[3] for v in members.values()):
            inexact |= set(members)  # Holm's values then carry the Monte Carlo error
    for label, by in mine.items():
        theirs = {c["name"]: c for c in stats["verdicts"][label]["claims"]}
        for name, v in by.items():
            words = ("faster", "slower") if name == PRIMARY else ("better", "worse")
            ours = (
                "not tested"
                if v is None
                else verdict(name, v[0], adjusted[(label, name)], v[4], *words)
            )
            p_adj = None if (label, name) in inexact else adjusted.get((label, name))
            problems += compare(f"{label} vs {baseline}: {name}", ours, v, theirs.get(name), p_adj)
    ablation = stats.get("ablation")
    if ablation:
        ref, tests = ablation["reference"], {}
        for label in ablation["variants"]:
            xa, xb, _ = values(PRIMARY, runs[label], runs[ref], suites)
            if min(len(xa), len(xb)) < 2:
                tests[label] = None
                continue
            p, se, exact = permutation(xa, xb, rng)
            t = tost(xa, xb, False, MARGINS[PRIMARY], rng)
            tests[label] = (float(np.mean(xa) - np.mean(xb)), p, se, exact, t, welch_p(xa, xb))
        adj = holm({k: v[1] for k, v in tests.items() if v is not None})
        for label, v in tests.items():
            ours = (
                "not tested"
                if v is None
                else verdict(PRIMARY, v[0], adj[label], v[4], "faster", "slower")
            )
            theirs = ablation["variants"][label]["test"]
            exact_family = all(t[3] for t in tests.values() if t is not None)
            p_adj = adj.get(label) if exact_family else None
            problems += compare(f"{label} vs {ref} (ablation)", ours, v, theirs, p_adj)
    problems += check_family(stats, configs, baseline)
    problems += check_ingredients(stats, runs, rng)
    problems += check_planners(report, runs, out / "results", suites)
    for line in problems:
        print(f"DISAGREES {line}")
    print(f"{'OK' if not problems else 'FAILED'}: {out} ({len(problems)} disagreement(s))")
    return 1 if problems else 0


SHAPING = {"apf_rate_start", "apf_rate_end", "apf_decay_fraction", "apf_mode"}
SET_BY_BENCH = {"seed", "total_steps", "schedule_steps"}


def check_family(stats: dict, configs: dict[str, dict], baseline: str | None) -> list[str]:
    """The presets judged on the paper's claims: those differing from the baseline in shaping."""
    if baseline is None or not stats["verdicts"]:
        return []
    base = configs[baseline]
    keys = set(base) | {k for c in configs.values() for k in c}
    expected = {
        label
        for label, cfg in configs.items()
        if label != baseline
        and {k for k in keys - SET_BY_BENCH if cfg.get(k) != base.get(k)} <= SHAPING
    }
    if set(stats["verdicts"]) != expected:
        return [f"judged presets {sorted(stats['verdicts'])}, expected {sorted(expected)}"]
    return []


def check_ingredients(stats: dict, runs: dict[str, list[Path]], rng) -> list[str]:
    """Each ingredient variant minus its preset in success on the judged suite, worlds paired."""
    problems = []
    for ref, table in (stats.get("ingredients") or {}).items():
        suite, margin, tests = table["suite"], table["margin"], {}
        for label in table["variants"]:
            played = {lb: [episodes(j, suite) for j in runs[lb]] for lb in (label, ref)}
            ca, cb = ([c for c in played[lb] if c] for lb in (label, ref))
            if min(len(ca), len(cb)) < 2:  # the runs that played the suite
                tests[label] = None
                continue
            worlds = list(ca[0])
            m = np.array([[float(c[w]["outcome"] == "success") for w in worlds] for c in ca + cb])
            ma, mb = m[: len(ca)], m[len(ca) :]
            xa, xb = list(ma.mean(1)), list(mb.mean(1))
            p, se, exact = permutation(xa, xb, rng)
            t = tost(xa, xb, False, margin, rng, world_term(ma, mb))
            tests[label] = (float(np.mean(xa) - np.mean(xb)), p, se, exact, t, welch_p(xa, xb))
        adj = holm({k: v[1] for k, v in tests.items() if v is not None})
        exact_family = all(v[3] for v in tests.values() if v is not None)
        for label, v in tests.items():
            if v is None:
                ours = "not tested"
            elif adj[label] < ALPHA:
                ours = "better" if v[0] > 0 else "worse"
            else:
                ours = "equivalent" if v[4] < ALPHA else "inconclusive"
            theirs = table["variants"][label]["test"]
            p_adj = adj.get(label) if exact_family else None
            problems += compare(f"{label} vs {ref} on {suite} (ingredient)", ours, v, theirs, p_adj)
    return problems


def t_sf(x: float, df: float) -> float:
    """P(T > x) for Student's t with ``df`` degrees of freedom (Simpson's rule on the density)."""
    if not math.isfinite(x):
        return 0.0 if x > 0 else 1.0
    c = math.lgamma((df + 1) / 2) - math.lgamma(df / 2) - 0.5 * math.log(df * math.pi)
    grid = np.linspace(0.0, abs(x), 20_001)
    f = np.exp(c - (df + 1) / 2 * np.log1p(grid**2 / df))
    h = grid[1] - grid[0]
    inner = h / 3 * (f[0] + f[-1] + 4 * f[1:-1:2].sum() + 2 * f[2:-1:2].sum())
    return 0.5 - inner if x >= 0 else 0.5 + inner


def t_quantile(q: float, df: float) -> float:
    """The ``q`` quantile (q > 0.5) of Student's t, by bisection on :func:`t_sf`."""
    lo, hi = 0.0, 100.0
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if t_sf(mid, df) > 1 - q else (lo, mid)
    return (lo + hi) / 2


def against_planner(ma: np.ndarray, mb: np.ndarray, margin: float):
    """(difference, low, high, p, TOST p) of seeds x worlds ``ma`` against one row ``mb``."""
    s, w = ma.shape
    d_s = ma.mean(1) - mb.mean()
    d = float(d_s.mean())
    world = world_term(ma, mb) + 1.0 / w**2  # one discordant world's variance (scores in [0, 1])
    u = d_s.var(ddof=1) / s
    se = math.sqrt(u + world)
    if se == 0:
        return d, d, d, float(d == 0), math.nan
    df = (u + world) ** 2 / (u**2 / (s - 1) + world**2 / max(w - 1, 1))
    half = t_quantile(1 - ALPHA / 2, df) * se
    p = min(1.0, 2 * t_sf(abs(d) / se, df))
    return d, d - half, d + half, p, t_sf((margin - abs(d)) / se, df)


def check_planners(report: dict, runs: dict[str, list[Path]], results: Path, suites) -> list:
    """Recompute the presets-against-planners table; its disagreements with report.json."""
    theirs = report.get("planners", {}).get("tests", {})
    planners = [p for p in sorted(results.iterdir()) if (p / "job.json").is_file()]
    planners = [
        p
        for p in planners
        if json.loads((p / "job.json").read_text()).get("seed") is None
        and (p / "done.json").is_file()
    ]
    mine = {}
    for label, jobs in runs.items():
        for planner in planners:
            for suite in suites:
                base = episodes(planner, suite)
                evals = [episodes(j, suite) for j in jobs]
                if len(jobs) < 2 or base is None or any(e is None for e in evals):
                    continue
                worlds = list(base)
                for metric, margin in PLANNER_MARGINS.items():

                    def value(e: dict, metric: str = metric) -> float:
                        return float(
                            e["outcome"] == "success" if metric == "success" else e[metric]
                        )

                    ma = np.array([[value(e[x]) for x in worlds] for e in evals])
                    mb = np.array([[value(base[x]) for x in worlds]])
                    mine[f"{label}-{planner.name}-{suite}-{metric}"] = against_planner(
                        ma, mb, margin
                    )
    adjusted = holm({k: v[3] for k, v in mine.items()})
    problems = []
    if set(mine) != set(theirs):
        problems.append(f"planner tests {sorted(set(mine) ^ set(theirs))} on one side only")
    for key, (d, low, high, p, tost_p) in mine.items():
        if key not in theirs:
            continue
        if adjusted[key] < ALPHA:
            ours = "better" if d > 0 else "worse"
        else:
            ours = "equivalent" if tost_p < ALPHA else "inconclusive"
        t = theirs[key]
        print(f"{key:<55} ours {ours:<13} report {t['verdict']}")
        if ours != t["verdict"]:
            problems.append(f"{key}: verdict {t['verdict']!r}, recomputed {ours!r}")
        for name, v in (("difference", d), ("low", low), ("high", high)):
            if not math.isclose(v, t[name], rel_tol=1e-6, abs_tol=1e-9):
                problems.append(f"{key}: {name} {t[name]}, recomputed {v}")
        for name, v in (("p", p), ("p_holm", adjusted[key]), ("tost_p", tost_p)):
            given = math.nan if t[name] is None else float(t[name])
            if math.isnan(v) != math.isnan(given) or (
                not math.isnan(v) and not math.isclose(v, given, rel_tol=1e-4, abs_tol=1e-9)
            ):
                problems.append(f"{key}: {name} {t[name]}, recomputed {v}")
    return problems


def welch_p(xa, xb) -> float:
    try:
        from scipy import stats
    except ImportError:
        return math.nan
    return float(stats.ttest_ind(xa, xb, equal_var=False).pvalue)


def compare(what: str, ours: str, v, theirs: dict | None, p_adj: float | None) -> list[str]:
    if theirs is None:
        return [f"{what}: the report has no such claim"]
    got = theirs["verdict"]
    print(f"{what:<55} ours {ours:<13} report {got}")
    if ours != got:
        return [f"{what}: verdict {got!r}, recomputed {ours!r}"]
    if v is None:
        return []
    d, p, se, exact, _, wp = v
    out = []
    if not math.isclose(d, theirs["point"], rel_tol=1e-9, abs_tol=1e-12):
        out.append(f"{what}: difference {theirs['point']}, recomputed {d}")
    if (
        exact
        and theirs["exact"]
        and not math.isclose(p, theirs["p_value"], rel_tol=1e-9, abs_tol=1e-12)
    ):
        out.append(f"{what}: exact p {theirs['p_value']}, recomputed {p}")
    if not exact and abs(p - theirs["p_value"]) > 4 * math.hypot(se, theirs["p_mc_se"]) + 1e-12:
        out.append(f"{what}: p {theirs['p_value']} +- {theirs['p_mc_se']}, recomputed {p} +- {se}")
    if (
        exact
        and p_adj is not None
        and not math.isclose(p_adj, theirs["p_adjusted"], rel_tol=1e-9, abs_tol=1e-12)
    ):
        out.append(f"{what}: Holm p {theirs['p_adjusted']}, recomputed {p_adj}")
    if not math.isnan(wp) and not math.isclose(wp, theirs["welch_p"], rel_tol=1e-6, abs_tol=1e-12):
        out.append(f"{what}: Welch p {theirs['welch_p']}, recomputed {wp}")
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n", 1)[0])
    parser.add_argument("report", help="a benchmark folder: report.json and results/")
    parser.add_argument(
        "--seed", type=int, default=12345, help="seed of this script's own resampling"
    )
    sys.exit(check(parser.parse_args()))


if __name__ == "__main__":
    main()
