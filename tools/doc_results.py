#!/usr/bin/env python3
"""Regenerate the run results quoted in the docs, or check them (--check: exit 1 with a diff).

A quoted result sits between two markers in a markdown page, its content written only by this
script:
    <!-- results:NAME (tools/doc_results.py) -->
    ...
    <!-- /results:NAME -->
Each NAME below (BLOCKS) says which page holds it and renders it from the current build's
outputs: a run of a shipped scenario or study, made here in a temporary folder, or, for the
Western Scheldt study (78 transits, ~15 min CPU, too slow for a test), the digest of its full
run committed in tests/data/doc_results/western_scheldt_tidal.json, of which --check reruns the
departures the page quotes (the minimum, the window edges: WS_CHECK) and requires their rows to
be the digest's, field for field.

    python3 tools/doc_results.py [--ftsim build/ftsim] [--only NAME]   rewrite the blocks
    python3 tools/doc_results.py --check                                 diff, exit 1 if stale
    python3 tools/doc_results.py --full-study [DIR] [--jobs 2]           rerun the whole study
                                   (or read its folder DIR), rewrite the digest, then the blocks
ctest runs the check as Docs.ResultsAreCurrent. Exit codes: 0 ok, 1 stale docs or digest,
2 a run failed or a page has no (or a broken) block.
"""
import argparse
import csv
import difflib
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WS_MANIFEST = "config/studies/western_scheldt_tidal.xml"
WS_SCENARIO = "config/scenarios/western_scheldt_inbound.xml"
WS_DIGEST = "tests/data/doc_results/western_scheldt_tidal.json"
# The Western Scheldt departures --check reruns: the study's minimum UKC (06:00), the last
# admissible departure of the first window and the one after it, the first of the second window
# (about 12 s CPU each; the other departures' rows are trusted to the digest: a change of results
# shows in these four, the shipped scenario's digests (ShippedOutputs) and --full-study).
WS_CHECK = ["06:00", "02:40", "02:50", "09:30"]
WS_DAY = "2018-01-03"
NOT_EVENTS = {"waypoint", "track_end"}
GLUE = "\x00"  # a space the wrapping must not break at


class Runs:
    """The outputs the blocks read, made once each with the build's ftsim in a temp folder."""

    def __init__(self, ftsim, tmp, jobs):
        self.ftsim, self.tmp, self.jobs, self.done = ftsim, tmp, jobs, {}

    def ftsim_cmd(self, args):
        r = subprocess.run([self.ftsim] + args, cwd=ROOT, capture_output=True, text=True)
        if r.returncode not in (0, 4):  # 4: a case grounded (a result, not a failure)
            sys.exit(f"doc_results: ftsim {' '.join(args)} failed ({r.returncode}):\n{r.stderr}")
        return r

    def run(self, scenario):
        if scenario not in self.done:
            out = os.path.join(self.tmp, os.path.basename(scenario) + ".run")
            self.ftsim_cmd(["run", scenario, "--out", out])
            with open(os.path.join(out, "summary.json")) as f:
                self.done[scenario] = json.load(f)
        return self.done[scenario]

    def study(self, manifest, name):
        if name not in self.done:
            out = os.path.join(self.tmp, name)
            self.ftsim_cmd(["study", manifest, "--out", out, "--jobs", str(self.jobs), "--quiet"])
            self.done[name] = read_study(out)
        return self.done[name]


def read_study(folder):
    """study.json and the rows of cases.csv (as text, the events counted by kind)."""
    with open(os.path.join(folder, "study.json")) as f:
        study = json.load(f)
    rows = []
    with open(os.path.join(folder, "cases.csv"), newline="") as f:
        for r in csv.DictReader(f):
            kinds = {}
            for k in r.pop("events").split():
                if k not in NOT_EVENTS:
                    kinds[k] = kinds.get(k, 0) + 1
            r["events"] = " ".join(f"{k} x{n}" for k, n in sorted(kinds.items()))
            rows.append(r)
    return {"study": study, "cases": rows}


