#!/usr/bin/env python3
"""summary.json and campaign.json of the shipped scenarios and campaigns against docs/schema/.

Oracles: the JSON Schemas (python3-jsonschema, an independent validator); Python's json module as
an independent writer: re-serialising each file must give it back byte for byte, so every
number is printed in its shortest round-trip form; mutated documents must fail the schema, so
the schemas can fail at all.

Usage: check_outputs.py SRPGNC_EXE SOURCE_DIR WORK_DIR
"""
import copy
import json
import pathlib
import re
import shutil
import subprocess
import sys

import jsonschema

exe, source, work = sys.argv[1], pathlib.Path(sys.argv[2]).resolve(), pathlib.Path(sys.argv[3])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
validators = {}
for name in ("summary", "campaign"):
    schema = json.loads((source / f"docs/schema/{name}.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validators[name] = jsonschema.Draft202012Validator(schema)
failures = []


def check(kind, path):
    text = path.read_text(encoding="utf-8")  # UnicodeDecodeError: not UTF-8
    doc = json.loads(text)
    errors = [f"{'/'.join(map(str, e.path))}: {e.message}" for e in validators[kind].iter_errors(doc)]
    if errors:
        failures.append(f"{path}: {errors[:3]}")
    if json.dumps(doc, indent=2, ensure_ascii=False) + "\n" != text:
        failures.append(f"{path}: Python's json does not write it back identically (a number that does not round-trip?)")
    return doc


def run(args):
    done = subprocess.run([exe] + args + ["--quiet"], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append(f"{' '.join(args)}: exit {done.returncode}: {done.stderr.strip()}")
    return done.returncode


summaries = {}
for scenario in sorted((source / "scenarios/paper").glob("*.yaml")) + [source / "scenarios/examples/s2_navigation.yaml"]:
    out = work / scenario.stem
    if run(["run", str(scenario), "--out", str(out)]) == 0:
        summaries[scenario.stem] = check("summary", out / "summary.json")
for campaign in sorted((source / "scenarios/campaigns").glob("*.yaml")):
    out = work / campaign.stem
    if run(["campaign", str(campaign), "--cases", "3", "--jobs", "2", "--out", str(out)]) == 0:
        doc = check("campaign", out / "campaign.json")
        if sum(o["count"] for o in doc["outcomes"].values()) != 3:
            failures.append(f"{campaign.name}: the outcome counts do not add up to the 3 cases")

# A description in UTF-8 beyond ASCII (and a quote, a backslash) comes back as written.
s2 = (source / "scenarios/paper/s2_stationkeeping_qlaw.yaml").read_text()
line = next(l for l in s2.splitlines() if l.startswith("description:"))
text = "Bennu \u2013 \u03a9 = 90\u00b0, \"quoted\" \\ back"
unicode_yaml = work / "s2_unicode.yaml"
s2 = re.sub(r"(:\s*)\.\./", lambda m: m.group(1) + str(source / "scenarios/paper") + "/../", s2)  # relative paths
unicode_yaml.write_text(s2.replace(line, "description: " + json.dumps(text)), encoding="utf-8")
if run(["run", str(unicode_yaml), "--out", str(work / "unicode")]) == 0:
    if check("summary", work / "unicode/summary.json")["description"] != text:
        failures.append("the UTF-8 description did not come back as written")

# The schemas can fail: each mutation of a valid summary must be rejected.
base = summaries.get("s2_stationkeeping_qlaw")
if base is None:
    failures.append("no S2 summary to mutate")
else:
    def mutated(change):
        doc = copy.deepcopy(base)
        change(doc)
        return doc
    mutations = {
        "missing key": mutated(lambda d: d.pop("converged")),
        "unknown key": mutated(lambda d: d.update(extra=1)),
        "number as string": mutated(lambda d: d.update(r_min_m="NaN")),
        "null not allowed": mutated(lambda d: d.update(mu_m3ps2=None)),
        "unknown event": mutated(lambda d: d["events"].append({"type": "explosion", "t_day": 1.0})),
        "negative count": mutated(lambda d: d["solver"].update(steps=-1)),
    }
    for what, doc in mutations.items():
        if validators["summary"].is_valid(doc):
            failures.append(f"the summary schema accepts a document with a {what}")

if not summaries:
    failures.append("no scenario produced a summary to check")
print(f"checked {len(summaries)} summaries, {len(list((source / 'scenarios/campaigns').glob('*.yaml')))} campaigns, "
      f"{len(mutations) if base else 0} mutations")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
