"""Sweeps of scenario keys for the campaign (scripts/campaign --sweep): key paths, the scenario file
of each level, per-level statistics with Wilson 95% intervals, the operating envelope, plots.

A key path names one scenario key, map keys joined by dots and list items by [index]:
  wind.steady_mps[0]   faults.latency_s   deck.ship.forward_speed_mps   initial.position_m[1]
A level is one value for each swept key; its scenario is the base scenario with its includes and
the simulator's defaults (config/scenarios/reference.yaml) merged in, the level's values set, and
written whole to OUT/<level>/scenario.yaml, so that a trial directory says exactly what it flew.
"""
import copy
import hashlib
import itertools
import json
import math
import os
import re

import numpy as np
import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
REFERENCE = os.path.join(os.path.dirname(HERE), "config", "scenarios", "reference.yaml")
Z_95 = 1.959963984540054  # the standard normal's 97.5% quantile


# --- scenario files ---------------------------------------------------------------------------

def load_with_includes(path, chain=()):
    """A scenario file's keys with its `include:` files merged under them, as the simulator reads
    it (deck_sim/scenario.h: included files first, in order, relative to the file; maps merge)."""
    node = yaml.safe_load(open(path)) or {}
    includes = node.pop("include", []) if isinstance(node, dict) else []
    merged = {}
    for name in [includes] if isinstance(includes, str) else includes:
        included = os.path.join(os.path.dirname(path), name)
        if included in chain:
            raise ValueError("include cycle through %s" % included)
        merge_into(merged, load_with_includes(included, chain + (path,)))
    merge_into(merged, node)
    return merged


def merge_into(base, over):
    for key, value in over.items():
        if isinstance(base.get(key), dict) and isinstance(value, dict):
            merge_into(base[key], value)
        else:
            base[key] = value


def full_scenario(path):
    """Every key of the scenario at `path`: the simulator's defaults with the file (and what it
    includes) merged over them."""
    tree = load_with_includes(REFERENCE)
    tree.pop("include", None)
    merge_into(tree, load_with_includes(path))
    return tree


def scenario_digest(path, extra=()):
    """A digest of what a trial of the scenario at `path` flies (its keys after includes, not its
    text) and of `extra` (launch arguments, the kind): --resume reuses a trial only if it matches."""
    text = json.dumps([load_with_includes(path), list(extra)], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


# --- key paths --------------------------------------------------------------------------------

_PATH_PART = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)$")


def parse_key_path(path):
    """'wind.steady_mps[0]' -> ['wind', 'steady_mps', 0]; ValueError naming the path if malformed."""
    parts = []
    for piece in path.split("."):
        match = _PATH_PART.match(piece)
        if not match:
            raise ValueError("key path '%s': '%s' is not a key name with optional [index]es"
                             % (path, piece))
        parts.append(match.group(1))
        parts += [int(i) for i in re.findall(r"\[(\d+)\]", match.group(2))]
    return parts


def get_key(tree, path):
    node = tree
    for i, part in enumerate(parse_key_path(path)):
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise KeyError("key path '%s': %s has no item [%d]" % (
                    path, ".".join(map(str, parse_key_path(path)[:i])) or "the scenario", part))
            node = node[part]
        else:
            if not isinstance(node, dict) or part not in node:
                raise KeyError("key path '%s': no scenario key '%s' (config/scenarios/"
                               "reference.yaml lists every key)" % (path, part))
            node = node[part]
    return node


def set_key(tree, path, value):
    """Sets the key at `path` in `tree` (a full scenario: every key exists); KeyError naming the
    path when it names no key."""
    parts = parse_key_path(path)
    get_key(tree, path)  # exists, or the error names it
    node = tree
    for part in parts[:-1]:
        node = node[part]
    node[parts[-1]] = value


def split_values(text):
    """'0,0.5,[1, 2]' -> ['0', '0.5', '[1, 2]']: commas inside brackets or braces stay."""
    values, depth, current = [], 0, ""
    for c in text:
        depth += c in "[{"
        depth -= c in "]}"
        if c == "," and depth == 0:
            values.append(current.strip())
            current = ""
        else:
            current += c
    values.append(current.strip())
    return values


def parse_sweep(text):
    """'KEY=V1,V2,...' -> (KEY, [V1, V2, ...]), each value read as YAML (0.5, true, [1, 0, 0])."""
    key, sep, values = text.partition("=")
    if not sep or not key.strip() or not values.strip():
        raise ValueError("--sweep '%s': expected KEY=V1,V2,..." % text)
    parse_key_path(key.strip())
    return key.strip(), [yaml.safe_load(v) for v in split_values(values)]