def ws_subset(runs):
    """The WS_CHECK departures of the Western Scheldt study, run as a study of their own."""
    manifest = os.path.join(runs.tmp, "ws_check.xml")
    rows = "".join(f"<row>{WS_DAY}T{d}:00Z</row>" for d in WS_CHECK)
    with open(manifest, "w") as f:
        f.write(f"""<study name="ws_check">
  <coeff name="scenario" type="string" value="{os.path.join(ROOT, WS_SCENARIO)}"/>
  <coeff name="ukc_min" unit="%" type="real" value="12.5"/>
  <coeff name="bin" unit="m" type="real" value="1000"/>
  <axis kind="departure"><col name="value" type="string"/>{rows}</axis>
</study>
""")
    return runs.study(manifest, "ws_check")


# ---- formatting -------------------------------------------------------------------------------
def hm(utc):  # "2018-01-03T05:40:00Z" -> "05:40"
    return utc[11:16]


def hms(utc):
    return utc[11:19]


def pct(x, nd=2):
    return f"{float(x):.{nd}f}{GLUE}%"


def km(m):
    return f"{float(m) / 1000:.1f}{GLUE}km"


def spans(deps):
    """Consecutive 10-min departures as "a-b" ranges."""
    mins = sorted(int(d[:2]) * 60 + int(d[3:]) for d in deps)
    out, start = [], None
    for i, m in enumerate(mins):
        if start is None:
            start = m
        if i + 1 == len(mins) or mins[i + 1] != m + 10:
            a, b = f"{start // 60:02d}:{start % 60:02d}", f"{m // 60:02d}:{m % 60:02d}"
            out.append(a if a == b else f"{a}-{b}")
            start = None
    return ", ".join(out)


# ---- the blocks -------------------------------------------------------------------------------
def block_ws(runs):
    with open(os.path.join(ROOT, WS_DIGEST)) as f:
        d = json.load(f)
    st, cases = d["study"], d["cases"]
    by_dep = {hm(c["departure"]): c for c in cases}
    ended = [c for c in cases if c["end_reason"] == "end of track"]
    grounded = [c for c in cases if "grounding" in c["events"]]
    banks = [c for c in cases if "bank_contact" in c["events"]]
    m = st["min_ukc_pct"]
    mc = next(c for c in cases if c["id"] == m["case"])
    best_ok = min(ended, key=lambda c: float(c["min_ukc [%]"])) if ended else None
    rule = st["ukc_rule_pct"]
    wins = st["windows"]
    xte = [float(c["max_abs_xte [m]"]) for c in cases]
    mean = [float(c["mean_abs_xte [m]"]) for c in cases]
    worst = max(cases, key=lambda c: float(c["max_abs_xte [m]"]))
    s = []
    s.append(f"{len(cases)} departures, {st['ok']} ran, {len(st['failed'])} failed: "
             f"{len(ended)} reach the end of the track, ")
    if grounded:
        g = [float(c["min_ukc_distance [m]"]) for c in grounded]
        s.append(f"{len(grounded)} (departures {spans([hm(c['departure']) for c in grounded])}) "
                 f"ground (their minimum UKC {min(g) / 1000:.1f}-{max(g) / 1000:.1f} km along), ")
    s.append(f"bank contact in {len(banks)} runs"
             + (f" ({spans([hm(c['departure']) for c in banks])})" if banks else "") + ". ")
    s.append(f"Minimum gross UKC **{pct(m['value'])}** of the draft: case {m['case']}, departure "
             f"{hm(m['departure'])}, at **{hms(m['time'])} UTC**, {m['where']}, "
             f"x {m['x_m']:.0f} m, y {m['y_m']:.0f} m, **{km(m['distance_m'])}** along"
             + (" (a grounded run)" if "grounding" in mc["events"] else "") + ". ")
    if best_ok:
        s.append(f"Among the completed transits {pct(best_ok['min_ukc [%]'])} (departure "
                 f"{hm(best_ok['departure'])}, {hms(best_ok['min_ukc_time'])} UTC, "
                 f"{best_ok['min_ukc_where']}, {km(best_ok['min_ukc_distance [m]'])}). ")
    if wins:
        w = " and ".join(f"{hm(x['from'])}-{hm(x['to'])} UTC ({x['cases']})" for x in wins)
        s.append(f"**Windows for {rule:g} %: departures {w}**")
    else:
        s.append(f"**No window for {rule:g} %**")
    edges = []
    for x in wins:
        for side in (-10, 10):
            t = x["from"] if side < 0 else x["to"]
            mm = int(t[11:13]) * 60 + int(t[14:16]) + side
            c = by_dep.get(f"{mm // 60:02d}:{mm % 60:02d}")
            if c:
                how = "reaches the end" if c["end_reason"] == "end of track" else c["end_reason"]
                edges.append(f"{hm(c['departure'])} {how} with {pct(c['min_ukc [%]'], 1)}")
    s.append(f" ({'; '.join(edges)})." if edges else ".")
    s.append(f" Max{GLUE}|cross-track| {max(xte):.0f} m (departure {hm(worst['departure'])}), mean "
             f"{min(mean):.0f}-{max(mean):.0f} m per run. From {WS_DIGEST}, the full run of "
             f"`{d['command']}`; `tools/doc_results.py --check` (ctest Docs.ResultsAreCurrent) "
             f"reruns departures {', '.join(WS_CHECK)} and requires their rows of the digest.")
    return "".join(s)