def format_value(value):
    if isinstance(value, float):
        return "%g" % value
    if isinstance(value, (list, dict)):
        return json.dumps(value, separators=(",", ":"))
    return str(value)


def same_values_key(values):
    """A key equal for two levels of the same values, whether written 0 or 0.0."""
    def canonical(v):
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            return float(v)
        if isinstance(v, list):
            return [canonical(x) for x in v]
        if isinstance(v, dict):
            return {k: canonical(x) for k, x in v.items()}
        return v
    return json.dumps(canonical(values), sort_keys=True)


def level_name(values):
    """A directory name for a level: 'wind.steady_mps_0=2+faults.latency_s=0.1'."""
    parts = ["%s=%s" % (re.sub(r"\[(\d+)\]", r"_\1", key), format_value(v))
             for key, v in values.items()]
    return re.sub(r"[^A-Za-z0-9_.=+,:\-]", "_", "+".join(parts))


def sweep_levels(sweeps, base_tree, mode):
    """The levels of a sweep, each (varied, {key: value}) with the values in the keys' order.

    grid: every combination of the keys' values (varied: None, all of them).
    one-at-a-time: each key through its values with every other swept key at the base scenario's
    value (varied: that key)."""
    keys = [key for key, _ in sweeps]
    if mode == "grid":
        return [(None, dict(zip(keys, combo)))
                for combo in itertools.product(*(v for _, v in sweeps))]
    base = {key: get_key(base_tree, key) for key in keys}
    levels = []
    for key, values in sweeps:
        for value in values:
            level = dict(base)
            level[key] = value
            levels.append((key, level))
    return levels


def levels_along(levels, key):
    """The levels that vary `key`: all of a grid's, only its own of a one-at-a-time sweep."""
    return [lv for lv in levels if lv.get("varied") in (None, key)]


def write_level_scenario(base_tree, values, path):
    tree = copy.deepcopy(base_tree)
    for key, value in values.items():
        set_key(tree, key, value)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("# A sweep level: the base scenario with every default written out and %s.\n"
                % ", ".join("%s = %s" % (k, format_value(v)) for k, v in values.items()))
        yaml.safe_dump(tree, f, sort_keys=False, default_flow_style=None)


# --- statistics -------------------------------------------------------------------------------

def wilson_interval(successes, trials, z=Z_95):
    """Wilson's score interval for a binomial proportion (Wilson 1927; Newcombe 1998, method 3):
    (lower, upper), or (None, None) without trials."""
    if trials == 0:
        return None, None
    p = successes / trials
    centre = p + z * z / (2 * trials)
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials))
    scale = 1 + z * z / trials
    return max(0.0, (centre - half) / scale), min(1.0, (centre + half) / scale)


def trials_for_lower_bound(threshold, z=Z_95):
    """The fewest trials, all successes, whose Wilson lower bound reaches `threshold`: n/(n+z^2)."""
    return int(math.ceil(threshold * z * z / (1.0 - threshold)))


def mean_p95(values):
    a = np.asarray([v for v in values if v is not None], dtype=float)
    if a.size == 0:
        return {"mean": None, "p95": None, "n": 0}
    return {"mean": float(a.mean()), "p95": float(np.percentile(a, 95)), "n": int(a.size)}


def mean_max(values):
    a = np.asarray([v for v in values if v is not None], dtype=float)
    if a.size == 0:
        return {"mean": None, "max": None, "n": 0}
    return {"mean": float(a.mean()), "max": float(a.max()), "n": int(a.size)}


def level_summary(varied, values, measures):
    """One level's numbers from its trials' measures (scripts/campaign trial_measures, landing
    kind, plus the engine's `infrastructure` flag). Infrastructure failures (the trial never got
    a mission outcome: launch failed, hung, crashed, even on its retry) count apart: they say
    nothing about the mission, and the success rate is over the other trials."""
    flown = [m for m in measures if not m.get("infrastructure")]
    ok = [m for m in flown if m["success"]]
    lower, upper = wilson_interval(len(ok), len(flown))
    reasons = {}
    for m in flown:
        if not m["success"]:
            reason = "%s: %s" % (m["status"], m["reason"]) if m.get("reason") else m["status"]
            reasons[reason] = reasons.get(reason, 0) + 1
    return {"varied": varied, "values": values, "trials": len(flown), "successes": len(ok),
            "mission_failures": len(flown) - len(ok),
            "infrastructure_failures": len(measures) - len(flown),
            "success_rate": len(ok) / len(flown) if flown else None,
            "wilson95": [lower, upper],
            "error_cm": mean_p95([m.get("error_cm") for m in ok]),
            "contact_speed_mps": mean_max([m.get("contact_speed_mps") for m in ok]),
            "contact_tilt_deg": mean_max([m.get("contact_tilt_deg") for m in ok]),
            "failure_reasons": reasons,
            "seeds": sorted(m["seed"] for m in measures if m.get("seed") is not None)}