def block_sf(runs):
    d = runs.study("config/studies/sf_bay_currents.xml", "sf_bay")
    st, cases = d["study"], d["cases"]
    ended = [c for c in cases if c["end_reason"] == "end of track"]
    xte = sorted(cases, key=lambda c: float(c["max_abs_xte [m]"]))
    mean = [float(c["mean_abs_xte [m]"]) for c in cases]
    m = st["min_ukc_pct"]
    return (f"`ftsim study config/studies/sf_bay_currents.xml` (rerun whole by --check): "
            f"{len(ended)} of {len(cases)} reach the end of the track; "
            f"max{GLUE}|cross-track| {float(xte[0]['max_abs_xte [m]']):.0f} m "
            f"({hm(xte[0]['departure'])}) to {float(xte[-1]['max_abs_xte [m]']):.0f} m "
            f"({hm(xte[-1]['departure'])}), mean {min(mean):.0f}-{max(mean):.0f} m; minimum "
            f"gross UKC {pct(m['value'], 1)} ({m['case']}, {hms(m['time'])} UTC, {m['where']}, "
            f"{float(m['distance_m']) / 1000:.2f}{GLUE}km along).")


def run_sentence(s, n_waypoints=True):
    ev = {}
    for e in s["events"]:
        ev[e["kind"]] = ev.get(e["kind"], 0) + 1
    bad = [f"{k.replace('_', ' ')} x{n}" for k, n in sorted(ev.items()) if k not in NOT_EVENTS]
    k = s["kpis"]
    return (f"{s['end_reason']} after {s['sailed_time_s']:.0f} s"
            + (f", {ev.get('waypoint', 0)} waypoints" if n_waypoints else "")
            + (", " + ", ".join(bad) if bad else ", no grounding or bank contact")
            + f", MTE {k['MTE_m']:.2f} m, mTEI {k['mTEI_m']:.2f} m, mRI {k['mRI_deg']:.2f}°, "
            f"mRTV {k['mRTV_deg']:.3f}°, mHEI {k['mHEI_deg']:.3f}°")


def block_panama(runs):
    s = runs.run("config/scenarios/panama_canal.xml")
    return f"`ftsim run config/scenarios/panama_canal.xml`: {run_sentence(s)}."


def block_atfms(runs):
    s = runs.run("config/scenarios/tank_atfms_obstacles.xml")
    b = s["ship"]["beam_m"]
    return (f"Result (`ftsim run config/scenarios/tank_atfms_obstacles.xml`): "
            f"{run_sentence(s, False)} (MTE{GLUE}{s['kpis']['MTE_m'] / b:.2f}{GLUE}B).")


BLOCKS = {  # name: (page, render)
    "western_scheldt_tidal": ("docs/studies.md", block_ws),
    "sf_bay_currents": ("docs/studies.md", block_sf),
    "panama_canal_run": ("docs/design_workflow.md", block_panama),
    "tank_atfms_obstacles_run": ("docs/path_planning.md", block_atfms),
}