def envelope(sweeps, levels, threshold):
    """Per key, the largest value (in the order given, mildest first) up to which every level's
    Wilson lower bound is at least `threshold`, whatever the other keys' values; None when already
    the first fails."""
    result = {}
    for key, values in sweeps:
        largest, limit = None, None
        for value in values:
            at_value = [lv for lv in levels_along(levels, key) if lv["values"][key] == value]
            below = [lv for lv in at_value if lv["wilson95"][0] is None or
                     lv["wilson95"][0] < threshold]
            if not at_value or below:
                # What ends it: failed trials, or too few trials for the bound even if all landed
                limit = {"value": value, "failed": any(lv["successes"] < lv["trials"]
                                                       for lv in below)}
                break
            largest = value
        result[key] = {"largest_value": largest, "threshold": threshold, "first_outside": limit}
    return result


# --- report and plots -------------------------------------------------------------------------

def fmt(x, digits=2):
    return "n/a" if x is None else "%.*f" % (digits, x)


def report_lines(sweep):
    """The "operating envelope" section of report.md."""
    threshold = sweep["threshold"]
    needed = trials_for_lower_bound(threshold)
    lines = ["## Operating envelope", "",
             "Sweep of %s over `%s` (%s, %d trials per level, seeds %d-%d). A value is inside the "
             "envelope when the Wilson 95%% lower bound of the landing success rate is at least "
             "%.0f%% at it and at every milder value, whatever the other keys' values. (With n "
             "trials, all landed, the lower bound is n/(n + 3.84): %d trials are needed to reach "
             "%.0f%%.)" % (", ".join("`%s`" % k for k in sweep["keys"]),
                           os.path.basename(sweep["base"]), sweep["mode"],
                           sweep["trials_per_level"], sweep["seed"],
                           sweep["seed"] + sweep["trials_per_level"] - 1, 100 * threshold,
                           needed, 100 * threshold), "",
             "| key | largest value inside |", "|---|---|"]
    for key in sweep["keys"]:
        entry = sweep["envelope"][key]
        largest, limit = entry["largest_value"], entry["first_outside"]
        text = "none" if largest is None else format_value(largest)
        if limit is not None:
            text += " (at %s: %s)" % (format_value(limit["value"]), "trials failed" if limit[
                "failed"] else "every trial landed, but %d trials per level cannot reach the "
                "bound" % sweep["trials_per_level"])
        else:
            text += " (the largest value swept)"
        lines.append("| `%s` | %s |" % (key, text))
    lines += ["", "| " + " | ".join("`%s`" % k for k in sweep["keys"]) +
              " | landed | success [95% CI] | error mean / p95 [cm] | contact speed mean / max "
              "[m/s] | tilt mean / max [deg] | infrastructure | failure reasons |",
              "|" + "---|" * (len(sweep["keys"]) + 7)]
    for lv in sweep["levels"]:
        lo, hi = lv["wilson95"]
        lines.append("| %s | %d/%d | %s [%s, %s] | %s / %s | %s / %s | %s / %s | %d | %s |" % (
            " | ".join(format_value(lv["values"][k]) for k in sweep["keys"]),
            lv["successes"], lv["trials"],
            fmt(None if lv["success_rate"] is None else 100 * lv["success_rate"], 0) + "%",
            fmt(None if lo is None else 100 * lo, 1), fmt(None if hi is None else 100 * hi, 1),
            fmt(lv["error_cm"]["mean"]), fmt(lv["error_cm"]["p95"]),
            fmt(lv["contact_speed_mps"]["mean"]), fmt(lv["contact_speed_mps"]["max"]),
            fmt(lv["contact_tilt_deg"]["mean"], 1), fmt(lv["contact_tilt_deg"]["max"], 1),
            lv["infrastructure_failures"],
            "; ".join("%s (%d)" % (r, n) for r, n in sorted(lv["failure_reasons"].items()))
            or "-"))
    shared = [lv for lv in sweep["levels"] if lv.get("same_trials_as")]
    if shared:
        lines += ["", "Levels of the same scenario share their trials: %s." % "; ".join(
            "`%s` those of `%s`" % (lv["name"], lv["same_trials_as"]) for lv in shared)]
    plots = ["`%s`" % plot_name(k) for k in sweep["keys"]]
    if len(sweep["keys"]) == 2 and sweep["mode"] == "grid":
        plots.append("`sweep_heatmap.png`")
    return lines + ["", "Plots: " + ", ".join(plots) + ".", ""]