# ---- pages ------------------------------------------------------------------------------------
def wrap(text, indent, width=100):
    """Lines of at most `width` characters (words never split), each starting with `indent`."""
    lines, cur = [], indent
    for w in text.split(" "):  # GLUE keeps two words on one line
        if cur.strip() and len(cur) + 1 + len(w) > width:
            lines.append(cur)
            cur = indent + w
        else:
            cur = cur + (" " if cur.strip() else "") + w
    return [line.replace(GLUE, " ") for line in lines + [cur]]


def replace_block(page_text, name, body, page):
    pat = re.compile(rf"^([ \t]*<!-- results:{re.escape(name)}\b[^\n]*-->\n)(.*?)"
                     rf"^([ \t]*<!-- /results:{re.escape(name)} -->)$", re.S | re.M)
    found = pat.findall(page_text)
    if len(found) != 1:
        sys.exit(f"doc_results: {page}: {len(found)} blocks '{name}' (want 1)")
    indent = re.match(r"[ \t]*", found[0][0]).group(0)
    new = "\n".join(wrap(body, indent)) + "\n"
    return pat.sub(lambda mo: mo.group(1) + new + mo.group(3), page_text)


def check_ws_digest(runs):
    """The rerun departures' rows must be the committed digest's (all fields but the case id)."""
    with open(os.path.join(ROOT, WS_DIGEST)) as f:
        want = {hm(c["departure"]): c for c in json.load(f)["cases"]}
    bad = []
    for c in ws_subset(runs)["cases"]:
        w = want.get(hm(c["departure"]))
        diffs = [f"{k}: digest {w.get(k)!r}, build {v!r}" for k, v in c.items()
                 if k != "id" and (w is None or w.get(k) != v)]
        if diffs:
            bad.append(f"departure {hm(c['departure'])}: " + "; ".join(diffs))
    return bad


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ftsim", default=os.path.join(ROOT, "build", "ftsim"))
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 with a diff")
    ap.add_argument("--full-study", nargs="?", const="", metavar="DIR",
                    help=f"rerun {WS_MANIFEST} whole (or read its run in DIR) and rewrite "
                    f"{WS_DIGEST}")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", action="append", choices=sorted(BLOCKS))
    ap.add_argument("--keep", help="make the runs in this folder (kept) instead of a temp one")
    a = ap.parse_args()
    ftsim = os.path.abspath(a.ftsim)
    names = a.only or list(BLOCKS)
    with tempfile.TemporaryDirectory(prefix="doc_results_") as tmp:
        if a.keep:
            os.makedirs(a.keep, exist_ok=True)
            tmp = os.path.abspath(a.keep)
        runs = Runs(ftsim, tmp, a.jobs)
        if a.full_study is not None:
            d = read_study(a.full_study) if a.full_study else runs.study(WS_MANIFEST, "ws_full")
            d["command"] = f"ftsim study {WS_MANIFEST} --jobs {a.jobs}"
            with open(os.path.join(ROOT, WS_DIGEST), "w") as f:
                json.dump({"command": d["command"], "study": d["study"], "cases": d["cases"]}, f,
                          indent=1, sort_keys=True)
                f.write("\n")
        rc = 0
        if "western_scheldt_tidal" in names and a.full_study is None:
            bad = check_ws_digest(runs)
            if bad:
                print(f"{WS_DIGEST} is not what this build gives (rerun "
                      f"`tools/doc_results.py --full-study`):\n  " + "\n  ".join(bad))
                rc = 1
        pages = {}
        for n in names:
            page, render = BLOCKS[n]
            if page not in pages:
                with open(os.path.join(ROOT, page)) as f:
                    pages[page] = [f.read()] * 2
            pages[page][1] = replace_block(pages[page][1], n, render(runs), page)
        for page, (old, new) in pages.items():
            if old == new:
                continue
            if a.check:
                sys.stdout.writelines(difflib.unified_diff(
                    old.splitlines(True), new.splitlines(True), page, page + " (this build)"))
                rc = 1
            else:
                with open(os.path.join(ROOT, page), "w") as f:
                    f.write(new)
                print(f"doc_results: rewrote {page}")
        if rc:
            print("doc_results: the docs quote results this build does not give; "
                  "`python3 tools/doc_results.py` rewrites them")
        return rc


if __name__ == "__main__":
    sys.exit(main())