def plot_name(key):
    return "sweep_%s.png" % re.sub(r"[^A-Za-z0-9_]", "_", key)


def _axis(values):
    """x positions for a key's values: the numbers themselves, else 0, 1, 2, ... with labels."""
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return [float(v) for v in values], None
    return list(range(len(values))), [format_value(v) for v in values]


def write_plots(out, sweep):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys, levels = sweep["keys"], sweep["levels"]
    for key in keys:
        values = sweep["values"][key]
        x, labels = _axis(values)
        others = [k for k in keys if k != key] if sweep["mode"] == "grid" else []
        groups = {}  # the other keys' values -> the levels along this key
        for lv in levels_along(levels, key):
            groups.setdefault(tuple(format_value(lv["values"][k]) for k in others), []).append(lv)
        fig, (ax_rate, ax_err) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
        for group, members in sorted(groups.items()):
            by_value = {format_value(lv["values"][key]): lv for lv in members}
            rows = [(xi, by_value[format_value(v)]) for xi, v in zip(x, values)
                    if format_value(v) in by_value and by_value[format_value(v)]["trials"]]
            if not rows:
                continue
            label = ", ".join("%s = %s" % kv for kv in zip(others, group)) or None
            xs = [r[0] for r in rows]
            rate = [100 * r[1]["success_rate"] for r in rows]
            line, = ax_rate.plot(xs, rate, "o-", label=label)
            ax_rate.fill_between(xs, [100 * r[1]["wilson95"][0] for r in rows],
                                 [100 * r[1]["wilson95"][1] for r in rows],
                                 color=line.get_color(), alpha=0.2)
            err = [(xi, lv["error_cm"]) for xi, lv in rows if lv["error_cm"]["mean"] is not None]
            if err:
                ax_err.plot([e[0] for e in err], [e[1]["mean"] for e in err], "o-",
                            color=line.get_color(), label="mean" if not others else label)
                ax_err.plot([e[0] for e in err], [e[1]["p95"] for e in err], "x--",
                            color=line.get_color(), label="p95" if not others else None)
        ax_rate.axhline(100 * sweep["threshold"], color="k", linestyle=":", linewidth=1)
        ax_rate.set_ylabel("landed [%] (band: Wilson 95%)")
        ax_rate.set_ylim(-2, 102)
        ax_rate.grid(True)
        ax_err.set_ylabel("landing error [cm] (o mean, x p95)")
        ax_err.grid(True)
        ax_err.set_xlabel(key)
        if labels:
            ax_err.set_xticks(x)
            ax_err.set_xticklabels(labels)
        for ax in (ax_rate, ax_err):
            if ax.get_legend_handles_labels()[0]:
                ax.legend(loc="best", fontsize="small")
        ax_rate.set_title("success and error against %s (%d trials per level)" % (
            key, sweep["trials_per_level"]))
        fig.tight_layout()
        fig.savefig(os.path.join(out, plot_name(key)), dpi=100)
        plt.close(fig)
    if len(keys) == 2 and sweep["mode"] == "grid":
        write_heatmap(out, sweep, plt)


def write_heatmap(out, sweep, plt):
    (kx, ky), levels = sweep["keys"], sweep["levels"]
    vx, vy = sweep["values"][kx], sweep["values"][ky]
    rate = np.full((len(vy), len(vx)), np.nan)
    text = [[""] * len(vx) for _ in vy]
    for lv in levels:
        i = [format_value(v) for v in vy].index(format_value(lv["values"][ky]))
        j = [format_value(v) for v in vx].index(format_value(lv["values"][kx]))
        if lv["trials"]:
            rate[i, j] = 100 * lv["success_rate"]
            text[i][j] = "%d/%d\n>= %.0f%%" % (lv["successes"], lv["trials"],
                                               100 * lv["wilson95"][0])
    fig, ax = plt.subplots(figsize=(1.6 * len(vx) + 3, 1.2 * len(vy) + 2))
    image = ax.imshow(rate, origin="lower", cmap="RdYlGn", vmin=0, vmax=100, aspect="auto")
    for i in range(len(vy)):
        for j in range(len(vx)):
            ax.text(j, i, text[i][j], ha="center", va="center", fontsize=8)
    ax.set_xticks(range(len(vx)))
    ax.set_xticklabels([format_value(v) for v in vx])
    ax.set_yticks(range(len(vy)))
    ax.set_yticklabels([format_value(v) for v in vy])
    ax.set_xlabel(kx)
    ax.set_ylabel(ky)
    ax.set_title("landed [%] (cell: landed/trials, Wilson 95% lower bound)")
    fig.colorbar(image, ax=ax, label="landed [%]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sweep_heatmap.png"), dpi=100)
    plt.close(fig)
